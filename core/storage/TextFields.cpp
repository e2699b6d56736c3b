#include "core/storage/TextFields.h"

#include <QByteArray>

namespace sare::storage::text {

std::string_view trimmed(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

FieldValue parseNumberSlow(std::string_view field, double &out)
{
    std::string_view f = trimmed(field);
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"')
        f = trimmed(f.substr(1, f.size() - 2));
    if (f.empty()) {
        out = std::numeric_limits<double>::quiet_NaN();
        return FieldValue::Missing;
    }
    if (f.front() == '+')
        f.remove_prefix(1);
    const char *end = f.data() + f.size();
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(f.data(), end, v);
    if (ec != std::errc() || ptr != end)
        return FieldValue::NotNumber;
    if (std::isnan(v)) {
        out = std::numeric_limits<double>::quiet_NaN();
        return FieldValue::Missing;
    }
    if (!std::isfinite(v))
        return FieldValue::NotNumber;
    out = v;
    return FieldValue::Number;
}

QString decodeText(std::string_view bytes)
{
    const QByteArray raw(bytes.data(), qsizetype(bytes.size()));
    const QString utf8 = QString::fromUtf8(raw);
    if (!utf8.contains(QChar::ReplacementCharacter))
        return utf8;
    return QString::fromLatin1(raw);
}

QString quoteForMessage(std::string_view field)
{
    constexpr std::size_t kMax = 40;
    QString shown = decodeText(field.substr(0, kMax));
    if (field.size() > kMax)
        shown += QStringLiteral("...");
    return QStringLiteral("'%1'").arg(shown);
}

} // namespace sare::storage::text
