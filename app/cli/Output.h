#pragma once
// How every `sare` command talks: JSON or text on stdout, errors on stderr.
#include "app/cli/CommandLine.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>

namespace sare::cli {

void printJson(const QJsonObject &object);
void printText(const QString &text); // adds a newline if missing
// Prints "sare: MESSAGE" and the usage to stderr; returns ExitUsage.
int usageFailure(const QString &message, const QString &usage);
// Prints "sare: MESSAGE" to stderr; returns ExitFailure.
int runtimeFailure(const QString &message);
// Qt's virtualcan plugin reports every client connect at info level: keep stderr for the run.
void quietVirtualCan();

// A command's options from parse(args, &help): --help prints the usage (exit 0), a UsageError
// prints its message and the usage (exit 2); nullopt when the command goes on with `out`.
template <typename Options, typename Parse>
std::optional<int> parseCommand(Parse &&parse, const QStringList &args, const QString &usage, Options &out)
{
    try {
        bool help = false;
        out = parse(args, &help);
        if (help) {
            printText(usage);
            return ExitOk;
        }
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    }
    return std::nullopt;
}

} // namespace sare::cli
