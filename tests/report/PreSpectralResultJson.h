#pragma once
// A results.json as it was written before the spectral stage (issue 24): the
// same file with every key the stage adds taken out ("spectral", each run's
// and the group's "fatigue", each lift's "mdf_hz", "mnf_hz" and
// "spectral_problem"), for the tests that older files still read.

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

inline QJsonObject withoutSpectralKeys(QJsonObject j)
{
    j.remove(QStringLiteral("spectral"));
    QJsonArray subjects = j[QStringLiteral("subjects")].toArray();
    for (QJsonValueRef s : subjects) {
        QJsonObject so = s.toObject();
        QJsonArray scenarios = so[QStringLiteral("scenarios")].toArray();
        for (QJsonValueRef sc : scenarios) {
            QJsonObject o = sc.toObject();
            o.remove(QStringLiteral("fatigue"));
            QJsonArray lifts = o[QStringLiteral("lifts")].toArray();
            for (QJsonValueRef l : lifts) {
                QJsonObject lo = l.toObject();
                for (const char *k : {"mdf_hz", "mnf_hz", "spectral_problem"})
                    lo.remove(QLatin1String(k));
                l = lo;
            }
            o[QStringLiteral("lifts")] = lifts;
            sc = o;
        }
        so[QStringLiteral("scenarios")] = scenarios;
        s = so;
    }
    j[QStringLiteral("subjects")] = subjects;
    QJsonObject g = j[QStringLiteral("group")].toObject();
    g.remove(QStringLiteral("fatigue"));
    j[QStringLiteral("group")] = g;
    return j;
}
