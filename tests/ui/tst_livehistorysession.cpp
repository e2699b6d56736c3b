// The Thresholds preview's recording from the live history (ui/preview/LiveHistorySession): the
// cut holds the last N lifts the history's strain shows (the trials' rule), starts where the worker
// stood most upright before the first of them, re-enacts the recorded state there as an arm, and
// carries the active parameters; a history without a lift, an empty one and a state channel with values that
// are no state give no cut or skip what is not a state.

#include "core/control/ControllerParameters.h"
#include "ui/preview/LiveHistorySession.h"

#include <QtTest>
#include <cmath>
#include <numbers>
#include <vector>

using namespace sare;
using control::ControllerState;
using devices::LiveSample;

namespace {

constexpr double kRateHz = 500.0;
constexpr double kLiftEveryS = 6.0;
// Where a lift's strain crosses the lower threshold (3 % of the stoop's 15 % sine): after its
// start, and as long before its end.
const double kCrossS = 3.0 / std::numbers::pi * std::asin(3.0 / 15.0);

// A worker lifting every 6 s from t = 10 s (a 3 s stoop to 15 % strain), armed at t = 5 s: the
// history's pressure, strain and state as the GUI drains them.
struct History {
    std::vector<LiveSample> pressure, strain, state;
    explicit History(double durationS, double firstSampleS = 0.0)
    {
        for (long i = long(firstSampleS * kRateHz); i < long(durationS * kRateHz); ++i) {
            const double t = double(i) / kRateHz;
            const double phase = std::fmod(t - 10.0, kLiftEveryS);
            const double s = t >= 10.0 && phase < 3.0 ? 15.0 * std::sin(std::numbers::pi * phase / 3.0) : 0.0;
            strain.push_back({t, s});
            pressure.push_back({t, 300.0 - 4.5 * s});
            const ControllerState st = t < 5.0   ? ControllerState::Disarmed
                                       : s > 4.5 ? ControllerState::Assisting
                                                 : ControllerState::Armed;
            state.push_back({t, double(int(st))});
        }
    }
};

control::ParameterValues active()
{
    return control::ControllerParameters::fromSettings(control::ControllerSettings{});
}

} // namespace

class TestLiveHistorySession : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void theCutHoldsTheLastLiftsFromALeadInBeforeThem()
    {
        const History h(130.0); // lifts start at 10, 16, ..., 124 s: 20 complete
        const ui::LiveHistoryCut cut =
            ui::LiveHistorySession::lastLifts(h.pressure, h.state, h.strain, active(), 5);
        QVERIFY(cut.liftsFound >= 5);
        // The fifth-newest lift starts at 100 s; the worker is upright again (300 kPa) from 97 s.
        QVERIFY2(std::abs(cut.offsetS - 97.0) < 0.01, qPrintable(QString::number(cut.offsetS)));
        QVERIFY(std::abs(cut.lastLiftEndS - (124.0 + 3.0 - kCrossS)) < 0.01);
        const replay::RecordedSession &s = cut.session;
        QCOMPARE(s.kind, QStringLiteral("live history"));
        QCOMPARE(s.pressure.front().timeUs, control::TimeUs(0));
        QVERIFY(std::abs(double(s.pressure.back().timeUs) / 1e6 - (130.0 - 1.0 / kRateHz - cut.offsetS)) <
                1e-3);
        QVERIFY(std::abs(s.framePeriodS - 0.002) < 1e-9);
        QCOMPARE(s.parameters, active());
        // Armed at the cut: an arm at its zero, then each change of the channel.
        QVERIFY(!s.states.empty());
        QCOMPARE(s.states.front().timeUs, control::TimeUs(ui::LiveHistorySession::kArmDelayS * 1e6));
        QCOMPARE(s.states.front().from, ControllerState::Disarmed);
        QCOMPARE(s.states.front().to, ControllerState::Armed);
        QCOMPARE(int(s.states.size()), 1 + 2 * 5); // into and out of Assisting in each of the 5 lifts
        QCOMPARE(int(s.actions.size()), 1);
        QCOMPARE(s.actions.front().kind, replay::OperatorAction::Kind::Arm);
    }

    void fewerLiftsThanAskedForCutFromTheHistorysStart()
    {
        const History h(30.0); // lifts at 10, 16 s complete; the one at 22 s too; 28 s is under way
        const ui::LiveHistoryCut cut =
            ui::LiveHistorySession::lastLifts(h.pressure, h.state, h.strain, active(), 5);
        QCOMPARE(cut.liftsFound, 3);
        QVERIFY(std::abs(cut.offsetS - (10.0 + kCrossS - ui::LiveHistorySession::kLeadInS)) <
                0.01); // upright before
        // Disarmed until 5 s: the arm is the recorded one, not one made up at the cut's zero.
        QCOMPARE(cut.session.states.front().from, ControllerState::Disarmed);
        QVERIFY(std::abs(double(cut.session.states.front().timeUs) / 1e6 - (5.0 - cut.offsetS)) < 0.01);
    }

    void aLongHistoryIsNotCopiedWhole()
    {
        const History h(900.0); // 15 minutes of history
        const ui::LiveHistoryCut cut =
            ui::LiveHistorySession::lastLifts(h.pressure, h.state, h.strain, active(), 3);
        QVERIFY(cut.liftsFound >= 3);
        QVERIFY2(double(cut.session.pressure.size()) / kRateHz < 3 * kLiftEveryS + 10.0,
                 qPrintable(QString::number(cut.session.pressure.size())));
    }

    void noLiftNoCut()
    {
        const History h(9.0); // upright until the first lift at 10 s
        const ui::LiveHistoryCut cut =
            ui::LiveHistorySession::lastLifts(h.pressure, h.state, h.strain, active(), 5);
        QCOMPARE(cut.liftsFound, 0);
        QVERIFY(cut.session.pressure.empty());
        const ui::LiveHistoryCut none = ui::LiveHistorySession::lastLifts({}, {}, {}, active(), 5);
        QCOMPARE(none.liftsFound, 0);
        QVERIFY(none.session.pressure.empty());
    }

    void valuesThatAreNoStateAreSkipped()
    {
        History h(30.0);
        for (std::size_t i = 0; i < h.state.size(); i += 97)
            h.state[i].value = i % 2 ? std::nan("") : 42.0;
        const ui::LiveHistoryCut cut =
            ui::LiveHistorySession::lastLifts(h.pressure, h.state, h.strain, active(), 5);
        for (const replay::RecordedStateChange &c : cut.session.states)
            QVERIFY(int(c.to) < control::kControllerStateCount);
        QCOMPARE(int(cut.session.states.size()), 1 + 2 * 3 + 1); // and into Assisting in the lift at 28 s
    }
};

QTEST_GUILESS_MAIN(TestLiveHistorySession)
#include "tst_livehistorysession.moc"
