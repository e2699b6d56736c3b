#pragma once
// Byte-level helpers shared by the text importers (LabChart, CSV): walking
// lines and fields of a std::string_view and turning fields into doubles with
// std::from_chars, without allocating per field.

#include <QString>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

namespace sare::storage::text {

// Splits the text into lines; strips "\r" so CRLF and LF both work.
class LineCursor {
public:
    explicit LineCursor(std::string_view text) : m_text(text) {}
    bool next(std::string_view &line)
    {
        if (m_pos >= m_text.size())
            return false;
        const char *begin = m_text.data() + m_pos;
        const void *nl = std::memchr(begin, '\n', m_text.size() - m_pos);
        std::size_t len = nl ? std::size_t(static_cast<const char *>(nl) - begin) : m_text.size() - m_pos;
        m_pos += len + (nl ? 1 : 0);
        if (len > 0 && begin[len - 1] == '\r')
            --len;
        line = std::string_view(begin, len);
        ++m_lineNumber;
        return true;
    }
    qint64 lineNumber() const { return m_lineNumber; } // of the line last returned, 1-based
    std::size_t offset() const { return m_pos; }       // bytes consumed so far

private:
    std::string_view m_text;
    std::size_t m_pos = 0;
    qint64 m_lineNumber = 0;
};

enum class FieldValue { Number, Missing, NotNumber };

// Parses one numeric field. "NaN"/"nan" and empty fields are Missing (out =
// NaN); surrounding spaces, a leading '+' and double quotes are tolerated;
// anything else, including inf, is NotNumber.
FieldValue parseNumberSlow(std::string_view field, double &out);

inline FieldValue parseNumber(std::string_view field, double &out)
{
    const char *end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, out);
    if (ec == std::errc() && ptr == end && std::isfinite(out))
        return FieldValue::Number;
    return parseNumberSlow(field, out);
}

// Splits one line into fields at a delimiter: "a\tb\t" gives "a", "b", "".
class FieldCursor {
public:
    FieldCursor(std::string_view line, char delimiter)
        : m_rest(line), m_delimiter(delimiter), m_more(!line.empty())
    {
    }
    bool next(std::string_view &field)
    {
        if (!m_more)
            return false;
        const void *d = std::memchr(m_rest.data(), m_delimiter, m_rest.size());
        if (!d) {
            field = m_rest;
            m_rest = std::string_view();
            m_more = false;
            return true;
        }
        const std::size_t len = std::size_t(static_cast<const char *>(d) - m_rest.data());
        field = m_rest.substr(0, len);
        m_rest.remove_prefix(len + 1);
        return true; // a delimiter was consumed: one more (maybe empty) field follows
    }
    bool atEnd() const { return !m_more; }
    std::string_view rest() const { return m_more ? m_rest : std::string_view(); }

private:
    std::string_view m_rest;
    char m_delimiter;
    bool m_more;
};

// Text editors (and Excel's "CSV UTF-8") start files with the UTF-8 byte order mark.
inline std::string_view withoutByteOrderMark(std::string_view text)
{
    return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

QString decodeText(std::string_view bytes);      // UTF-8, falling back to Latin-1
QString quoteForMessage(std::string_view field); // 'abc', shortened when long
std::string_view trimmed(std::string_view s);

} // namespace sare::storage::text
