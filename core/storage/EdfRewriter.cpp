#include "core/storage/EdfRewriter.h"

#include "core/storage/EdfFileLayout.h"
#include "core/storage/EdfTal.h"
#include "core/storage/SafeFileReplace.h"

#include <QFile>

#include "core/storage/EdfLibTable.h"
#include <algorithm>
#include <cmath>
#include <cstring>

#include <edflib.h>
#include <iterator>
#include <memory>

namespace sare::storage {

namespace {

constexpr long long kUnusedDuration = -EDFLIB_TIME_DIMENSION; // EDFlib: "duration not present"

QString openErrorText(int code)
{
    switch (code) {
    case EDFLIB_MALLOC_ERROR: return QStringLiteral("out of memory");
    case EDFLIB_NO_SUCH_FILE_OR_DIRECTORY: return QStringLiteral("no such file");
    case EDFLIB_FILE_CONTAINS_FORMAT_ERRORS: return QStringLiteral("the file contains format errors");
    case EDFLIB_MAXFILES_REACHED: return QStringLiteral("too many EDF files open");
    case EDFLIB_FILE_READ_ERROR: return QStringLiteral("read error");
    case EDFLIB_FILE_ALREADY_OPENED: return QStringLiteral("the file is already open");
    case EDFLIB_FILE_IS_DISCONTINUOUS: return QStringLiteral("the file is discontinuous (EDF+D)");
    default: return QStringLiteral("EDFlib error %1").arg(code);
    }
}

// An EDFlib read handle that closes itself.
class EdfReadHandle {
public:
    explicit EdfReadHandle(const QString &path) : m_header(std::make_unique<edf_hdr_struct>())
    {
        const std::lock_guard table(edflibTable());
        if (edfopen_file_readonly(QFile::encodeName(path).constData(), m_header.get(),
                                  EDFLIB_READ_ALL_ANNOTATIONS) != 0)
            throw EdfFileError(
                QStringLiteral("%1: EDFlib cannot open it: %2").arg(path, openErrorText(m_header->filetype)));
    }
    ~EdfReadHandle()
    {
        const std::lock_guard table(edflibTable());
        edfclose_file(m_header->handle);
    }
    EdfReadHandle(const EdfReadHandle &) = delete;
    EdfReadHandle &operator=(const EdfReadHandle &) = delete;

    const edf_hdr_struct &header() const { return *m_header; }
    int handle() const { return m_header->handle; }

private:
    std::unique_ptr<edf_hdr_struct> m_header;
};

qint64 toUnits100us(long long units100ns)
{
    return std::llround(double(units100ns) / 1000.0);
}

// The per-signal header columns of EDF, in order (label ... reserved), and their widths.
constexpr int kColumnWidths[] = {16, 80, 8, 8, 8, 8, 8, 80, 8, 32};
constexpr int kPhysMinColumn = 3, kPhysMaxColumn = 4, kDigMinColumn = 5, kDigMaxColumn = 6;
constexpr qint64 kFixedHeaderBytes = 256;
constexpr qint64 kMinAnnotationSamples = 57;         // what EDFlib gives one annotation signal
constexpr qint64 kMaxRecordBytes = 10 * 1024 * 1024; // EDFlib's reader refuses larger records

// The digital value nearest physical zero of signal i (for a made-up record).
qint16 digitalNearZero(const QByteArray &header, qint64 signalCount, qint64 i)
{
    const auto value = [&](int column) {
        qint64 offset = kFixedHeaderBytes;
        for (int c = 0; c < column; ++c)
            offset += kColumnWidths[c] * signalCount;
        return header.mid(offset + i * kColumnWidths[column], kColumnWidths[column]).trimmed().toDouble();
    };
    const double pMin = value(kPhysMinColumn), pMax = value(kPhysMaxColumn);
    const double dMin = value(kDigMinColumn), dMax = value(kDigMaxColumn);
    if (pMax == pMin || dMax == dMin)
        return 0;
    const double d = dMin + (0.0 - pMin) * (dMax - dMin) / (pMax - pMin);
    return qint16(std::clamp<long>(std::lround(d), long(std::min(dMin, dMax)), long(std::max(dMin, dMax))));
}

// The new header: the fixed part with the new sizes, then each column of the
// ordinary signals followed by the one annotation signal's entry.
QByteArray rewrittenHeader(const QByteArray &header, const EdfFileLayout &layout,
                           const std::vector<qint64> &ordinary, qint64 records, qint64 annotationSamples)
{
    const qint64 signalCount = qint64(layout.signalList.size());
    const qint64 outSignals = qint64(ordinary.size()) + 1;
    QByteArray out = header.left(kFixedHeaderBytes);
    out.replace(184, 8, QByteArray::number(kFixedHeaderBytes * (1 + outSignals)).leftJustified(8, ' '));
    out.replace(EdfFileLayout::kRecordCountOffset, 8, QByteArray::number(records).leftJustified(8, ' '));
    out.replace(252, 4, QByteArray::number(outSignals).leftJustified(4, ' '));
    if (!layout.edfPlus)
        out.replace(192, 44, QByteArray("EDF+C").leftJustified(44, ' '));
    const QByteArray annotationColumns[] = {"EDF Annotations",
                                            "",
                                            "",
                                            "-1",
                                            "1",
                                            "-32768",
                                            "32767",
                                            "",
                                            QByteArray::number(annotationSamples),
                                            ""};
    qint64 columnStart = kFixedHeaderBytes;
    for (int c = 0; c < int(std::size(kColumnWidths)); ++c) {
        const int width = kColumnWidths[c];
        for (qint64 i : ordinary)
            out += header.mid(columnStart + i * width, width);
        out += annotationColumns[c].leftJustified(width, ' ');
        columnStart += width * signalCount;
    }
    return out;
}

} // namespace

std::vector<EdfAnnotationEntry> readEdfAnnotations(const QString &path)
{
    const EdfReadHandle in(path);
    std::vector<EdfAnnotationEntry> entries;
    for (long long i = 0; i < in.header().annotations_in_file; ++i) {
        edf_annotation_struct a{};
        if (edf_get_annotation(in.handle(), int(i), &a) != 0)
            throw EdfFileError(QStringLiteral("%1: cannot read annotation %2").arg(path).arg(i));
        entries.push_back({toUnits100us(a.onset),
                           a.duration_l == kUnusedDuration ? -1 : toUnits100us(a.duration_l),
                           QString::fromUtf8(a.annotation)});
    }
    return entries;
}

EdfRewriteResult rewriteEdfWithAnnotations(const QString &source, const QString &target,
                                           std::vector<EdfAnnotationEntry> annotations)
{
    const EdfFileLayout layout = EdfFileLayout::read(source);
    if (layout.discontinuous)
        throw EdfFileError(QStringLiteral("%1: EDF+D (discontinuous) files are not rewritten").arg(source));
    // Before a record is built: a header (a journal's copy, say) of 99,999,999 samples per
    // signal would make one of gigabytes, more than EDFlib writes or reads.
    if (layout.recordBytes() > kMaxRecordBytes)
        throw EdfFileError(QStringLiteral("%1: a data record of %2 bytes is larger than 10 MB; not rewritten")
                               .arg(source)
                               .arg(layout.recordBytes()));
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly))
        throw EdfFileError(QStringLiteral("%1: cannot read: %2").arg(source, in.errorString()));
    const QByteArray header = in.read(layout.headerBytes);
    if (header.size() != layout.headerBytes)
        throw EdfFileError(QStringLiteral("%1: cannot read its header: %2").arg(source, in.errorString()));
    const qint64 records = layout.completeRecordsOnDisk();
    const qint64 outRecords = std::max<qint64>(records, 1);
    const qint64 duration100ns = edfDecimalTo100ns(
        header.mid(244, 8), source, QStringLiteral("header field 'duration of a data record'"));

    std::vector<qint64> ordinary; // indices of the signals copied, and where each starts in a record
    std::vector<qint64> byteOffset;
    qint64 offset = 0;
    for (qint64 i = 0; i < qint64(layout.signalList.size()); ++i) {
        byteOffset.push_back(offset);
        offset += qint64(layout.signalList[std::size_t(i)].samplesPerRecord) * EdfFileLayout::kBytesPerSample;
        if (!layout.signalList[std::size_t(i)].isAnnotation)
            ordinary.push_back(i);
    }
    if (ordinary.empty())
        throw EdfFileError(QStringLiteral("%1: no ordinary signal to copy").arg(source));
    const auto bytesOf = [&](qint64 i) {
        return qint64(layout.signalList[std::size_t(i)].samplesPerRecord) * EdfFileLayout::kBytesPerSample;
    };
    QByteArray record(layout.recordBytes(), '\0');
    qint64 startOffset = 0;
    if (records > 0) {
        if (in.read(record.data(), record.size()) != record.size())
            throw EdfFileError(
                QStringLiteral("%1: cannot read data record 0: %2").arg(source, in.errorString()));
        startOffset = edfStartOffset(record, layout);
    } else {
        for (qint64 i : ordinary) { // a made-up record of the values nearest zero
            const qint16 v = digitalNearZero(header, qint64(layout.signalList.size()), i);
            for (qint64 k = 0; k < bytesOf(i); k += 2) {
                record[byteOffset[std::size_t(i)] + k] = char(v & 0xff);
                record[byteOffset[std::size_t(i)] + k + 1] = char((v >> 8) & 0xff);
            }
        }
    }

    // Every record holds its time-keeping TAL and an even share of the annotations, in onset order.
    std::stable_sort(
        annotations.begin(), annotations.end(),
        [](const EdfAnnotationEntry &a, const EdfAnnotationEntry &b) { return a.onset100us < b.onset100us; });
    const qint64 perRecord = (qint64(annotations.size()) + outRecords - 1) / outRecords;
    const auto annotationBytesOf = [&](qint64 r) {
        QByteArray bytes = edfTimeKeepingTal(startOffset + r * duration100ns);
        const qint64 first = r * perRecord;
        for (qint64 i = first; i < std::min<qint64>(first + perRecord, qint64(annotations.size())); ++i)
            bytes += edfAnnotationTal(annotations[std::size_t(i)], startOffset);
        return bytes;
    };
    qint64 annotationSamples = kMinAnnotationSamples;
    for (qint64 r = 0; r < std::min<qint64>(outRecords, qint64(annotations.size()) + 1); ++r)
        annotationSamples = std::max<qint64>(annotationSamples, (annotationBytesOf(r).size() + 1) / 2);
    qint64 ordinaryBytes = 0;
    for (qint64 i : ordinary)
        ordinaryBytes += bytesOf(i);
    if (ordinaryBytes + 2 * annotationSamples > kMaxRecordBytes)
        throw EdfFileError(
            QStringLiteral("%1: %2 annotations over %3 data records would make a record larger "
                           "than 10 MB; not rewritten")
                .arg(target)
                .arg(annotations.size())
                .arg(outRecords));

    QFile file(target);
    if (!file.open(QIODevice::WriteOnly | QIODevice::NewOnly))
        throw EdfFileError(QStringLiteral("%1: cannot create: %2").arg(target, file.errorString()));
    try {
        const auto write = [&](const QByteArray &bytes) { writeFully(file, bytes); };
        write(rewrittenHeader(header, layout, ordinary, outRecords, annotationSamples));
        QByteArray chunk;
        for (qint64 r = 0; r < outRecords; ++r) {
            if (r > 0 && in.read(record.data(), record.size()) != record.size())
                throw EdfFileError(QStringLiteral("%1: cannot read data record %2: %3")
                                       .arg(source)
                                       .arg(r)
                                       .arg(in.errorString()));
            chunk.clear();
            for (qint64 i : ordinary)
                chunk.append(record.constData() + byteOffset[std::size_t(i)], bytesOf(i));
            chunk += annotationBytesOf(r).leftJustified(annotationSamples * 2, '\0');
            write(chunk);
        }
        flushFully(file);
    } catch (...) {
        file.close();
        QFile::remove(target);
        throw;
    }
    file.close();
    EdfRewriteResult result;
    result.annotationsWritten = int(annotations.size());
    result.paddedRecord = records == 0;
    return result;
}

} // namespace sare::storage
