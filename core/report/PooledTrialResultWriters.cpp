#include "core/report/PooledTrialResultWriters.h"

#include "core/report/TrialResultCsv.h"
#include "core/report/TrialResultJson.h"

#include <QJsonArray>

namespace sare::report {

QJsonObject pooledToJson(const PooledTrialResult &p)
{
    QJsonObject out = toJson(p.pooled);
    QJsonArray sites;
    for (const SiteBreakdown &b : p.sites) {
        QJsonArray sessions;
        for (qint64 id : b.sessions)
            sessions.append(id);
        sites.append(QJsonObject{{"site", b.site},
                                 {"sessions", sessions},
                                 {"subjects", b.subjects},
                                 {"group", b.group ? QJsonValue(groupJson(*b.group)) : QJsonValue()}});
    }
    QJsonArray sessions;
    for (const PooledSession &s : p.sessions)
        sessions.append(QJsonObject{{"site", s.site},
                                    {"session", s.sessionId},
                                    {"uid", s.uid},
                                    {"protocol", s.protocol},
                                    {"subjects", s.subjects}});
    out.insert("sites", sites);
    out.insert("sessions", sessions);
    return out;
}

QByteArray pooledToCsv(const PooledTrialResult &p)
{
    CsvSites sites;
    for (std::size_t i = 0; i < p.origin.size() && i < p.pooled.subjects.size(); ++i)
        sites.subjects.insert(p.pooled.subjects[i].subject, {p.origin[i].site, p.origin[i].subject});
    for (const SiteBreakdown &b : p.sites)
        sites.groups.emplace_back(b.site, b.group);
    return toCsv(p.pooled, sites);
}

} // namespace sare::report
