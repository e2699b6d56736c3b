#pragma once
// The header lines LabChart writes before each block of a text export
// (Interval=, ExcelDateTime=, TimeFormat=, DateFormat=, ChannelTitle=,
// Range=, UnitName=, TopValue=, BottomValue=), collected and checked.

#include <QDateTime>
#include <QString>
#include <QStringList>
#include <string_view>
#include <vector>

namespace sare::storage {

struct LabChartHeader {
    qint64 firstLine = 0;             // first header line of the block
    qint64 intervalLine = 0;          // line of Interval= (0 if absent)
    qint64 channelTitleLine = 0;      // line of ChannelTitle= (0 if absent)
    qint64 unitNameLine = 0;          // line of UnitName= (0 if absent)
    double intervalS = 0.0;           // sample interval; 0 if absent
    QDateTime recordedAt;             // from ExcelDateTime=; invalid if absent
    QString timeFormat;               // "StartOfBlock", ...; empty if absent
    QStringList titles;               // channel names
    QStringList units;                // resolved unit per channel (see LabChartTextReader.h)
    std::vector<double> topValues;    // NaN where the file writes '*'
    std::vector<double> bottomValues; // NaN where the file writes '*'

    bool isEmpty() const { return firstLine == 0; }
    // Reads one "Key=\tvalue..." line; throws ImportError for malformed values.
    void addLine(std::string_view key, std::string_view values, qint64 line, const QString &file);
    // Checks the block has what the reader needs and resolves units.
    void finish(const QString &file);

private:
    QStringList m_unitNames;
    QStringList m_rangeUnits;
};

// True when a line is a LabChart header line ("Key=" before the first tab).
bool isLabChartHeaderLine(std::string_view line, std::string_view &key, std::string_view &values);

} // namespace sare::storage
