#include "core/storage/EdfChannelSpec.h"

namespace sare::storage {

namespace {

EdfChannelSpec channel(const char *label, const char *unit, double rateHz, double min, double max,
                       const char *transducer, const char *prefilter = "")
{
    EdfChannelSpec spec;
    spec.label = QString::fromLatin1(label);
    spec.physicalUnit = QString::fromLatin1(unit);
    spec.sampleRateHz = rateHz;
    spec.physicalMin = min;
    spec.physicalMax = max;
    spec.transducer = QString::fromLatin1(transducer);
    spec.prefilter = QString::fromLatin1(prefilter);
    return spec;
}

} // namespace

std::vector<EdfChannelSpec> suitRecordingChannels(int emgChannels)
{
    // Ranges cover the paper's operating points with margin: SKS 300 kPa upright,
    // 1055 N maximum thrust, 3.81 MPa at 20 % strain; 16 bits then give e.g.
    // 0.015 kPa and 0.04 N per step.
    std::vector<EdfChannelSpec> channels = {
        channel("SKS pressure", "kPa", 500, 0, 1000, "SARE soft knitting sensor"),
        channel("Strain", "%", 500, -20, 80, "SKS calibration fit"),
        channel("Curvature", "1/m", 500, -10, 10, "strain / sensor height"),
        channel("Lumbar flexion", "deg", 500, -60, 150, "curvature x sensor length"),
        channel("Controller state", "", 500, 0, 255, "assist controller state (enum)"),
        channel("Actuator stroke", "mm", 200, -10, 150, "actuator node position"),
        channel("Thrust", "N", 200, -500, 2500, "actuator node load cell"),
        channel("Line pressure", "MPa", 200, -1, 15, "actuator node pressure sensor"),
    };
    for (int i = 0; i < emgChannels; ++i) {
        const QByteArray label = "EMG " + QByteArray::number(i + 1);
        channels.push_back(channel(label.constData(), "mV", 10000, -10, 10, "surface EMG electrodes"));
    }
    return channels;
}

} // namespace sare::storage
