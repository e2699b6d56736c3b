// Text and JSON of `sare replay` (ReplayRun.h).
#include "app/cli/ReplayRun.h"

#include "core/storage/LocalFile.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cmath>

namespace sare::cli {

namespace {

using replay::ReplayLift;

QJsonValue optional(const std::optional<double> &v)
{
    return v ? QJsonValue(*v) : QJsonValue();
}

QString seconds(const std::optional<double> &v)
{
    return v ? QString::number(*v, 'f', 3) : QStringLiteral("-");
}

QString change(const replay::RecordedStateChange &c)
{
    return QStringLiteral("%1 -> %2 at %3 s")
        .arg(QLatin1String(control::toString(c.from)), QLatin1String(control::toString(c.to)))
        .arg(double(c.timeUs) * 1e-6, 0, 'f', 3);
}

QJsonObject liftJson(const ReplayLift &l)
{
    QJsonObject o{{QStringLiteral("index"), l.index},
                  {QStringLiteral("start_s"), l.startS},
                  {QStringLiteral("end_s"), l.endS},
                  {QStringLiteral("peak_strain_pct"), l.peakStrainPct},
                  {QStringLiteral("activation_s"), optional(l.activationS)},
                  {QStringLiteral("release_s"), optional(l.releaseS)},
                  {QStringLiteral("assisting_s"), l.assistingS},
                  {QStringLiteral("min_stroke_mm"), l.minStrokeMm},
                  {QStringLiteral("peak_msam_force_n"), l.peakMsamForceN},
                  {QStringLiteral("mean_msam_force_n"), l.meanMsamForceN}};
    if (l.les) {
        o[QStringLiteral("les_peak_n")] = l.les->peakN;
        o[QStringLiteral("les_impulse_ns")] = l.les->impulseNs;
        o[QStringLiteral("les_peak_unassisted_n")] = l.les->peakUnassistedN;
        o[QStringLiteral("les_impulse_unassisted_ns")] = l.les->impulseUnassistedNs;
    }
    return o;
}

// Means over the lifts of LES peak and impulse, with and without the suit.
struct LesMeans {
    int lifts = 0;
    double peakN = 0, impulseNs = 0, peakUnassistedN = 0, impulseUnassistedNs = 0;
};

LesMeans lesMeans(const replay::ReplayResult &r)
{
    LesMeans m;
    for (const ReplayLift &l : r.lifts)
        if (l.les) {
            ++m.lifts;
            m.peakN += l.les->peakN;
            m.impulseNs += l.les->impulseNs;
            m.peakUnassistedN += l.les->peakUnassistedN;
            m.impulseUnassistedNs += l.les->impulseUnassistedNs;
        }
    if (m.lifts > 0) {
        m.peakN /= m.lifts;
        m.impulseNs /= m.lifts;
        m.peakUnassistedN /= m.lifts;
        m.impulseUnassistedNs /= m.lifts;
    }
    return m;
}

QJsonObject lesJson(const LesMeans &m, const std::optional<UnassistedBaseline> &base)
{
    QJsonObject o{{QStringLiteral("lifts"), m.lifts},
                  {QStringLiteral("mean_peak_n"), m.peakN},
                  {QStringLiteral("mean_impulse_ns"), m.impulseNs},
                  {QStringLiteral("same_lifts_without_suit"),
                   QJsonObject{{QStringLiteral("mean_peak_n"), m.peakUnassistedN},
                               {QStringLiteral("mean_impulse_ns"), m.impulseUnassistedNs},
                               {QStringLiteral("e_peak"), 1.0 - m.peakN / m.peakUnassistedN},
                               {QStringLiteral("e_impulse"), 1.0 - m.impulseNs / m.impulseUnassistedNs}}}};
    if (base)
        o[QStringLiteral("against_unassisted_runs")] =
            QJsonObject{{QStringLiteral("e_peak"), 1.0 - m.peakN / base->meanPeakN},
                        {QStringLiteral("e_impulse"), 1.0 - m.impulseNs / base->meanImpulseNs}};
    return o;
}

std::optional<double> shift(const std::optional<double> &a, const std::optional<double> &b)
{
    if (a && b)
        return *b - *a;
    return std::nullopt;
}

double totalAssisting(const replay::ReplayResult &r)
{
    double s = 0.0;
    for (const ReplayLift &l : r.lifts)
        s += l.assistingS;
    return s;
}

QString lesText(const replay::ReplayResult &r, const std::optional<UnassistedBaseline> &base)
{
    QString t =
        QStringLiteral("  LES force (eq. 1)  lift  peak N  without suit N  impulse N s  without suit N s\n");
    for (const ReplayLift &l : r.lifts)
        if (l.les)
            t += QStringLiteral("                     %1 %2 %3 %4 %5\n")
                     .arg(l.index, 4)
                     .arg(l.les->peakN, 7, 'f', 1)
                     .arg(l.les->peakUnassistedN, 15, 'f', 1)
                     .arg(l.les->impulseNs, 12, 'f', 1)
                     .arg(l.les->impulseUnassistedNs, 17, 'f', 1);
    const LesMeans m = lesMeans(r);
    t += QStringLiteral("  E on the same lifts without the suit: peak %1, impulse %2\n")
             .arg(1.0 - m.peakN / m.peakUnassistedN, 0, 'f', 3)
             .arg(1.0 - m.impulseNs / m.impulseUnassistedNs, 0, 'f', 3);
    if (base)
        t += QStringLiteral("  E against the unassisted runs (%1 lifts in %2): peak %3, impulse %4\n")
                 .arg(base->lifts)
                 .arg(base->files.join(QStringLiteral(", ")))
                 .arg(1.0 - m.peakN / base->meanPeakN, 0, 'f', 3)
                 .arg(1.0 - m.impulseNs / base->meanImpulseNs, 0, 'f', 3);
    return t;
}

} // namespace

QJsonObject replayJson(const ReplayRun &run)
{
    const replay::RecordedSession &s = run.session;
    QJsonObject o{{QStringLiteral("file"), storage::printableFileName(s.path)},
                  {QStringLiteral("kind"), s.kind},
                  {QStringLiteral("duration_s"), run.sets.empty() ? 0.0 : run.sets.front().result.durationS},
                  {QStringLiteral("scenario"), s.scenario},
                  {QStringLiteral("recorded_parameters"), s.parametersSource},
                  {QStringLiteral("notes"), QJsonArray::fromStringList(s.notes)}};
    QJsonArray actions;
    for (const replay::OperatorAction &a : s.actions)
        actions.append(QJsonObject{{QStringLiteral("action"), QLatin1String(replay::toString(a.kind))},
                                   {QStringLiteral("t_s"), double(a.timeUs) * 1e-6}});
    o[QStringLiteral("operator_actions")] = actions;
    if (run.check) {
        QJsonArray unmatched, extra;
        for (const replay::TransitionPair &p : run.check->pairs)
            if (!p.within)
                unmatched.append(QJsonObject{
                    {QStringLiteral("transition"), change(p.recorded)},
                    {QStringLiteral("offset_ms"), p.replayed ? QJsonValue(p.offsetMs) : QJsonValue()}});
        for (const replay::RecordedStateChange &c : run.check->extra)
            extra.append(change(c));
        o[QStringLiteral("validation")] =
            QJsonObject{{QStringLiteral("recorded_changes"), int(run.check->pairs.size())},
                        {QStringLiteral("reproduced"), run.check->reproduced()},
                        {QStringLiteral("tolerance_ms"), run.check->toleranceMs},
                        {QStringLiteral("max_offset_ms"), run.check->maxOffsetMs},
                        {QStringLiteral("unmatched"), unmatched},
                        {QStringLiteral("extra"), extra}};
    }
    if (run.commands)
        o[QStringLiteral("commands")] = QJsonObject{
            {QStringLiteral("compared"), qint64(run.commands->compared)},
            {QStringLiteral("identical"), qint64(run.commands->identical)},
            {QStringLiteral("first_difference_s"),
             run.commands->firstDifferenceUs ? QJsonValue(double(*run.commands->firstDifferenceUs) * 1e-6)
                                             : QJsonValue()}};
    QJsonArray sets;
    for (const ReplaySet &set : run.sets) {
        QJsonArray lifts, transitions;
        for (const ReplayLift &l : set.result.lifts)
            lifts.append(liftJson(l));
        for (const replay::RecordedStateChange &c : set.result.stateChanges)
            transitions.append(QJsonObject{{QStringLiteral("t_s"), double(c.timeUs) * 1e-6},
                                           {QStringLiteral("from"), QLatin1String(control::toString(c.from))},
                                           {QStringLiteral("to"), QLatin1String(control::toString(c.to))}});
        QJsonObject values;
        for (auto it = set.values.begin(); it != set.values.end(); ++it)
            values[it.key()] = it.value();
        sets.append(QJsonObject{
            {QStringLiteral("name"), set.name},
            {QStringLiteral("source"), set.source},
            {QStringLiteral("changed"), QJsonArray::fromStringList(set.changedKeys)},
            {QStringLiteral("values"), values},
            {QStringLiteral("lifts"), lifts},
            {QStringLiteral("assisting_s"), totalAssisting(set.result)},
            {QStringLiteral("transitions"), transitions},
            {QStringLiteral("les_force"),
             run.lesForce ? QJsonValue(lesJson(lesMeans(set.result), run.unassisted)) : QJsonValue()},
            {QStringLiteral("notes"), QJsonArray::fromStringList(set.result.notes)}});
    }
    o[QStringLiteral("sets")] = sets;
    if (run.unassisted)
        o[QStringLiteral("unassisted")] =
            QJsonObject{{QStringLiteral("files"), QJsonArray::fromStringList(run.unassisted->files)},
                        {QStringLiteral("lifts"), run.unassisted->lifts},
                        {QStringLiteral("mean_peak_n"), run.unassisted->meanPeakN},
                        {QStringLiteral("mean_impulse_ns"), run.unassisted->meanImpulseNs}};
    if (run.sets.size() == 2) {
        QJsonArray diff;
        const auto &a = run.sets[0].result.lifts, &b = run.sets[1].result.lifts;
        for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
            diff.append(QJsonObject{
                {QStringLiteral("index"), a[i].index},
                {QStringLiteral("activation_shift_s"), optional(shift(a[i].activationS, b[i].activationS))},
                {QStringLiteral("release_shift_s"), optional(shift(a[i].releaseS, b[i].releaseS))},
                {QStringLiteral("assisting_s"), b[i].assistingS - a[i].assistingS},
                {QStringLiteral("peak_msam_force_n"), b[i].peakMsamForceN - a[i].peakMsamForceN}});
        o[QStringLiteral("difference")] = diff;
    }
    return o;
}

QString replayText(const ReplayRun &run)
{
    const replay::RecordedSession &s = run.session;
    QString t;
    const double duration = run.sets.empty() ? 0.0 : run.sets.front().result.durationS;
    t += QStringLiteral("%1 (%2, %3 s%4)\n")
             .arg(storage::printableFileName(s.path), s.kind)
             .arg(duration, 0, 'f', 1)
             .arg(s.scenario.isEmpty() ? QString() : QStringLiteral(", ") + s.scenario);
    for (const QString &note : s.notes)
        t += QStringLiteral("  note: %1\n").arg(note);
    QStringList actions;
    for (const replay::OperatorAction &a : s.actions)
        actions << QStringLiteral("%1 at %2 s")
                       .arg(QLatin1String(replay::toString(a.kind)))
                       .arg(double(a.timeUs) * 1e-6, 0, 'f', 3);
    t += QStringLiteral("operator actions re-enacted: %1\n")
             .arg(actions.isEmpty() ? QStringLiteral("none") : actions.join(QStringLiteral(", ")));
    if (run.check) {
        const replay::TransitionComparison &c = *run.check;
        int within = 0;
        for (const replay::TransitionPair &p : c.pairs)
            within += p.within ? 1 : 0;
        t += QStringLiteral("validation: %1 of %2 recorded state changes reproduced within %3 ms (largest "
                            "offset %4 ms), %5 the recording lacks: %6\n")
                 .arg(within)
                 .arg(c.pairs.size())
                 .arg(c.toleranceMs, 0, 'f', 0)
                 .arg(c.maxOffsetMs, 0, 'f', 0)
                 .arg(c.extra.size())
                 .arg(c.reproduced() ? QStringLiteral("REPRODUCED") : QStringLiteral("NOT REPRODUCED"));
        for (const replay::TransitionPair &p : c.pairs)
            if (!p.within)
                t += QStringLiteral("  recorded %1: %2\n")
                         .arg(change(p.recorded),
                              p.replayed ? QStringLiteral("replayed %1 ms off").arg(p.offsetMs, 0, 'f', 0)
                                         : QStringLiteral("not replayed"));
        for (const replay::RecordedStateChange &x : c.extra)
            t += QStringLiteral("  replayed %1: not in the recording\n").arg(change(x));
    }
    if (run.commands)
        t += QStringLiteral(
                 "commands: %1 of %2 logged commands identical to the replay's at the same instant%3\n")
                 .arg(run.commands->identical)
                 .arg(run.commands->compared)
                 .arg(run.commands->firstDifferenceUs
                          ? QStringLiteral(" (first difference at %1 s)")
                                .arg(double(*run.commands->firstDifferenceUs) * 1e-6, 0, 'f', 3)
                          : QString());
    for (const ReplaySet &set : run.sets) {
        t += QStringLiteral("\n%1 (%2)%3\n")
                 .arg(set.name, set.source)
                 .arg(set.changedKeys.isEmpty() ? QString() : QStringLiteral(": ") + [&] {
                     QStringList kv;
                     for (const QString &k : set.changedKeys)
                         kv << QStringLiteral("%1 = %2").arg(k).arg(set.values.value(k));
                     return kv.join(QStringLiteral(", "));
                 }());
        for (const QString &note : set.result.notes)
            t += QStringLiteral("  note: %1\n").arg(note);
        t += QStringLiteral(
            "  lift   start    end  activation  release  assisting  min stroke  peak F  mean F\n"
            "            s      s           s        s          s          mm       N       N\n");
        for (const ReplayLift &l : set.result.lifts)
            t += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7 %8 %9\n")
                     .arg(l.index, 4)
                     .arg(l.startS, 7, 'f', 2)
                     .arg(l.endS, 6, 'f', 2)
                     .arg(seconds(l.activationS), 11)
                     .arg(seconds(l.releaseS), 8)
                     .arg(l.assistingS, 10, 'f', 3)
                     .arg(l.minStrokeMm, 11, 'f', 1)
                     .arg(l.peakMsamForceN, 7, 'f', 1)
                     .arg(l.meanMsamForceN, 7, 'f', 1);
        t += QStringLiteral("  %1 lifts, %2 s assisting\n")
                 .arg(set.result.lifts.size())
                 .arg(totalAssisting(set.result), 0, 'f', 3);
        if (run.lesForce)
            t += lesText(set.result, run.unassisted);
    }
    if (run.sets.size() == 2) {
        const auto &a = run.sets[0].result.lifts, &b = run.sets[1].result.lifts;
        t += QStringLiteral("\n%1 - %2, lift by lift\n  lift  activation  release  assisting  peak F\n"
                            "                 s        s          s       N\n")
                 .arg(run.sets[1].name, run.sets[0].name);
        for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
            t += QStringLiteral("  %1 %2 %3 %4 %5\n")
                     .arg(a[i].index, 4)
                     .arg(seconds(shift(a[i].activationS, b[i].activationS)), 11)
                     .arg(seconds(shift(a[i].releaseS, b[i].releaseS)), 8)
                     .arg(b[i].assistingS - a[i].assistingS, 10, 'f', 3)
                     .arg(b[i].peakMsamForceN - a[i].peakMsamForceN, 7, 'f', 1);
        t += QStringLiteral("  total assisting %1 s\n")
                 .arg(totalAssisting(run.sets[1].result) - totalAssisting(run.sets[0].result), 0, 'f', 3);
    }
    return t;
}

} // namespace sare::cli
