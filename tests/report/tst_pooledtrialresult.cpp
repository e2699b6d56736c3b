// poolTrialResults (docs/reports.md, "Pooled reports") on synthetic sessions whose E is known:
// one session pooled gives exactly its own group numbers; two sessions pooled give exactly the
// result built at once from all their subjects; each site's breakdown is its own group; and
// results analysed otherwise are refused in words naming the sessions.
#include "SyntheticTrial.h"

#include "core/report/PooledTrialResult.h"
#include "core/report/TrialResultBuilder.h"
#include "core/report/TrialResultJson.h"

#include <QtTest>

#include <cmath>

using namespace sare::report;
using namespace sare::report::test;
using sare::emg::NormalisationMethod;

namespace {

TrialResult build(const std::vector<SubjectInput> &s, NormalisationMethod n = NormalisationMethod::None,
                  const sare::emg::EmgPipelineSettings &pipeline = {}, double confidence = 0.95)
{
    return TrialResultBuilder(QStringLiteral("test"), n, pipeline, confidence).build(s);
}

std::vector<SubjectInput> siteA()
{
    return {subject("S01", 1, 0.68, 0.78), subject("S02", 2, 0.75, 0.80), subject("S03", 3, 0.60, 0.70)};
}

std::vector<SubjectInput> siteB()
{
    return {subject("S01", 11, 0.55, 0.90), subject("S02", 12, 0.85, 0.72)};
}

// The inputs relabelled as the pooled result labels them.
std::vector<SubjectInput> relabelled(std::vector<SubjectInput> s, const QString &site)
{
    for (SubjectInput &i : s)
        i.subject = pooledSubjectLabel(site, i.subject);
    return s;
}

std::vector<SubjectInput> withMvc(std::vector<SubjectInput> s, double first)
{
    for (SubjectInput &i : s)
        i.mvcReference = first + 0.37 * i.subjectNumber;
    return s;
}

// Every number of a group (E mean, SD, CI, t-test per measure), compared as JSON doubles: exactly.
QJsonObject groupOf(const std::optional<GroupResult> &g)
{
    return g ? groupJson(*g) : QJsonObject{};
}

QString refusal(std::vector<PooledSource> sources)
{
    try {
        poolTrialResults(sources);
    } catch (const std::invalid_argument &e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestPooledTrialResult : public QObject {
    Q_OBJECT

private slots:
    void testOneSessionPooledGivesItsOwnGroupExactly()
    {
        const TrialResult a = build(siteA());
        // As stored: the results.json text read back, which is what a study report pools.
        const TrialResult stored = trialResultFromJson(toJson(a));
        const std::vector<PooledSource> sources{
            {QStringLiteral("Leeds"), 7, QStringLiteral("uid-7"), stored}};
        const PooledTrialResult p = poolTrialResults(sources);
        QVERIFY(p.pooled.group);
        QCOMPARE(groupOf(p.pooled.group).value("efficiency"), groupOf(a.group).value("efficiency"));
        QCOMPARE(p.pooled.group->subjects, (std::vector<QString>{"Leeds/S01", "Leeds/S02", "Leeds/S03"}));
        QCOMPARE(p.pooled.subjects.size(), std::size_t(3));
        QCOMPARE(p.origin.size(), std::size_t(3));
        QCOMPARE(p.origin[1].site, QStringLiteral("Leeds"));
        QCOMPARE(p.origin[1].subject, QStringLiteral("S02"));
        QCOMPARE(p.origin[1].sessionId, qint64(7));
        QCOMPARE(p.originOf("Leeds/S03")->subject, QStringLiteral("S03"));
        QVERIFY(!p.originOf("S03"));
        QCOMPARE(p.sites.size(), std::size_t(1));
        QCOMPARE(groupOf(p.sites[0].group).value("efficiency"), groupOf(a.group).value("efficiency"));
        QCOMPARE(p.sessions.size(), std::size_t(1));
        QCOMPARE(p.sessions[0].uid, QStringLiteral("uid-7"));
        QCOMPARE(p.pooled.protocol, QStringLiteral("test"));
    }

    void testTwoSessionsPooledEqualOneBuildOfAllTheirSubjects()
    {
        const TrialResult a = build(siteA());
        const TrialResult b = build(siteB());
        const std::vector<PooledSource> sources{{QStringLiteral("A"), 1, {}, a},
                                                {QStringLiteral("B"), 2, {}, b}};
        const PooledTrialResult p = poolTrialResults(sources);

        std::vector<SubjectInput> all = relabelled(siteA(), "A");
        for (SubjectInput &s : relabelled(siteB(), "B"))
            all.push_back(s);
        const TrialResult once = build(all);
        QVERIFY(once.group && p.pooled.group);
        QCOMPARE(p.pooled.group->subjects.size(), std::size_t(5));
        // Same subjects, same order, same numbers to the last bit: the group, every subject, every run.
        QCOMPARE(toJson(p.pooled), toJson(once));
        // Two sites both had an S01: both are there, each under its site.
        QVERIFY(p.pooled.subject("A/S01") && p.pooled.subject("B/S01"));
    }

    void testSiteBreakdownIsEachSitesOwnGroup()
    {
        const TrialResult a = build(siteA());
        const TrialResult b = build(siteB());
        const std::vector<PooledSource> sources{{QStringLiteral("A"), 1, {}, a},
                                                {QStringLiteral("B"), 2, {}, b}};
        const PooledTrialResult p = poolTrialResults(sources);
        QCOMPARE(p.sites.size(), std::size_t(2));
        QCOMPARE(p.sites[0].site, QStringLiteral("A"));
        QCOMPARE(p.sites[0].subjects, 3);
        QCOMPARE(p.sites[0].sessions, std::vector<qint64>{1});
        QCOMPARE(groupOf(p.sites[0].group).value("efficiency"), groupOf(a.group).value("efficiency"));
        QCOMPARE(p.sites[1].group->peakLoaded.efficiency.n, std::size_t(2));
        QCOMPARE(groupOf(p.sites[1].group).value("efficiency"), groupOf(b.group).value("efficiency"));
        // The pooled mean is neither site's.
        QVERIFY(p.pooled.group->peakLoaded.efficiency.mean != a.group->peakLoaded.efficiency.mean);
    }

    void testTwoSessionsOfOneSiteMakeOneSiteEntry()
    {
        const TrialResult a = build(siteA());
        const TrialResult c = build({subject("S04", 4, 0.7, 0.75)});
        const std::vector<PooledSource> sources{{QStringLiteral("A"), 1, {}, a},
                                                {QStringLiteral("A"), 3, {}, c}};
        const PooledTrialResult p = poolTrialResults(sources);
        QCOMPARE(p.sites.size(), std::size_t(1));
        QCOMPARE(p.sites[0].sessions, (std::vector<qint64>{1, 3}));
        QCOMPARE(p.sites[0].subjects, 4);
        QCOMPARE(p.sites[0].group->subjects.size(), std::size_t(4));
        QCOMPARE(groupOf(p.sites[0].group), groupOf(p.pooled.group));
    }

    void testMvcNormalisedSessionsPoolExactly()
    {
        const TrialResult a = build(withMvc(siteA(), 1.3), NormalisationMethod::Mvc);
        const TrialResult b = build(withMvc(siteB(), 0.9), NormalisationMethod::Mvc);
        const std::vector<PooledSource> sources{{QStringLiteral("A"), 1, {}, trialResultFromJson(toJson(a))},
                                                {QStringLiteral("B"), 2, {}, trialResultFromJson(toJson(b))}};
        const PooledTrialResult p = poolTrialResults(sources);
        std::vector<SubjectInput> all = relabelled(withMvc(siteA(), 1.3), "A");
        for (SubjectInput &s : relabelled(withMvc(siteB(), 0.9), "B"))
            all.push_back(s);
        const TrialResult once = build(all, NormalisationMethod::Mvc);
        QCOMPARE(p.pooled.normalisation, NormalisationMethod::Mvc);
        QCOMPARE(groupOf(p.pooled.group), groupOf(once.group));
        // Independently of the shared group step: the paired t-test compares the normalised
        // amplitudes (× MVC), the scenario means the results print, not the raw ones.
        double sum = 0.0;
        for (const SubjectResult &subject : p.pooled.subjects)
            sum += findScenario(subject, sare::trial::TrialScenario::LoadedAssisted)->peak->mean -
                   findScenario(subject, sare::trial::TrialScenario::LoadedUnassisted)->peak->mean;
        QVERIFY(p.pooled.group->peakLoaded.tTest);
        QVERIFY(std::fabs(p.pooled.group->peakLoaded.tTest->meanDifference - sum / 5.0) < 1e-12);
    }

    void testExclusionsAreCarriedOverWithTheSite()
    {
        std::vector<SubjectInput> s = siteB();
        runOf(s[1], sare::trial::TrialScenario::LoadedAssisted)->lifts[2].valid = false;
        runOf(s[1], sare::trial::TrialScenario::LoadedAssisted)->lifts[2].invalidReason =
            QStringLiteral("stumbled");
        s[0].runs.pop_back(); // S01 has no loaded assisted run: out of the group
        const TrialResult b = build(s);
        const std::vector<PooledSource> sources{{QStringLiteral("A"), 1, {}, build(siteA())},
                                                {QStringLiteral("B"), 2, {}, b}};
        const PooledTrialResult p = poolTrialResults(sources);
        QCOMPARE(p.pooled.exclusions.size(), b.exclusions.size());
        bool stumbled = false, outOfGroup = false;
        for (const Exclusion &e : p.pooled.exclusions) {
            QVERIFY2(e.subject.startsWith("B/"), qPrintable(e.subject));
            stumbled |= e.subject == "B/S02" && e.lift == 3 && e.reason.contains("stumbled");
            outOfGroup |= e.subject == "B/S01" && e.reason.contains("not in the group");
        }
        QVERIFY(stumbled && outOfGroup);
        QCOMPARE(p.pooled.group->subjects.size(), std::size_t(4)); // B/S01 is not counted
        QCOMPARE(p.sites[1].subjects, 2);
        QCOMPARE(p.sites[1].group->subjects, std::vector<QString>{"B/S02"});
    }

    void testASiteWithoutGroupHasNoBreakdownNumbers()
    {
        std::vector<SubjectInput> s = siteB();
        for (SubjectInput &i : s)
            i.runs.pop_back();
        const std::vector<PooledSource> sources{{QStringLiteral("A"), 1, {}, build(siteA())},
                                                {QStringLiteral("B"), 2, {}, build(s)}};
        const PooledTrialResult p = poolTrialResults(sources);
        QVERIFY(!p.sites[1].group);
        QCOMPARE(p.pooled.group->subjects.size(), std::size_t(3));
    }

    void testRefusesOtherPipelineSettingsNamingTheSessions()
    {
        sare::emg::EmgPipelineSettings other;
        other.bandPassLowHz = 20.0;
        const QString why =
            refusal({{QStringLiteral("A"), 1, {}, build(siteA())},
                     {QStringLiteral("B"), 2, {}, build(siteB(), NormalisationMethod::None, other)}});
        QVERIFY2(why.contains("session 2 (site B)") && why.contains("session 1 (site A)") &&
                     why.contains("EMG pipeline settings") && why.contains("20 against 50"),
                 qPrintable(why));
    }

    void testRefusesOtherNormalisation()
    {
        const QString why =
            refusal({{QStringLiteral("A"), 1, {}, build(siteA())},
                     {QStringLiteral("B"), 5, {}, build(withMvc(siteB(), 1.0), NormalisationMethod::Mvc)}});
        QVERIFY2(why.contains("session 5 (site B)") && why.contains("normalised by mvc against none"),
                 qPrintable(why));
    }

    void testRefusesOtherConfidenceLevel()
    {
        const QString why =
            refusal({{QStringLiteral("A"), 1, {}, build(siteA())},
                     {QStringLiteral("B"), 2, {}, build(siteB(), NormalisationMethod::None, {}, 0.90)}});
        QVERIFY2(why.contains("session 2 (site B)") && why.contains("confidence level of 0.9 against 0.95"),
                 qPrintable(why));
    }

    void testRefusesOneSubjectTwiceAtOneSite()
    {
        const QString why = refusal(
            {{QStringLiteral("A"), 1, {}, build(siteA())}, {QStringLiteral("A"), 4, {}, build(siteB())}});
        QVERIFY2(why.contains("site A's subject S01 is in session 1 and in session 4"), qPrintable(why));
    }

    void testRefusesNothingAndNamelessSites()
    {
        QVERIFY(refusal({}).contains("no session with a result"));
        QVERIFY(
            refusal({{QStringLiteral(" "), 3, {}, build(siteA())}}).contains("session 3 has no site name"));
    }
};

QTEST_GUILESS_MAIN(TestPooledTrialResult)
#include "tst_pooledtrialresult.moc"
