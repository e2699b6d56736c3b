#pragma once
// The fixed-width EDF/EDF+ header read and checked by the importer itself,
// before EDFlib: its own sizes against the file, so a damaged or truncated
// file gets a message naming the field or the data record where data stops.
// (The recorder's EdfFileLayout serves recovery and reports differently.)

#include <QDate>
#include <QString>
#include <QTime>
#include <vector>

namespace sare::storage {

struct EdfSignalHeader {
    QString label;
    QString unit;
    double physicalMin = 0.0;
    double physicalMax = 0.0;
    int digitalMin = 0;
    int digitalMax = 0;
    int samplesPerRecord = 0;
    qint64 offsetInRecord = 0; // bytes from the record start
    bool isAnnotation = false; // EDF+ "EDF Annotations"
};

struct EdfHeader {
    QString path;
    qint64 fileSize = 0;
    qint64 headerBytes = 0;
    qint64 records = 0;
    qint64 recordBytes = 0;
    double recordDurationS = 0.0;
    bool edfPlus = false;
    bool discontinuous = false; // EDF+D
    QDate startDate;
    QTime startTime; // whole seconds; EDF+ keeps the fraction in the first record's annotation
    std::vector<EdfSignalHeader> signalList;

    // Throws ImportError naming the file and the field, or the first data
    // record the file does not hold completely.
    static EdfHeader read(const QString &path);
};

} // namespace sare::storage
