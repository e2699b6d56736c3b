// libFuzzer harness: the controller's parameter metadata JSON (ControllerParameters::
// fromJson). ParameterError is the expected answer to bad input. When the metadata is
// accepted, its defaults are validated, cross-checked, formatted and turned into settings,
// which must not crash whatever numbers the file holds. (There is no parameter-values file
// loader yet; values travel as a QMap.)

#include "core/control/ControllerParameters.h"

using namespace sare::control;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray json(reinterpret_cast<const char *>(data), qsizetype(size));
    try {
        const ControllerParameters params = ControllerParameters::fromJson(json, QStringLiteral("fuzz.json"));
        const ParameterValues values = params.defaults();
        (void)params.validate(values, SubjectContext{});
        for (const ParameterInfo &info : params.parameters()) {
            (void)params.formatValue(info.key, info.defaultValue);
            (void)params.validateValue(info.key, info.maximum);
        }
        const ControllerSettings settings = ControllerParameters::toSettings(values);
        (void)ControllerParameters::fromSettings(settings);
    } catch (const ParameterError &) {
    }
    return 0;
}
