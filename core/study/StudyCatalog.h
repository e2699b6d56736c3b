#pragma once
// A study server's catalogue (schema 10, docs/multisite.md): the studies it holds, each with the
// folder where its recordings are kept by content hash, the sites that pushed to it, and the
// sessions of a study with their site. Works on any studio database (a PostgreSQL server, or an
// SQLite file used as one); a site's own database simply holds no study.

#include <QDateTime>
#include <QList>
#include <QSqlDatabase>
#include <QString>
#include <QStringList>
#include <optional>

namespace sare::study {

struct StudyRecord {
    qint64 id = 0;
    QString name;
    QString fileStore; // absolute folder, reachable from every machine that pushes or reports
    QDateTime createdUtc;
    QString createdBy;
};

struct SiteRecord {
    qint64 id = 0;
    QString name;
    QString databaseId; // the site database's studio_identity id
    QDateTime firstPushUtc;
};

struct StudySessionRef {
    qint64 sessionId = 0; // on this database
    qint64 siteId = 0;
    QString site;
    QString uid; // the session's global id (the site database's id and its row id there)
    QString protocol;
    QDateTime startedUtc;
};

// A new study; nullopt with *error for an empty or taken name, or a file store that is not an
// existing, writable folder (given as an absolute path).
std::optional<qint64> createStudy(QSqlDatabase &db, const QString &name, const QString &fileStore,
                                  const QString &createdBy, QString *error);
QList<StudyRecord> studies(QSqlDatabase &db, QString *error);
// The study called `name`, or with an empty name the only one; nullopt with *error naming the
// studies there are.
std::optional<StudyRecord> resolveStudy(QSqlDatabase &db, const QString &name, QString *error);
QList<SiteRecord> sites(QSqlDatabase &db, QString *error);
// The study's sessions, by site name then start; `siteNames` empty: every site. An unknown site
// name is an error, so a typo never reports on fewer sites than asked.
std::optional<QList<StudySessionRef>> studySessions(QSqlDatabase &db, qint64 studyId,
                                                    const QStringList &siteNames, QString *error);

} // namespace sare::study
