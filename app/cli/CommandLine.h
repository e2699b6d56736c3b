#pragma once
// Small, strict parser for `sare` subcommands: `--name value` options,
// `--flag` switches and positional words. Anything unknown, missing or
// malformed throws UsageError, which main() turns into a message, the usage
// and exit code 2.

#include <QString>
#include <QStringList>
#include <optional>
#include <stdexcept>

namespace sare::cli {

class UsageError : public std::runtime_error {
public:
    explicit UsageError(const QString &message) : std::runtime_error(message.toStdString()) {}
    QString message() const { return QString::fromStdString(what()); }
};

// Exit codes shared by every command.
enum ExitCode { ExitOk = 0, ExitFailure = 1, ExitUsage = 2 };

class CommandLine {
public:
    // valueOptions take one argument (`--strain 12`), flags take none (`--json`).
    CommandLine(const QStringList &args, const QStringList &valueOptions, const QStringList &flags);

    bool flag(const QString &name) const;
    bool has(const QString &name) const;
    std::optional<QString> value(const QString &name) const;
    QStringList values(const QString &name) const; // an option given several times
    QString text(const QString &name, const QString &fallback = {}) const;
    QString requiredText(const QString &name) const;

    // Numbers: malformed text, NaN/inf or a value outside [min, max] throws UsageError
    // naming the option.
    double number(const QString &name, double min, double max) const; // required
    double number(const QString &name, double fallback, double min, double max) const;
    int integer(const QString &name, int fallback, int min, int max) const;

    const QStringList &positional() const { return m_positional; }

private:
    QList<QPair<QString, QString>> m_values;
    QStringList m_flags;
    QStringList m_positional;
};

double parseNumber(const QString &optionName, const QString &text, double min, double max);

} // namespace sare::cli
