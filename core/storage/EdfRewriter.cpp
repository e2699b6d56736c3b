#include "core/storage/EdfRewriter.h"

#include "core/storage/EdfFileLayout.h"

#include <QFile>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <edflib.h>
#include <memory>

namespace sare::storage {

namespace {

constexpr long long kUnusedDuration = -EDFLIB_TIME_DIMENSION; // EDFlib: "duration not present"
constexpr int kMaxAnnotationSignals = 64;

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
        if (edfopen_file_readonly(QFile::encodeName(path).constData(), m_header.get(),
                                  EDFLIB_READ_ALL_ANNOTATIONS) != 0)
            throw EdfFileError(
                QStringLiteral("%1: EDFlib cannot open it: %2").arg(path, openErrorText(m_header->filetype)));
    }
    ~EdfReadHandle() { edfclose_file(m_header->handle); }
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

void copyHeader(const QString &target, int out, const edf_hdr_struct &in)
{
    bool ok = true;
    for (int s = 0; s < in.edfsignals; ++s) {
        const edf_param_struct &p = in.signalparam[s];
        ok = ok && edf_set_samplefrequency(out, s, p.smp_in_datarecord) == 0;
        ok = ok && edf_set_physical_maximum(out, s, p.phys_max) == 0;
        ok = ok && edf_set_physical_minimum(out, s, p.phys_min) == 0;
        ok = ok && edf_set_digital_maximum(out, s, p.dig_max) == 0;
        ok = ok && edf_set_digital_minimum(out, s, p.dig_min) == 0;
        ok = ok && edf_set_label(out, s, p.label) == 0;
        ok = ok && edf_set_physical_dimension(out, s, p.physdimension) == 0;
        ok = ok && edf_set_transducer(out, s, p.transducer) == 0;
        ok = ok && edf_set_prefilter(out, s, p.prefilter) == 0;
    }
    const long long duration = in.datarecord_duration; // 100 ns units
    if (duration % 100 == 0)
        ok = ok && edf_set_datarecord_duration(out, int(duration / 100)) == 0;
    else
        ok = ok && edf_set_micro_datarecord_duration(out, int(duration / 10)) == 0;
    ok = ok && edf_set_startdatetime(out, in.startdate_year, in.startdate_month, in.startdate_day,
                                     in.starttime_hour, in.starttime_minute, in.starttime_second) == 0;
    ok = ok && edf_set_subsecond_starttime(out, int(in.starttime_subsecond)) == 0;
    ok = ok && edf_set_patientcode(out, in.patientcode) == 0;
    ok = ok && edf_set_patientname(out, in.patient_name) == 0;
    ok = ok && edf_set_patient_additional(out, in.patient_additional) == 0;
    if (std::strcmp(in.gender, "Male") == 0 || std::strcmp(in.gender, "Female") == 0)
        ok = ok && edf_set_gender(out, in.gender[0] == 'M' ? 1 : 0) == 0;
    if (in.birthdate_year > 0)
        ok = ok && edf_set_birthdate(out, in.birthdate_year, in.birthdate_month, in.birthdate_day) == 0;
    ok = ok && edf_set_admincode(out, in.admincode) == 0;
    ok = ok && edf_set_technician(out, in.technician) == 0;
    ok = ok && edf_set_equipment(out, in.equipment) == 0;
    ok = ok && edf_set_recording_additional(out, in.recording_additional) == 0;
    if (!ok)
        throw EdfFileError(QStringLiteral("%1: EDFlib rejected the copied header").arg(target));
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
                                           const std::vector<EdfAnnotationEntry> &annotations)
{
    const EdfReadHandle in(source);
    const edf_hdr_struct &hdr = in.header();
    const long long records = hdr.datarecords_in_file;
    if (records < 1)
        throw EdfFileError(QStringLiteral("%1: no data record to copy").arg(source));

    // EDFlib stores one annotation per annotation signal per record.
    const long long wanted = (qint64(annotations.size()) + records - 1) / records;
    const int annotationSignals = int(std::clamp<long long>(wanted, 1, kMaxAnnotationSignals));
    EdfRewriteResult result;
    result.annotationsWritten =
        int(std::min<long long>(qint64(annotations.size()), records * annotationSignals));
    result.annotationsNotWritten = int(annotations.size()) - result.annotationsWritten;

    const QByteArray targetName = QFile::encodeName(target);
    const int out = edfopen_file_writeonly(targetName.constData(), EDFLIB_FILETYPE_EDFPLUS, hdr.edfsignals);
    if (out < 0)
        throw EdfFileError(QStringLiteral("%1: cannot create (EDFlib error %2)").arg(target).arg(out));
    try {
        copyHeader(target, out, hdr);
        if (edf_set_number_of_annotation_signals(out, annotationSignals) != 0)
            throw EdfFileError(QStringLiteral("%1: EDFlib rejected %2 annotation signals")
                                   .arg(target)
                                   .arg(annotationSignals));
        std::vector<int> buffer;
        for (long long r = 0; r < records; ++r) {
            for (int s = 0; s < hdr.edfsignals; ++s) {
                const int n = hdr.signalparam[s].smp_in_datarecord;
                buffer.resize(std::size_t(n));
                if (edfread_digital_samples(in.handle(), s, n, buffer.data()) != n)
                    throw EdfFileError(
                        QStringLiteral("%1: cannot read record %2 of signal %3").arg(source).arg(r).arg(s));
                if (edfwrite_digital_samples(out, buffer.data()) != 0)
                    throw EdfFileError(QStringLiteral("%1: cannot write record %2").arg(target).arg(r));
            }
        }
        for (int i = 0; i < result.annotationsWritten; ++i) {
            const EdfAnnotationEntry &a = annotations[std::size_t(i)];
            if (edfwrite_annotation_utf8(out, a.onset100us, a.duration100us, a.text.toUtf8().constData()) !=
                0)
                throw EdfFileError(QStringLiteral("%1: cannot write annotation '%2'").arg(target, a.text));
        }
    } catch (...) {
        edfclose_file(out);
        QFile::remove(target);
        throw;
    }
    if (edfclose_file(out) != 0) {
        QFile::remove(target);
        throw EdfFileError(QStringLiteral("%1: EDFlib could not finalise the file").arg(target));
    }
    return result;
}

} // namespace sare::storage
