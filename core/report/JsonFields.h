#pragma once
// A strict view of one object of results.json for its readers (LiftDetailJson, FatigueJson):
// every accessor names the field, with the object's path, in the std::invalid_argument it throws
// ("trial result: subjects[0].scenarios[1].fatigue.lifts is not a count").

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace sare::report {

class JsonFields {
public:
    JsonFields(const QJsonObject &o, const QString &where) : m_o(o), m_where(where) {}
    [[noreturn]] void fail(const QString &field, const char *what) const
    {
        throw std::invalid_argument(
            QStringLiteral("trial result: %1 %2").arg(at(field), QLatin1String(what)).toStdString());
    }
    QJsonValue value(const QString &f) const
    {
        if (!m_o.contains(f))
            fail(f, "is missing");
        return m_o.value(f);
    }
    bool isNull(const QString &f) const { return value(f).isNull(); }
    double number(const QString &f) const
    {
        const QJsonValue v = value(f);
        if (!v.isDouble())
            fail(f, "is not a number");
        return v.toDouble();
    }
    std::optional<double> optionalNumber(const QString &f) const
    {
        return isNull(f) ? std::nullopt : std::optional<double>(number(f));
    }
    int count(const QString &f) const
    {
        const double x = number(f);
        if (x != std::floor(x) || x < 0 || x > 1e9)
            fail(f, "is not a count");
        return int(x);
    }
    std::string optionalText(const QString &f) const
    {
        const QJsonValue v = value(f);
        if (v.isNull())
            return {};
        if (!v.isString())
            fail(f, "is not a string");
        return v.toString().toStdString();
    }
    JsonFields object(const QString &f) const
    {
        const QJsonValue v = value(f);
        if (!v.isObject())
            fail(f, "is not an object");
        return JsonFields(v.toObject(), at(f));
    }
    QJsonArray array(const QString &f, qsizetype size) const
    {
        const QJsonValue v = value(f);
        if (!v.isArray() || (size >= 0 && v.toArray().size() != size))
            fail(f, size >= 0 ? "is not a list of the expected length" : "is not a list");
        return v.toArray();
    }
    QString where() const { return m_where; }
    // "where.field", or the field alone in the root object.
    QString at(const QString &field) const { return m_where.isEmpty() ? field : m_where + '.' + field; }

private:
    QJsonObject m_o;
    QString m_where;
};

} // namespace sare::report
