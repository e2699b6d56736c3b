#include "ui/report/PooledReportTables.h"

namespace sare::report {

ReportTable PooledReportText::subjectTable(const PooledTrialResult &pooled)
{
    ReportTable t = ReportText::subjectTable(pooled.pooled);
    t.headers.insert(0, tr("Site"));
    for (int &c : t.numericColumns)
        ++c;
    for (std::size_t i = 0; i < std::size_t(t.rows.size()) && i < pooled.origin.size(); ++i) {
        QStringList &row = t.rows[qsizetype(i)];
        row[0] = pooled.origin[i].subject; // the subject's own code; the site beside it
        row.insert(0, pooled.origin[i].site);
    }
    return t;
}

QString PooledReportText::measureCell(const emg::MeasureResult &m)
{
    const QString ci = ReportText::percentCi(m.efficiency);
    if (ci == ReportText::dash())
        return ReportText::percentMeanSd(m.efficiency);
    return ReportText::percentMeanSd(m.efficiency) + QLatin1Char('\n') + tr("(CI %1)").arg(ci);
}

ReportTable PooledReportText::siteTable(const PooledTrialResult &pooled)
{
    ReportTable t;
    t.title = tr("Assist efficiency E per site");
    t.headers = {
        tr("Site"),         tr("Sessions"),      tr("n"), tr("Peak EMG, loaded"), tr("Peak EMG, unloaded"),
        tr("iEMG, loaded"), tr("iEMG, unloaded")};
    t.numericColumns = {2, 3, 4, 5, 6}; // the sessions are ids, listed
    const auto row = [](const QString &site, const QString &sessions, int subjects,
                        const std::optional<GroupResult> &g) {
        QStringList r{site, sessions};
        const int n = g ? int(g->subjects.size()) : 0;
        r.append(n == subjects ? QString::number(n) : tr("%1 of %2").arg(n).arg(subjects));
        for (EfficiencyMeasure m : kEfficiencyMeasures)
            r.append(g ? measureCell(groupMeasure(*g, m)) : ReportText::dash());
        return r;
    };
    const auto ids = [](const std::vector<qint64> &sessions) {
        QStringList list;
        for (qint64 id : sessions)
            list << QString::number(id);
        return list.join(QStringLiteral(", "));
    };
    int allSubjects = 0;
    std::vector<qint64> allSessions;
    for (const SiteBreakdown &s : pooled.sites) {
        t.rows.append(row(s.site, ids(s.sessions), s.subjects, s.group));
        allSubjects += s.subjects;
        allSessions.insert(allSessions.end(), s.sessions.begin(), s.sessions.end());
    }
    if (pooled.sites.size() > 1)
        t.rows.append(row(tr("All sites"), ids(allSessions), allSubjects, pooled.pooled.group));
    t.note = tr("E by eq. 9: mean ± SD across the site's subjects in the group (both load conditions), "
                "with the 95 % CI (Student's t); n: those subjects, of all the site's subjects. "
                "–: no subject of the site has both conditions.");
    return t;
}

QList<QStringList> PooledReportText::titleRows(const PooledTrialResult &pooled,
                                               const PooledReportSource &source)
{
    QStringList sites;
    for (const SiteBreakdown &s : pooled.sites)
        sites << s.site;
    QStringList sessions;
    for (const PooledSession &s : pooled.sessions)
        sessions << (s.uid.isEmpty() ? tr("%1: session %2").arg(s.site).arg(s.sessionId)
                                     : tr("%1: session %2 (%3)").arg(s.site).arg(s.sessionId).arg(s.uid));
    QList<QStringList> rows{{tr("Study"), source.study},
                            {tr("Sites"), source.sitesAsked.isEmpty()
                                              ? tr("%1 (every site)").arg(sites.join(QStringLiteral(", ")))
                                              : sites.join(QStringLiteral(", "))},
                            {tr("Sessions pooled"), sessions.join(QLatin1Char('\n'))},
                            {tr("Sessions left out"), source.skippedSessions.isEmpty()
                                                          ? tr("none")
                                                          : source.skippedSessions.join(QLatin1Char('\n'))}};
    return rows;
}

} // namespace sare::report
