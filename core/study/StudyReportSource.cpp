#include "core/study/StudyReportSource.h"

#include "core/report/PooledTrialResultWriters.h"
#include "core/report/TrialResultJson.h"
#include "core/storage/DatabaseLocation.h"
#include "core/storage/TrialStore.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <stdexcept>

namespace sare::study {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sare::study::StudyReportSource", text);
}

// The stored results.json text back as the model; nullopt with *why when it cannot be.
std::optional<report::TrialResult> parseStored(const QByteArray &json, QString *why)
{
    QJsonParseError parse;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parse);
    if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
        *why = tr("its stored result is not JSON (%1 at byte %2)").arg(parse.errorString()).arg(parse.offset);
        return std::nullopt;
    }
    try {
        return report::trialResultFromJson(doc.object());
    } catch (const std::invalid_argument &e) {
        *why = tr("its stored result cannot be read: %1").arg(QString::fromUtf8(e.what()));
        return std::nullopt;
    }
}

} // namespace

std::optional<StudyReportSources> loadStudyReportSources(storage::StudioDatabase &db,
                                                         const QString &studyName,
                                                         const QStringList &siteNames, QString *error)
{
    QSqlDatabase connection = db.connection();
    const std::optional<StudyRecord> study = resolveStudy(connection, studyName, error);
    if (!study)
        return std::nullopt;
    const std::optional<QList<StudySessionRef>> sessions =
        studySessions(connection, study->id, siteNames, error);
    if (!sessions)
        return std::nullopt;
    StudyReportSources out;
    out.study = *study;
    out.sites = siteNames;
    const storage::TrialStore store(db);
    for (const StudySessionRef &ref : *sessions) {
        const QList<storage::StoredResult> results = store.results(ref.sessionId);
        if (results.isEmpty()) {
            out.skipped.append({ref.sessionId, ref.site, ref.uid, tr("no result stored yet")});
            continue;
        }
        QString why;
        std::optional<report::TrialResult> result = parseStored(results.last().json, &why);
        if (!result) {
            out.skipped.append({ref.sessionId, ref.site, ref.uid, why});
            continue;
        }
        out.sources.push_back({ref.site, ref.sessionId, ref.uid, std::move(*result)});
    }
    return out;
}

std::optional<StudyReport> buildStudyReport(const QString &database, const QString &studyName,
                                            const QStringList &siteNames, QString *error)
{
    if (!storage::databaseExists(database)) {
        *error = tr("%1: no such database").arg(database);
        return std::nullopt;
    }
    QString why;
    std::optional<StudyReportSources> sources;
    {
        const auto db = storage::StudioDatabase::openReadOnly(database, &why);
        if (!db) {
            *error = why;
            return std::nullopt;
        }
        sources = loadStudyReportSources(*db, studyName, siteNames, &why);
    }
    if (!sources) {
        *error = tr("%1: %2").arg(storage::databaseDisplayName(database), why);
        return std::nullopt;
    }
    if (sources->sources.empty()) {
        QStringList skipped;
        for (const SkippedStudySession &k : sources->skipped)
            skipped << skippedSessionText(k);
        *error = tr("study %1%2 has no session with a stored result%3")
                     .arg(sources->study.name,
                          siteNames.isEmpty() ? QString()
                                              : tr(" (sites %1)").arg(siteNames.join(QStringLiteral(", "))),
                          skipped.isEmpty() ? QString()
                                            : QStringLiteral(": ") + skipped.join(QStringLiteral("; ")));
        return std::nullopt;
    }
    try {
        report::PooledTrialResult pooled = report::poolTrialResults(sources->sources);
        return StudyReport{std::move(*sources), std::move(pooled)};
    } catch (const std::invalid_argument &e) {
        *error = tr("study %1: %2").arg(sources->study.name, QString::fromUtf8(e.what()));
        return std::nullopt;
    }
}

QJsonObject studyReportJson(const StudyReport &report)
{
    QJsonObject out = report::pooledToJson(report.pooled);
    QJsonArray skipped;
    for (const SkippedStudySession &k : report.sources.skipped)
        skipped.append(
            QJsonObject{{"site", k.site}, {"session", k.sessionId}, {"uid", k.uid}, {"reason", k.reason}});
    out.insert("study", report.sources.study.name);
    out.insert("skipped_sessions", skipped);
    return out;
}

QString skippedSessionText(const SkippedStudySession &s)
{
    const QString where =
        s.uid.isEmpty() ? tr("site %1").arg(s.site) : tr("site %1, uid %2").arg(s.site, s.uid);
    return tr("session %1 (%2): %3").arg(s.sessionId).arg(where, s.reason);
}

} // namespace sare::study
