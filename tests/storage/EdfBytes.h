#pragma once
// EDF files built byte by byte for tests: any digital values, including
// those outside the declared digital range, which no writer would produce.
#include <QByteArray>
#include <QFile>
#include <QString>
#include <QtEndian>

#include <vector>

namespace sare::test {

struct EdfSignalBytes {
    QByteArray label;
    QByteArray unit;
    QByteArray physicalMin, physicalMax; // as written in the header, e.g. "-3.3"
    int digitalMin = -32768;
    int digitalMax = 32767;
    int samplesPerRecord = 0;
    std::vector<qint16>
        digital; // records * samplesPerRecord values; for annotations, the TAL bytes per record
    bool annotation = false;
};

inline QByteArray edfField(const QByteArray &text, int width)
{
    return text.left(width).leftJustified(width, ' ');
}

// Plain EDF, or EDF+C with `edfPlus`; 1 s records.
inline QByteArray edfBytes(const std::vector<EdfSignalBytes> &signalList, int records, bool edfPlus = false)
{
    const int ns = int(signalList.size());
    QByteArray h = edfField("0", 8) + edfField("X X X X", 80) + edfField("Startdate 01-JAN-2026 X X X", 80) +
                   edfField("01.01.26", 8) + edfField("00.00.00", 8) +
                   edfField(QByteArray::number(256 * (ns + 1)), 8) + edfField(edfPlus ? "EDF+C" : "", 44) +
                   edfField(QByteArray::number(records), 8) + edfField("1", 8) +
                   edfField(QByteArray::number(ns), 4);
    for (const auto &s : signalList)
        h += edfField(s.annotation ? "EDF Annotations" : s.label, 16);
    for (int k = 0; k < ns; ++k)
        h += edfField("", 80);
    for (const auto &s : signalList)
        h += edfField(s.unit, 8);
    for (const auto &s : signalList)
        h += edfField(s.physicalMin, 8);
    for (const auto &s : signalList)
        h += edfField(s.physicalMax, 8);
    for (const auto &s : signalList)
        h += edfField(QByteArray::number(s.digitalMin), 8);
    for (const auto &s : signalList)
        h += edfField(QByteArray::number(s.digitalMax), 8);
    for (int k = 0; k < ns; ++k)
        h += edfField("", 80);
    for (const auto &s : signalList)
        h += edfField(QByteArray::number(s.samplesPerRecord), 8);
    for (int k = 0; k < ns; ++k)
        h += edfField("", 32);
    for (int r = 0; r < records; ++r) {
        for (const auto &s : signalList) {
            if (s.annotation) {
                // The record's time-keeping TAL: "+r\x14\x14\0", padded with NULs.
                QByteArray tal = '+' + QByteArray::number(r) + "\x14\x14" + QByteArray(1, '\0');
                h += tal.leftJustified(2 * s.samplesPerRecord, '\0');
                continue;
            }
            for (int i = 0; i < s.samplesPerRecord; ++i) {
                char le[2];
                qToLittleEndian<qint16>(s.digital[std::size_t(r * s.samplesPerRecord + i)], le);
                h.append(le, 2);
            }
        }
    }
    return h;
}

inline bool writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

} // namespace sare::test
