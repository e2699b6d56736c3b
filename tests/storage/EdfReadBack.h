#pragma once
// Test support: reads an EDF+ file back with EDFlib directly (not through the
// code under test), every signal in physical units and every annotation.

#include <QByteArray>
#include <QFile>
#include <QString>
#include <edflib.h>
#include <memory>
#include <vector>

namespace sare::storage::test {

struct EdfReadBack {
    int openResult = -1;
    std::unique_ptr<edf_hdr_struct> header = std::make_unique<edf_hdr_struct>();
    std::vector<std::vector<double>> samples; // per ordinary signal
    std::vector<edf_annotation_struct> annotations;

    double sampleRateHz(int s) const
    {
        return double(header->signalparam[s].smp_in_datarecord) * double(EDFLIB_TIME_DIMENSION) /
               double(header->datarecord_duration);
    }
    double stepOf(int s) const
    {
        const edf_param_struct &p = header->signalparam[s];
        return (p.phys_max - p.phys_min) / double(p.dig_max - p.dig_min);
    }
    const edf_annotation_struct *findAnnotation(const char *text) const
    {
        for (const edf_annotation_struct &a : annotations) {
            if (QByteArray(a.annotation) == text)
                return &a;
        }
        return nullptr;
    }
};

inline EdfReadBack readEdf(const QString &path)
{
    EdfReadBack r;
    r.openResult = edfopen_file_readonly(QFile::encodeName(path).constData(), r.header.get(),
                                         EDFLIB_READ_ALL_ANNOTATIONS);
    if (r.openResult != 0)
        return r;
    const int h = r.header->handle;
    for (int s = 0; s < r.header->edfsignals; ++s) {
        std::vector<double> values(std::size_t(r.header->signalparam[s].smp_in_file));
        const int n = edfread_physical_samples(h, s, int(values.size()), values.data());
        values.resize(n < 0 ? 0 : std::size_t(n));
        r.samples.push_back(std::move(values));
    }
    for (long long i = 0; i < r.header->annotations_in_file; ++i) {
        edf_annotation_struct a{};
        if (edf_get_annotation(h, int(i), &a) == 0)
            r.annotations.push_back(a);
    }
    edfclose_file(h);
    return r;
}

} // namespace sare::storage::test
