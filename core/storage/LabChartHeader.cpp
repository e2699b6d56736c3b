#include "core/storage/LabChartHeader.h"

#include "core/storage/ImportError.h"
#include "core/storage/TextFields.h"

#include <cmath>

namespace sare::storage {

using namespace text;

namespace {

QStringList splitTabs(std::string_view values)
{
    QStringList out;
    FieldCursor fields(values, '\t');
    std::string_view f;
    while (fields.next(f))
        out << decodeText(trimmed(f));
    return out;
}

// "0.01 s", "1 ms", "100 us": seconds per sample.
double parseInterval(std::string_view values, qint64 line, const QString &file)
{
    const std::string_view v = trimmed(values);
    const std::size_t space = v.find(' ');
    const std::string_view number = v.substr(0, space);
    const std::string_view unit =
        space == std::string_view::npos ? std::string_view() : trimmed(v.substr(space));
    double value = 0.0;
    if (parseNumber(number, value) != FieldValue::Number || value <= 0.0)
        throw ImportError::atLine(
            file, line, QStringLiteral("Interval"),
            QStringLiteral("%1 is not a positive sample interval").arg(quoteForMessage(v)));
    if (unit.empty() || unit == "s")
        return value;
    if (unit == "ms")
        return value * 1e-3;
    if (unit == "us" || unit == "\xC2\xB5s" || unit == "\xB5s")
        return value * 1e-6;
    if (unit == "min")
        return value * 60.0;
    throw ImportError::atLine(file, line, QStringLiteral("Interval"),
                              QStringLiteral("unknown time unit %1").arg(quoteForMessage(unit)));
}

// Excel serial date: days since 1899-12-30, the fraction being the time of day.
QDateTime parseExcelDateTime(std::string_view values, qint64 line, const QString &file)
{
    FieldCursor fields(values, '\t');
    std::string_view first;
    double days = 0.0;
    if (!fields.next(first) || parseNumber(first, days) != FieldValue::Number || days < 0 || days > 2958465)
        throw ImportError::atLine(file, line, QStringLiteral("ExcelDateTime"),
                                  QStringLiteral("%1 is not a date").arg(quoteForMessage(first)));
    const QDateTime epoch(QDate(1899, 12, 30), QTime(0, 0), Qt::UTC);
    return epoch.addMSecs(std::llround(days * 86400000.0));
}

std::vector<double> parseValues(std::string_view values, std::string_view key, qint64 line,
                                const QString &file)
{
    std::vector<double> out;
    FieldCursor fields(values, '\t');
    std::string_view f;
    while (fields.next(f)) {
        double v = 0.0;
        const std::string_view t = trimmed(f);
        if (t == "*" || t.empty())
            v = std::nan("");
        else if (parseNumber(t, v) != FieldValue::Number)
            throw ImportError::atLine(file, line, decodeText(key),
                                      QStringLiteral("%1 is not a number").arg(quoteForMessage(f)));
        out.push_back(v);
    }
    return out;
}

// "10.000 V" -> "V"; "1.1000 " -> "".
QString rangeUnit(const QString &range)
{
    const qsizetype space = range.indexOf(QLatin1Char(' '));
    return space < 0 ? QString() : range.mid(space + 1).trimmed();
}

} // namespace

bool isLabChartHeaderLine(std::string_view line, std::string_view &key, std::string_view &values)
{
    const std::size_t tab = line.find('\t');
    const std::string_view first = line.substr(0, tab);
    if (first.size() < 2 || first.back() != '=' || !std::isalpha(static_cast<unsigned char>(first.front())))
        return false;
    key = first.substr(0, first.size() - 1);
    values = tab == std::string_view::npos ? std::string_view() : line.substr(tab + 1);
    return true;
}

void LabChartHeader::addLine(std::string_view key, std::string_view values, qint64 line, const QString &file)
{
    if (firstLine == 0)
        firstLine = line;
    if (key == "Interval") {
        intervalS = parseInterval(values, line, file);
        intervalLine = line;
    } else if (key == "ExcelDateTime") {
        recordedAt = parseExcelDateTime(values, line, file);
    } else if (key == "TimeFormat") {
        timeFormat = decodeText(trimmed(values));
    } else if (key == "ChannelTitle") {
        titles = splitTabs(values);
        channelTitleLine = line;
    } else if (key == "UnitName") {
        m_unitNames = splitTabs(values);
        unitNameLine = line;
    } else if (key == "Range") {
        m_rangeUnits.clear();
        for (const QString &range : splitTabs(values))
            m_rangeUnits << rangeUnit(range);
    } else if (key == "TopValue") {
        topValues = parseValues(values, key, line, file);
    } else if (key == "BottomValue") {
        bottomValues = parseValues(values, key, line, file);
    }
    // DateFormat= and keys newer LabChart versions may add carry nothing the reader uses.
}

void LabChartHeader::finish(const QString &file)
{
    if (intervalLine == 0)
        throw ImportError::atLine(file, firstLine, QStringLiteral("Interval"),
                                  QStringLiteral("block header has no Interval= line"));
    if (channelTitleLine == 0 || titles.isEmpty())
        throw ImportError::atLine(file, firstLine, QStringLiteral("ChannelTitle"),
                                  QStringLiteral("block header has no ChannelTitle= line"));
    for (qsizetype i = 0; i < titles.size(); ++i) {
        if (titles[i].isEmpty())
            titles[i] = QStringLiteral("Channel %1").arg(i + 1);
    }
    // UnitName '*' means "the unit of the input range" (Range= "10.000 V" -> V);
    // an empty UnitName means the channel has no unit.
    units.clear();
    for (qsizetype i = 0; i < titles.size(); ++i) {
        const QString name = m_unitNames.value(i, QStringLiteral("*"));
        units << (name == QLatin1String("*") ? m_rangeUnits.value(i) : name);
    }
    topValues.resize(std::size_t(titles.size()), std::nan(""));
    bottomValues.resize(std::size_t(titles.size()), std::nan(""));
}

} // namespace sare::storage
