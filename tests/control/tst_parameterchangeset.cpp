// ParameterChangeSet: staged edits, diff against the active set, atomic apply
// refused on invalid values, roles and controller state, and audit entries.
#include "core/control/AssistController.h"
#include "core/control/ParameterChangeSet.h"
#include "tests/control/SuitLoop.h"

#include <QtTest>

using namespace sare::control;

namespace {

const QDateTime kWhen = QDateTime(QDate(2026, 12, 13), QTime(10, 30), Qt::UTC);

ParameterChangeSet freshSet()
{
    const ControllerParameters params = ControllerParameters::loadBuiltIn();
    return ParameterChangeSet(params, params.defaults());
}

const Actor kOperator{QStringLiteral("olga"), ParameterRole::Operator};
const Actor kClinician{QStringLiteral("carl"), ParameterRole::Clinician};
const Actor kEngineer{QStringLiteral("erin"), ParameterRole::Engineer};

} // namespace

class TestParameterChangeSet : public QObject {
    Q_OBJECT

private slots:
    void testDiffListsOnlyChangedValuesWithUnits();
    void testApplyValidChangesAtomicallyWithAuditEntries();
    void testInvalidValueRefusesWholeSetAndChangesNothing();
    void testCrossCheckRunsOnMergedSet();
    void testRequiresDisarmedRefusedUnlessDisarmed();
    void testRoleMayNotChangeHigherRolesParameter();
    void testStageUnknownKeyRejectedAndRangeErrorReported();
    void testApplyToControllerUpdatesItsSettings();
    void testUnchangedValueIsNotAChange();
};

void TestParameterChangeSet::testDiffListsOnlyChangedValuesWithUnits()
{
    ParameterChangeSet set = freshSet();
    QVERIFY(!set.stage(QStringLiteral("thrust_limit_n"), 1100.0));
    QVERIFY(!set.stage(QStringLiteral("activation_pressure_kpa"), 275.0));
    const QList<ParameterChange> diff = set.diff();
    QCOMPARE(diff.size(), 2);
    // metadata order: activation before thrust
    QCOMPARE(diff[0].key, QStringLiteral("activation_pressure_kpa"));
    QCOMPARE(diff[0].name, QStringLiteral("Activation pressure"));
    QCOMPARE(diff[0].oldValue, 280.0);
    QCOMPARE(diff[0].newValue, 275.0);
    QCOMPARE(diff[0].unit, QStringLiteral("kPa"));
    QVERIFY(diff[0].requiresDisarmed);
    QCOMPARE(diff[1].key, QStringLiteral("thrust_limit_n"));
    QCOMPARE(diff[1].oldValue, 1200.0);
    QCOMPARE(diff[1].newValue, 1100.0);
    QCOMPARE(diff[1].unit, QStringLiteral("N"));
    QCOMPARE(diff[1].role, ParameterRole::Engineer);
    set.unstage(QStringLiteral("thrust_limit_n"));
    QCOMPARE(set.diff().size(), 1);
}

void TestParameterChangeSet::testApplyValidChangesAtomicallyWithAuditEntries()
{
    ParameterChangeSet set = freshSet();
    set.stage(QStringLiteral("activation_pressure_kpa"), 275.0);
    set.stage(QStringLiteral("thrust_limit_n"), 1100.0);
    const ApplyResult result = set.apply(kEngineer, ControllerState::Disarmed, kWhen, SubjectContext{300.0});
    QVERIFY2(result.applied, qPrintable(result.errors.join(QLatin1Char('\n'))));
    QVERIFY(result.errors.isEmpty());
    QVERIFY(result.requiresDisarmed);
    QCOMPARE(result.settings.activationPressureKpa, 275.0);
    QCOMPARE(result.settings.thrustLimitN, 1100.0);
    QCOMPARE(set.active().value(QStringLiteral("thrust_limit_n")), 1100.0);
    QVERIFY(set.isEmpty());
    QCOMPARE(result.audit.size(), std::size_t(2));
    const ParameterAuditEntry &a = result.audit[0];
    QCOMPARE(a.who, QStringLiteral("erin"));
    QCOMPARE(a.role, ParameterRole::Engineer);
    QCOMPARE(a.when, kWhen);
    QCOMPARE(a.key, QStringLiteral("activation_pressure_kpa"));
    QCOMPARE(a.oldValue, 280.0);
    QCOMPARE(a.newValue, 275.0);
    QCOMPARE(a.unit, QStringLiteral("kPa"));
    QCOMPARE(result.audit[1].key, QStringLiteral("thrust_limit_n"));
    // Nothing left to diff
    QVERIFY(set.diff().isEmpty());
}

void TestParameterChangeSet::testInvalidValueRefusesWholeSetAndChangesNothing()
{
    ParameterChangeSet set = freshSet();
    set.stage(QStringLiteral("follow_gain_mm_per_pct"), 1.5);    // valid
    set.stage(QStringLiteral("activation_pressure_kpa"), 350.0); // above its maximum
    const ParameterValues before = set.active();
    const ApplyResult result = set.apply(kEngineer, ControllerState::Disarmed, kWhen, SubjectContext{});
    QVERIFY(!result.applied);
    QCOMPARE(result.errors,
             QStringList{QStringLiteral("activation_pressure_kpa: 350 is above the maximum 320 kPa")});
    QVERIFY(result.audit.empty());
    QCOMPARE(set.active(), before);
    QCOMPARE(result.values, before);
    QVERIFY(result.settings == ControllerSettings{});
    QCOMPARE(set.staged().size(), 2); // still staged for the operator to correct
}

void TestParameterChangeSet::testCrossCheckRunsOnMergedSet()
{
    ParameterChangeSet set = freshSet();
    // Each alone is in range; together with this subject's 290 kPa baseline the hysteresis is too wide.
    set.stage(QStringLiteral("activation_pressure_kpa"), 284.0);
    set.stage(QStringLiteral("activation_hysteresis_kpa"), 6.0);
    const QStringList errors = set.validate(SubjectContext{290.0});
    QCOMPARE(errors.size(), 1);
    QVERIFY2(errors.first().startsWith(QStringLiteral("activation_hysteresis_kpa: 6 must be smaller")),
             qPrintable(errors.first()));
    QVERIFY(!set.apply(kEngineer, ControllerState::Disarmed, kWhen, SubjectContext{290.0}).applied);
    QVERIFY(set.apply(kEngineer, ControllerState::Disarmed, kWhen, SubjectContext{300.0}).applied);
}

void TestParameterChangeSet::testRequiresDisarmedRefusedUnlessDisarmed()
{
    ParameterChangeSet set = freshSet();
    set.stage(QStringLiteral("max_stroke_mm"), 30.0);         // requiresDisarmed
    set.stage(QStringLiteral("follow_gain_mm_per_pct"), 1.5); // may change while armed
    const ApplyResult refused = set.apply(kEngineer, ControllerState::Following, kWhen, SubjectContext{});
    QVERIFY(!refused.applied);
    QCOMPARE(refused.errors,
             QStringList{QStringLiteral(
                 "max_stroke_mm: can only be changed while the controller is disarmed (it is following)")});
    QCOMPARE(set.active().value(QStringLiteral("follow_gain_mm_per_pct")),
             1.805); // atomic: gain not applied either

    set.unstage(QStringLiteral("max_stroke_mm"));
    const ApplyResult applied = set.apply(kClinician, ControllerState::Armed, kWhen, SubjectContext{});
    QVERIFY(applied.applied);
    QVERIFY(!applied.requiresDisarmed);
    QCOMPARE(applied.settings.followGainMmPerPct, 1.5);
}

void TestParameterChangeSet::testRoleMayNotChangeHigherRolesParameter()
{
    ParameterChangeSet set = freshSet();
    set.stage(QStringLiteral("thrust_limit_n"), 1000.0);
    const ApplyResult refused = set.apply(kOperator, ControllerState::Disarmed, kWhen, SubjectContext{});
    QVERIFY(!refused.applied);
    QCOMPARE(refused.errors,
             QStringList{QStringLiteral(
                 "thrust_limit_n: changing it needs the engineer role (olga has the operator role)")});
    QVERIFY(!set.apply(kClinician, ControllerState::Disarmed, kWhen, SubjectContext{}).applied);
    set.clear();
    set.stage(QStringLiteral("activation_pressure_kpa"), 277.0); // operator parameter
    QVERIFY(set.apply(kOperator, ControllerState::Disarmed, kWhen, SubjectContext{}).applied);
}

void TestParameterChangeSet::testStageUnknownKeyRejectedAndRangeErrorReported()
{
    ParameterChangeSet set = freshSet();
    QCOMPARE(set.stage(QStringLiteral("nope"), 1.0).value_or(QString()),
             QStringLiteral("unknown parameter 'nope'"));
    QVERIFY(set.isEmpty());
    QCOMPARE(set.stage(QStringLiteral("sensor_timeout_ms"), 1.0).value_or(QString()),
             QStringLiteral("sensor_timeout_ms: 1 is below the minimum 4 ms"));
    QCOMPARE(set.staged().size(), 1);
}

void TestParameterChangeSet::testApplyToControllerUpdatesItsSettings()
{
    AssistController controller;
    sare::control::test::SuitLoop loop(controller);
    QVERIFY(sare::control::test::warmUpAndArm(loop, controller));
    ParameterChangeSet set = freshSet();
    set.stage(QStringLiteral("sensor_timeout_ms"), 40.0); // requiresDisarmed
    const ApplyResult refused = set.applyTo(controller, kEngineer, kWhen, SubjectContext{});
    QVERIFY(!refused.applied);
    QCOMPARE(controller.settings().sensorTimeoutMs, 20.0);

    QVERIFY(controller.disarm(loop.now()).accepted);
    QCOMPARE(controller.state(), ControllerState::Disarmed);
    const ApplyResult applied = set.applyTo(controller, kEngineer, kWhen, SubjectContext{});
    QVERIFY(applied.applied);
    QCOMPARE(controller.settings().sensorTimeoutMs, 40.0);
    // The monitor uses the new timeout: 30 ms of silence is no longer a fault.
    loop.sensorSilent = true;
    loop.runFor(30'000);
    QVERIFY(!controller.safety().faulted());
    loop.runFor(20'000);
    QCOMPARE(controller.safety().firstFault().code, FaultCode::SensorSilence);
}

void TestParameterChangeSet::testUnchangedValueIsNotAChange()
{
    ParameterChangeSet set = freshSet();
    set.stage(QStringLiteral("activation_pressure_kpa"), 280.0);
    QVERIFY(set.diff().isEmpty());
    const ApplyResult result = set.apply(kOperator, ControllerState::Following, kWhen, SubjectContext{});
    QVERIFY(result.applied); // nothing changes, so neither role nor state matters
    QVERIFY(result.audit.empty());
}

QTEST_GUILESS_MAIN(TestParameterChangeSet)
#include "tst_parameterchangeset.moc"
