#include "core/storage/EdfReader.h"

#include "core/storage/EdfLibTable.h"

#include "core/storage/EdfDiscontinuousReader.h"
#include "core/storage/EdfHeader.h"
#include "core/storage/ImportError.h"
#include "core/storage/LocalFile.h"
#include "core/storage/SampleMemory.h"
#include "core/storage/TextFile.h"

#include <QFile>
#include <QtEndian>
#include <algorithm>
#include <charconv>
#include <edflib.h>
#include <functional>
#include <mutex>

namespace sare::storage {

namespace {

constexpr qint64 kFixedHeaderBytes = 256;
constexpr qint64 kReadChunkSamples = 1 << 20;

QString edflibErrorText(int code)
{
    switch (code) {
    case EDFLIB_MALLOC_ERROR: return QStringLiteral("out of memory");
    case EDFLIB_NO_SUCH_FILE_OR_DIRECTORY: return QStringLiteral("no such file");
    case EDFLIB_FILE_CONTAINS_FORMAT_ERRORS:
        return QStringLiteral("the header or the annotations break the EDF/EDF+ rules "
                              "(EDFbrowser's header check names the field)");
    case EDFLIB_MAXFILES_REACHED: return QStringLiteral("too many EDF files open");
    case EDFLIB_FILE_READ_ERROR: return QStringLiteral("read error");
    case EDFLIB_FILE_ALREADY_OPENED: return QStringLiteral("file is already open");
    case EDFLIB_FILETYPE_ERROR: return QStringLiteral("not an EDF or BDF file");
    case EDFLIB_FILE_IS_DISCONTINUOUS: return QStringLiteral("EDF+D (discontinuous) files are not supported");
    default: return QStringLiteral("EDFlib error %1").arg(code);
    }
}

class EdfHandle {
public:
    explicit EdfHandle(int handle) : m_handle(handle) {}
    ~EdfHandle() { edfclose_file(m_handle); }
    EdfHandle(const EdfHandle &) = delete;
    EdfHandle &operator=(const EdfHandle &) = delete;
    int get() const { return m_handle; }

private:
    int m_handle;
};

QString trimmedText(const char *text)
{
    return QString::fromUtf8(text).trimmed();
}

// The ordinary signals of the checked header in EDFlib's order (it skips the
// annotation signals); empty when the two disagree on the layout, so EDFlib reads.
std::vector<const EdfSignalHeader *> layoutOf(const EdfHeader &checked, const edf_hdr_struct &header)
{
    std::vector<const EdfSignalHeader *> out;
    for (const EdfSignalHeader &s : checked.signalList)
        if (!s.isAnnotation)
            out.push_back(&s);
    if (int(out.size()) != header.edfsignals || checked.records != header.datarecords_in_file)
        return {};
    for (int s = 0; s < header.edfsignals; ++s)
        if (out[std::size_t(s)]->samplesPerRecord != header.signalparam[s].smp_in_datarecord)
            return {};
    return out;
}

// The samples of a continuous 16-bit EDF/EDF+ decoded from the mapped data
// records, record by record, instead of by EDFlib, which reads them a byte at
// a time through getc (43 % of `sare emg summary` on an EDF, docs/architecture.md,
// "Batch EMG summary"). The arithmetic is EDFlib 1.23's, so the values are the
// same to the bit: the digital value clamped to [dmin, dmax], then
// bitvalue * (offset + digital) with bitvalue = (pmax - pmin) / (dmax - dmin)
// and offset = pmax / bitvalue - dmax, from the header fields as EDFlib parsed
// them (tests/storage/tst_edfdirectsamples.cpp compares the two).
struct Scaling {
    double bitValue, offset;
    int digitalMin, digitalMax;
};

std::vector<Scaling> scalingOf(const edf_hdr_struct &header)
{
    std::vector<Scaling> scaling;
    for (int s = 0; s < header.edfsignals; ++s) {
        const edf_param_struct &p = header.signalparam[s];
        const double bitValue = (p.phys_max - p.phys_min) / double(p.dig_max - p.dig_min);
        scaling.push_back({bitValue, p.phys_max / bitValue - double(p.dig_max), p.dig_min, p.dig_max});
    }
    return scaling;
}

void decodeSamples(const QString &path, const EdfHeader &checked, const std::vector<Scaling> &scaling,
                   const std::vector<const EdfSignalHeader *> &layout, std::vector<Channel> &channels)
{
    const TextFile file(path);
    const std::string_view bytes = file.bytes();
    if (qint64(bytes.size()) < checked.headerBytes + checked.records * checked.recordBytes)
        throw ImportError::inFile(path,
                                  QStringLiteral("the file is shorter than its data records; was it cut "
                                                 "while being read?"));
    for (qint64 r = 0; r < checked.records; ++r) {
        const char *record = bytes.data() + checked.headerBytes + r * checked.recordBytes;
        for (std::size_t s = 0; s < layout.size(); ++s) {
            const Scaling &k = scaling[s];
            const char *in = record + layout[s]->offsetInRecord;
            double *out = channels[s].samples.data() + r * layout[s]->samplesPerRecord;
            for (int i = 0; i < layout[s]->samplesPerRecord; ++i) {
                const int digital =
                    std::clamp(int(qFromLittleEndian<qint16>(in + 2 * i)), k.digitalMin, k.digitalMax);
                out[i] = k.bitValue * (k.offset + double(digital));
            }
        }
    }
}

// The EDFlib session: header, annotations, and the samples unless `layout` comes back non-empty.
void readWithEdflib(const QString &path, const EdfHeader &checked, Recording &rec,
                    std::vector<const EdfSignalHeader *> &layout, std::vector<Scaling> &scaling,
                    qint64 &totalSamples, const std::function<void(qint64)> &progress);

} // namespace

EdfReader::EdfReader(ImportOptions options) : m_options(std::move(options)) {}

Recording EdfReader::read(const QString &path) const
{
    return reportingOutOfMemory(path, [&] { return readChecked(path); });
}

Recording EdfReader::readChecked(const QString &path) const
{
    const EdfHeader checked = EdfHeader::read(path); // names the field or record EDFlib would only refuse
    // The header's sizes were checked against the file, so this product cannot overflow.
    qint64 declaredSamples = 0;
    for (const EdfSignalHeader &s : checked.signalList)
        declaredSamples += s.isAnnotation ? 0 : checked.records * s.samplesPerRecord;
    if (declaredSamples > m_options.maxSamples)
        throw ImportError::inFile(path,
                                  QStringLiteral("%1 samples (%2 data records) exceed the import limit of %3 "
                                                 "samples; a larger recording must be split")
                                      .arg(declaredSamples)
                                      .arg(checked.records)
                                      .arg(m_options.maxSamples),
                                  QStringLiteral("number of data records"));
    if (checked.discontinuous)
        return EdfDiscontinuousReader(m_options).read(checked);

    Recording rec;
    std::vector<const EdfSignalHeader *> layout; // non-empty: decodeSamples after the session
    std::vector<Scaling> scaling;
    qint64 totalSamples = 0;
    const auto progress = [&](qint64 done) {
        if (m_options.progress && !m_options.progress(done, totalSamples))
            throw ImportError::cancelled(path);
    };
    {
        const std::lock_guard session(edflibTable()); // open to close (EdfLibTable.h)
        readWithEdflib(path, checked, rec, layout, scaling, totalSamples, progress);
    }
    if (!layout.empty()) {
        decodeSamples(path, checked, scaling, layout, rec.channels);
        progress(totalSamples);
    }
    return rec;
}

namespace {

void readWithEdflib(const QString &path, const EdfHeader &checked, Recording &rec,
                    std::vector<const EdfSignalHeader *> &layout, std::vector<Scaling> &scaling,
                    qint64 &totalSamples, const std::function<void(qint64)> &progress)
{
    auto header = std::make_unique<edf_hdr_struct>(); // about 250 kB: keep it off the stack
    if (edfopen_file_readonly(nativeFileName(path).constData(), header.get(), EDFLIB_READ_ALL_ANNOTATIONS) <
        0)
        throw ImportError::inFile(path, edflibErrorText(header->filetype));
    const EdfHandle handle(header->handle);

    rec.sourcePath = path;
    switch (header->filetype) {
    case EDFLIB_FILETYPE_EDF: rec.format = QStringLiteral("edf"); break;
    case EDFLIB_FILETYPE_EDFPLUS: rec.format = QStringLiteral("edf+"); break;
    case EDFLIB_FILETYPE_BDF: rec.format = QStringLiteral("bdf"); break;
    default: rec.format = QStringLiteral("bdf+"); break;
    }
    const QDate date(header->startdate_year, header->startdate_month, header->startdate_day);
    const QTime time(header->starttime_hour, header->starttime_minute, header->starttime_second);
    const qint64 subsecond = header->starttime_subsecond; // units of 100 ns
    rec.start = QDateTime(date, time, Qt::UTC).addMSecs(subsecond / 10000);
    rec.startSubMillisecondS = double(subsecond % 10000) / double(EDFLIB_TIME_DIMENSION);

    const double recordS = double(header->datarecord_duration) / double(EDFLIB_TIME_DIMENSION);
    if (header->edfsignals > 0 && recordS <= 0)
        throw ImportError::inFile(path, QStringLiteral("data records of 0 s cannot hold samples"),
                                  QStringLiteral("duration of a data record"));

    for (int s = 0; s < header->edfsignals; ++s)
        totalSamples += header->signalparam[s].smp_in_file;
    qint64 doneSamples = 0;

    // 16-bit files are decoded here from the mapped records; BDF (24-bit) and a
    // layout the two header readers disagree on go through EDFlib.
    const bool sixteenBit =
        header->filetype == EDFLIB_FILETYPE_EDF || header->filetype == EDFLIB_FILETYPE_EDFPLUS;
    if (sixteenBit && header->edfsignals > 0)
        layout = layoutOf(checked, *header);
    const bool direct = !layout.empty();
    if (direct)
        scaling = scalingOf(*header);
    for (int s = 0; s < header->edfsignals; ++s) {
        const edf_param_struct &p = header->signalparam[s];
        Channel ch;
        ch.name = trimmedText(p.label);
        ch.unit = trimmedText(p.physdimension);
        ch.sampleRateHz = double(p.smp_in_datarecord) / recordS;
        ch.physicalMin = p.phys_min;
        ch.physicalMax = p.phys_max;
        reserveSamples(ch.samples, std::size_t(p.smp_in_file));
        ch.samples.resize(std::size_t(p.smp_in_file));
        for (qint64 at = 0; !direct && at < p.smp_in_file; at += kReadChunkSamples) {
            const int n = int(std::min(kReadChunkSamples, p.smp_in_file - at));
            const int got = edfread_physical_samples(handle.get(), s, n, ch.samples.data() + at);
            if (got != n) {
                const qint64 record = (at + std::max(got, 0)) / std::max(p.smp_in_datarecord, 1) + 1;
                throw ImportError::atRecord(
                    path, record, ch.name,
                    QStringLiteral("could not read samples (EDFlib returned %1)").arg(got));
            }
            doneSamples += n;
            progress(doneSamples);
        }
        rec.channels.push_back(std::move(ch));
    }
    for (long long i = 0; i < header->annotations_in_file; ++i) {
        edf_annotation_struct a{};
        if (edf_get_annotation(handle.get(), int(i), &a) != 0)
            throw ImportError::inFile(path, QStringLiteral("annotation %1 cannot be read").arg(i + 1),
                                      QStringLiteral("EDF Annotations"));
        Event e;
        e.timeS = double(a.onset) / double(EDFLIB_TIME_DIMENSION); // EDFlib: relative to the sub-second start
        e.durationS = a.duration_l > 0 ? double(a.duration_l) / double(EDFLIB_TIME_DIMENSION) : 0.0;
        e.text = QString::fromUtf8(a.annotation).trimmed();
        rec.events.push_back(std::move(e));
    }
    if (!direct)
        progress(totalSamples);
}

} // namespace

bool EdfReader::looksLikeEdf(std::string_view head)
{
    if (head.size() < kFixedHeaderBytes || head.substr(0, 8) != "0       ")
        return false;
    const auto number = [&](std::size_t offset, std::size_t width, qint64 &out) {
        std::string_view f = head.substr(offset, width);
        while (!f.empty() && f.back() == ' ')
            f.remove_suffix(1);
        const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), out);
        return ec == std::errc() && ptr == f.data() + f.size();
    };
    qint64 headerBytes = 0, signalCount = 0;
    return number(184, 8, headerBytes) && number(252, 4, signalCount) && signalCount >= 0 &&
           headerBytes == kFixedHeaderBytes * (1 + signalCount);
}

} // namespace sare::storage
