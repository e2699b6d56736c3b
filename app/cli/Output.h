#pragma once
// How every `sare` command talks: JSON or text on stdout, errors on stderr.
#include <QJsonObject>
#include <QString>

namespace sare::cli {

void printJson(const QJsonObject &object);
void printText(const QString &text); // adds a newline if missing
// Prints "sare: MESSAGE" and the usage to stderr; returns ExitUsage.
int usageFailure(const QString &message, const QString &usage);
// Prints "sare: MESSAGE" to stderr; returns ExitFailure.
int runtimeFailure(const QString &message);

} // namespace sare::cli
