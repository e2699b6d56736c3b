#include "core/report/PooledTrialResult.h"

#include "core/report/TrialGroupStatistics.h"

#include <QHash>
#include <QJsonObject>
#include <QStringList>

#include <stdexcept>

namespace sare::report {

namespace {

QString sessionName(const PooledSource &s)
{
    return QStringLiteral("session %1 (site %2)").arg(s.sessionId).arg(s.site);
}

// The pipeline settings that differ, by their results.json names ("bandpass_low_hz 50 against 20").
QString pipelineDifference(const emg::EmgPipelineSettings &a, const emg::EmgPipelineSettings &b)
{
    const QJsonObject ja = a.toJson();
    const QJsonObject jb = b.toJson();
    QStringList keys = ja.keys();
    for (const QString &k : jb.keys())
        if (!keys.contains(k))
            keys << k;
    QStringList differ;
    for (const QString &k : keys)
        if (ja.value(k) != jb.value(k))
            differ << QStringLiteral("%1 %2 against %3")
                          .arg(k, ja.value(k).toVariant().toString(), jb.value(k).toVariant().toString());
    return differ.join(QStringLiteral(", "));
}

// Refuses `s` when it was analysed otherwise than `first`, naming both.
void checkSameAnalysis(const PooledSource &first, const PooledSource &s)
{
    const auto refuse = [&](const QString &what) {
        throw std::invalid_argument(
            QStringLiteral("cannot pool %1 with %2: %3; their E's are not on one scale")
                .arg(sessionName(s), sessionName(first), what)
                .toStdString());
    };
    const QString pipeline = pipelineDifference(s.result.pipeline, first.result.pipeline);
    if (!pipeline.isEmpty())
        refuse(QStringLiteral("analysed with other EMG pipeline settings (%1)").arg(pipeline));
    // MDF/MNF slopes from other spectral settings are not on one scale either; a result made
    // before the spectral stage has none, and its subjects only stay out of the fatigue comparison.
    if (s.result.spectral && first.result.spectral &&
        s.result.spectral->toJson() != first.result.spectral->toJson())
        refuse(QStringLiteral("analysed with other spectral fatigue settings (%1 against %2)")
                   .arg(s.result.spectral->describe(), first.result.spectral->describe()));
    if (s.result.normalisation != first.result.normalisation)
        refuse(QStringLiteral("normalised by %1 against %2")
                   .arg(emg::normalisationMethodName(s.result.normalisation),
                        emg::normalisationMethodName(first.result.normalisation)));
    if (s.result.confidenceLevel != first.result.confidenceLevel)
        refuse(QStringLiteral("a confidence level of %1 against %2")
                   .arg(s.result.confidenceLevel)
                   .arg(first.result.confidenceLevel));
}

SiteBreakdown &siteEntry(std::vector<SiteBreakdown> &sites, const QString &site)
{
    for (SiteBreakdown &s : sites)
        if (s.site == site)
            return s;
    sites.push_back({site, {}, 0, std::nullopt});
    return sites.back();
}

} // namespace

QString pooledSubjectLabel(const QString &site, const QString &subject)
{
    return site + QLatin1Char('/') + subject;
}

const PooledSubjectOrigin *PooledTrialResult::originOf(const QString &pooledSubject) const
{
    for (std::size_t i = 0; i < pooled.subjects.size() && i < origin.size(); ++i)
        if (pooled.subjects[i].subject == pooledSubject)
            return &origin[i];
    return nullptr;
}

PooledTrialResult poolTrialResults(std::span<const PooledSource> sources)
{
    if (sources.empty())
        throw std::invalid_argument("nothing to pool: no session with a result");
    const PooledSource &first = sources.front();
    PooledTrialResult out;
    TrialResult &pooled = out.pooled;
    pooled.normalisation = first.result.normalisation;
    pooled.pipeline = first.result.pipeline;
    for (const PooledSource &s : sources)
        if (!pooled.spectral)
            pooled.spectral = s.result.spectral;
    pooled.confidenceLevel = first.result.confidenceLevel;
    QStringList protocols;
    QHash<QString, qint64> labelSession; // pooled label -> the session it came from
    std::vector<std::vector<SubjectResult>> siteSubjects;
    for (const PooledSource &s : sources) {
        if (s.site.trimmed().isEmpty())
            throw std::invalid_argument(
                QStringLiteral("session %1 has no site name").arg(s.sessionId).toStdString());
        checkSameAnalysis(first, s);
        if (!protocols.contains(s.result.protocol))
            protocols << s.result.protocol;
        SiteBreakdown &site = siteEntry(out.sites, s.site);
        const std::size_t siteIndex = std::size_t(&site - out.sites.data());
        if (siteSubjects.size() <= siteIndex)
            siteSubjects.resize(siteIndex + 1);
        site.sessions.push_back(s.sessionId);
        site.subjects += int(s.result.subjects.size());
        out.sessions.push_back(
            {s.site, s.sessionId, s.uid, s.result.protocol, int(s.result.subjects.size())});
        for (SubjectResult subject : s.result.subjects) {
            const QString label = pooledSubjectLabel(s.site, subject.subject);
            if (labelSession.contains(label))
                throw std::invalid_argument(
                    QStringLiteral("site %1's subject %2 is in session %3 and in session %4: a pooled "
                                   "report counts each subject once (report those sessions one at a time "
                                   "with sare report --session)")
                        .arg(s.site, subject.subject)
                        .arg(labelSession.value(label))
                        .arg(s.sessionId)
                        .toStdString());
            labelSession.insert(label, s.sessionId);
            out.origin.push_back({s.site, subject.subject, s.sessionId});
            subject.subject = label;
            siteSubjects[siteIndex].push_back(subject);
            pooled.subjects.push_back(std::move(subject));
        }
        for (Exclusion e : s.result.exclusions) {
            e.subject = pooledSubjectLabel(s.site, e.subject);
            pooled.exclusions.push_back(std::move(e));
        }
    }
    pooled.protocol = protocols.join(QStringLiteral(", "));
    pooled.group = groupResultOf(pooled.subjects, pooled.normalisation, pooled.confidenceLevel);
    for (std::size_t i = 0; i < out.sites.size(); ++i)
        out.sites[i].group = groupResultOf(siteSubjects[i], pooled.normalisation, pooled.confidenceLevel);
    return out;
}

} // namespace sare::report
