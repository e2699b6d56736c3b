// The line-pressure thermometer (QwtThermo) on the Live screen: it reads the
// history's line pressure at the readouts' time, its scale and alarm follow the
// controller's over-pressure limit, and no data empties it.

#include "LiveScreenRig.h"
#include "ui/widgets/LinePressureThermo.h"

#include <cmath>
#include <qwt_thermo.h>

using namespace live_rig;

class TestLinePressureThermo : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void theBarRisesToTheLimitAndAlarmsPastIt()
    {
        sare::ui::LinePressureThermo thermo;
        QCOMPARE(thermo.limit(), 4.5);
        QCOMPARE(thermo.thermo()->upperBound(), 1.25 * 4.5);
        QCOMPARE(thermo.thermo()->alarmLevel(), 4.5);
        thermo.setValue(3.81); // the paper's working point (eq. 3)
        QCOMPARE(thermo.value(), 3.81);
        QVERIFY(!thermo.isAlarmed());
        thermo.setValue(4.6);
        QVERIFY(thermo.isAlarmed());
        thermo.setLimit(5.0);
        QVERIFY(!thermo.isAlarmed());
        QCOMPARE(thermo.thermo()->upperBound(), 6.25);
        thermo.setLimit(-1.0); // nonsense: the limit stays
        QCOMPARE(thermo.limit(), 5.0);
        thermo.setValue(std::nan(""));
        QCOMPARE(thermo.value(), 0.0);
    }

    void theLiveScreenShowsTheHistorysLinePressure()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 2.0, 100.0); // line pressure 2.0 MPa throughout
        rig.screen->refresh();
        rig.settle();
        sare::ui::LinePressureThermo *thermo = rig.screen->linePressureThermo();
        QVERIFY(thermo && thermo->isVisible());
        QTRY_COMPARE(thermo->value(), 2.0);
        QCOMPARE(thermo->limit(), rig.connection.settings().linePressureLimitMpa);
    }
};

QTEST_MAIN(TestLinePressureThermo)
#include "tst_linepressurethermo.moc"
