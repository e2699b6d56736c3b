// sare db verify|push|study: the studio database's audit trail, and a multi-site study's
// database (docs/multisite.md).
#include "app/cli/Commands.h"
#include "app/cli/Output.h"

namespace sare::cli {

namespace {

const char *const kUsage = R"(usage: sare db verify --db FILE|URL [--against FILE]... [--json]
       sare db push --db FILE --to URL|FILE [--site NAME] [--study NAME] [--json]
       sare db study --db URL|FILE [--create NAME --file-store DIR] [--json]

  verify  checks the audit trail (and, on a study database, every site's chain)
  push    pushes a site's database to the study's database
  study   lists the studies of a study database, or creates one

`sare db SUBCOMMAND --help` says more.)";

} // namespace

int runDb(const QStringList &args)
{
    const QString usage = QString::fromUtf8(kUsage);
    const QString what = args.value(0);
    if (what == QLatin1String("--help") || what == QLatin1String("-h")) {
        printText(usage);
        return ExitOk;
    }
    if (what == QLatin1String("verify"))
        return runDbVerify(args.mid(1));
    if (what == QLatin1String("push"))
        return runDbPush(args.mid(1));
    if (what == QLatin1String("study"))
        return runDbStudy(args.mid(1));
    return usageFailure(what.isEmpty() ? QStringLiteral("db needs a subcommand (verify, push or study)")
                                       : QStringLiteral("unknown db subcommand '%1'").arg(what),
                        usage);
}

} // namespace sare::cli
