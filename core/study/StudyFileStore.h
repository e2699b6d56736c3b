#pragma once
// Where a study keeps its recordings (docs/multisite.md): a folder named by the study's settings,
// each file stored once under its SHA-256, <store>/<first 2 hex digits>/<64 hex digits>.<suffix>,
// never as a blob in the database. A copy is written beside its final name, checked against the
// hash the site registered, flushed to disk and only then renamed into place, so a push killed
// halfway leaves no half file under a hash name (at most a *.part file that the next copy
// replaces), and a file already there is not copied again.

#include <QString>
#include <optional>

namespace sare::study {

struct StoredRecording {
    QString path;        // absolute, in the store
    bool copied = false; // false: it was there already
    qint64 bytes = 0;
};

class StudyFileStore {
public:
    explicit StudyFileStore(QString folder);

    QString pathFor(const QString &sha256, const QString &suffix) const;

    // Stores `source`, whose registered SHA-256 is `sha256` (64 lower-case hex digits). nullopt
    // with *error when the source is missing or no longer has that hash (it changed since it was
    // registered), or the store cannot be written.
    std::optional<StoredRecording> store(const QString &source, const QString &sha256, QString *error) const;

private:
    QString m_folder;
};

} // namespace sare::study
