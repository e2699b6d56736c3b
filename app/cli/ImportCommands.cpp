#include "app/cli/Commands.h"
#include "app/cli/Output.h"

namespace sare::cli {

int runEmgChannels(const QStringList &)
{
    return runtimeFailure(QStringLiteral("this command is not built yet"));
}

int runBenchImport(const QStringList &)
{
    return runtimeFailure(QStringLiteral("this command is not built yet"));
}

} // namespace sare::cli
