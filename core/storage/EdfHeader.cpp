#include "core/storage/EdfHeader.h"

#include "core/storage/ImportError.h"

#include <QByteArray>
#include <QFile>

namespace sare::storage {

namespace {

constexpr qint64 kFixedHeaderBytes = 256;
constexpr qint64 kSignalHeaderBytes = 256;
constexpr qint64 kMaxSignals = 640; // EDFLIB_MAXSIGNALS

class Fields {
public:
    Fields(const QString &path, const QByteArray &bytes) : m_path(path), m_bytes(bytes) {}

    QString text(qint64 offset, qint64 width) const
    {
        return QString::fromLatin1(m_bytes.mid(offset, width)).trimmed();
    }
    qint64 integer(qint64 offset, qint64 width, const char *name) const
    {
        bool ok = false;
        const QString t = text(offset, width);
        const qint64 v = t.toLongLong(&ok);
        if (!ok)
            throw ImportError::inFile(m_path, QStringLiteral("'%1' is not a whole number").arg(t),
                                      QString::fromLatin1(name));
        return v;
    }
    double number(qint64 offset, qint64 width, const char *name) const
    {
        bool ok = false;
        const QString t = text(offset, width);
        const double v = t.toDouble(&ok);
        if (!ok)
            throw ImportError::inFile(m_path, QStringLiteral("'%1' is not a number").arg(t),
                                      QString::fromLatin1(name));
        return v;
    }

private:
    const QString &m_path;
    const QByteArray &m_bytes;
};

QDate parseStartDate(const QString &text)
{
    // dd.mm.yy; EDF's clipping date: 85-99 are 1985-1999, 00-84 are 2000-2084.
    const QStringList parts = text.split(QLatin1Char('.'));
    if (parts.size() != 3)
        return {};
    const int yy = parts[2].toInt();
    return QDate(yy >= 85 ? 1900 + yy : 2000 + yy, parts[1].toInt(), parts[0].toInt());
}

} // namespace

EdfHeader EdfHeader::read(const QString &path)
{
    QFile file(path);
    if (!file.exists())
        throw ImportError::inFile(path, QStringLiteral("no such file"));
    if (!file.open(QIODevice::ReadOnly))
        throw ImportError::inFile(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
    EdfHeader h;
    h.path = path;
    h.fileSize = file.size();
    if (h.fileSize == 0)
        throw ImportError::inFile(path, QStringLiteral("file is empty"));
    const QByteArray fixed = file.read(kFixedHeaderBytes);
    if (fixed.size() < kFixedHeaderBytes)
        throw ImportError::inFile(
            path, QStringLiteral("file has %1 bytes, less than the 256-byte EDF header").arg(fixed.size()));
    const Fields head(path, fixed);
    if (!fixed.startsWith("0       "))
        throw ImportError::inFile(path, QStringLiteral("'%1', EDF files start with '0'").arg(head.text(0, 8)),
                                  QStringLiteral("version"));
    const QString reserved = head.text(192, 44);
    h.edfPlus = reserved.startsWith(QLatin1String("EDF+"));
    h.discontinuous = reserved.startsWith(QLatin1String("EDF+D"));
    h.startDate = parseStartDate(head.text(168, 8));
    h.startTime = QTime::fromString(head.text(176, 8), QStringLiteral("HH.mm.ss"));
    if (!h.startDate.isValid())
        throw ImportError::inFile(path, QStringLiteral("'%1' is not a dd.mm.yy date").arg(head.text(168, 8)),
                                  QStringLiteral("startdate"));
    if (!h.startTime.isValid())
        throw ImportError::inFile(path, QStringLiteral("'%1' is not a hh.mm.ss time").arg(head.text(176, 8)),
                                  QStringLiteral("starttime"));
    h.headerBytes = head.integer(184, 8, "number of bytes in header");
    h.records = head.integer(236, 8, "number of data records");
    h.recordDurationS = head.number(244, 8, "duration of a data record");
    const qint64 signalCount = head.integer(252, 4, "number of signals");
    if (signalCount < 0 || signalCount > kMaxSignals)
        throw ImportError::inFile(path,
                                  QStringLiteral("%1 is outside 0 to %2").arg(signalCount).arg(kMaxSignals),
                                  QStringLiteral("number of signals"));
    if (h.headerBytes != kFixedHeaderBytes + signalCount * kSignalHeaderBytes)
        throw ImportError::inFile(path,
                                  QStringLiteral("%1 does not match %2 signals (expected %3)")
                                      .arg(h.headerBytes)
                                      .arg(signalCount)
                                      .arg(kFixedHeaderBytes + signalCount * kSignalHeaderBytes),
                                  QStringLiteral("number of bytes in header"));
    if (h.records < 0)
        throw ImportError::inFile(
            path,
            QStringLiteral("%1: the recording was not closed; `sare recover` can repair it").arg(h.records),
            QStringLiteral("number of data records"));
    if (h.recordDurationS < 0)
        throw ImportError::inFile(path, QStringLiteral("%1 is negative").arg(h.recordDurationS),
                                  QStringLiteral("duration of a data record"));

    const QByteArray signalBytes = file.read(signalCount * kSignalHeaderBytes);
    if (signalBytes.size() < signalCount * kSignalHeaderBytes)
        throw ImportError::inFile(
            path, QStringLiteral("file ends inside the signal headers (%1 bytes, header needs %2)")
                      .arg(h.fileSize)
                      .arg(h.headerBytes));
    // Signal fields are stored field by field: all labels, then all transducers, ...
    const Fields sig(path, signalBytes);
    const qint64 n = signalCount;
    for (qint64 i = 0; i < n; ++i) {
        EdfSignalHeader s;
        s.label = sig.text(i * 16, 16);
        s.isAnnotation = h.edfPlus && s.label == QLatin1String("EDF Annotations");
        s.unit = sig.text(n * 96 + i * 8, 8);
        s.physicalMin = sig.number(n * 104 + i * 8, 8, "physical minimum");
        s.physicalMax = sig.number(n * 112 + i * 8, 8, "physical maximum");
        s.digitalMin = int(sig.integer(n * 120 + i * 8, 8, "digital minimum"));
        s.digitalMax = int(sig.integer(n * 128 + i * 8, 8, "digital maximum"));
        s.samplesPerRecord = int(sig.integer(n * 216 + i * 8, 8, "number of samples in each data record"));
        if (s.samplesPerRecord < 0)
            throw ImportError::inFile(
                path, QStringLiteral("%1 is negative for signal '%2'").arg(s.samplesPerRecord).arg(s.label),
                QStringLiteral("number of samples in each data record"));
        s.offsetInRecord = h.recordBytes;
        h.recordBytes += 2 * qint64(s.samplesPerRecord);
        h.signalList.push_back(s);
    }

    const qint64 dataBytes = h.fileSize - h.headerBytes;
    const qint64 expected = h.records * h.recordBytes;
    if (h.recordBytes <= 0 || dataBytes == expected)
        return h;
    if (dataBytes > expected)
        throw ImportError::inFile(path,
                                  QStringLiteral("%1 bytes follow the last of %2 data records")
                                      .arg(dataBytes - expected)
                                      .arg(h.records),
                                  QStringLiteral("number of data records"));
    const qint64 complete = std::max<qint64>(0, dataBytes) / h.recordBytes;
    const qint64 partial = std::max<qint64>(0, dataBytes) % h.recordBytes;
    throw ImportError::atRecord(
        path, complete + 1, {},
        QStringLiteral("file is truncated: it ends %1 bytes into data record %2 of %3 (%4 bytes each)")
            .arg(partial)
            .arg(complete + 1)
            .arg(h.records)
            .arg(h.recordBytes));
}

} // namespace sare::storage
