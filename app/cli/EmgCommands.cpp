#include "app/cli/Commands.h"
#include "app/cli/Output.h"

namespace sare::cli {

int runEmg(const QStringList &)
{
    return runtimeFailure(QStringLiteral("this command is not built yet"));
}

int runBenchEmg(const QStringList &)
{
    return runtimeFailure(QStringLiteral("this command is not built yet"));
}

} // namespace sare::cli
