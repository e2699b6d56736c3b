#include "app/cli/Commands.h"
#include "app/cli/Output.h"

namespace sare::cli {

int runEmgSummary(const QStringList &)
{
    return runtimeFailure(QStringLiteral("this command is not built yet"));
}

} // namespace sare::cli
