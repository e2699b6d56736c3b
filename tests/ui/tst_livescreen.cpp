// The live view (issue 10, "Live view"): aligned charts on one time axis,
// thresholds from the session's settings, pause and scroll back, zoom, the
// cursor readout, the window length, no work while hidden or minimised,
// readouts that neither jump nor read "−0", the palette, and screenshots of a
// live simulated suit at 1024×640 and 1920×1080.

#include "LiveScreenRig.h"

#include <qwt_interval.h>
#include <qwt_plot.h>
#include <qwt_scale_div.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

class TestLiveScreen : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void chartsShareOneAlignedTimeAxis()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 4.0, 200.0);
        rig.screen->refresh();
        rig.settle();
        const ui::TimePlotStack *stack = rig.screen->plot();
        const QList<QwtPlot *> panes = stack->findChildren<QwtPlot *>();
        QCOMPARE(panes.size(), stack->paneCount());
        QVERIFY(panes.size() >= 5);
        int timeLabels = 0;
        for (int i = 0; i < stack->paneCount(); ++i) {
            QCOMPARE(stack->plotAreaLeft(i), stack->plotAreaLeft(0));
            QCOMPARE(stack->plotAreaRight(i), stack->plotAreaRight(0));
            QCOMPARE(panes[i]->axisScaleDiv(QwtAxis::XBottom).interval(),
                     panes[0]->axisScaleDiv(QwtAxis::XBottom).interval());
            timeLabels +=
                panes[i]->isAxisVisible(QwtAxis::XBottom) && !panes[i]->axisTitle(QwtAxis::XBottom).isEmpty()
                    ? 1
                    : 0;
        }
        QCOMPARE(timeLabels, 1);
        // % and ° on separate axes of the strain pane; one trace, the right axis reads it as flexion
        // (20 % is 57° for the default sensor), so no second line hides the strain.
        const int strainPane = rig.screen->charts()->strainPane();
        QCOMPARE(stack->paneLabel(strainPane, ui::TimePlotStack::Side::Left), QStringLiteral("strain (%)"));
        QCOMPARE(stack->paneLabel(strainPane, ui::TimePlotStack::Side::Right), QStringLiteral("flexion (°)"));
        QVERIFY(panes[strainPane]->isAxisVisible(QwtAxis::YRight));
        QVERIFY(
            panes[strainPane]->axisScaleDraw(QwtAxis::YRight)->hasComponent(QwtAbstractScaleDraw::Labels));
        QVERIFY(qAbs(stack->valueUpper(strainPane, ui::TimePlotStack::Side::Right) -
                     stack->valueUpper(strainPane, ui::TimePlotStack::Side::Left) * 57.2958 / 20.0) < 0.01);
        QCOMPARE(rig.screen->charts()->seriesOf(LiveChannel::LumbarFlexionDeg), -1);
        QCOMPARE(rig.screen->charts()->seriesOf(LiveChannel::CurvaturePerM), -1);
        // No rotated axis titles: they ran into each other in short panes.
        for (QwtPlot *p : panes)
            QVERIFY(p->axisTitle(QwtAxis::YLeft).isEmpty());
        // Every other live signal is drawn, thrust and line pressure included.
        for (LiveChannel c :
             {LiveChannel::PressureKpa, LiveChannel::StrainPct, LiveChannel::StrokeMm,
              LiveChannel::StrokeCommandMm, LiveChannel::ThrustN, LiveChannel::LinePressureMpa})
            QVERIFY2(rig.screen->plot()->pointCount(rig.screen->charts()->seriesOf(c)) > 700,
                     qPrintable(QString::number(int(c))));
        // The controller-state band: Disarmed, then Following.
        QCOMPARE(rig.screen->plot()->bandSegmentsShown(rig.screen->charts()->statePane()), 2);
    }

    void noEmptyNegativeTimeAtStartUp()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.screen->refresh();
        QCOMPARE(rig.screen->shownSpan().fromS, 0.0); // nothing yet: 0 to 10 s, not −10 to 0
        rig.push(3.0, 5.0, 100.0);                    // a session that began at 3 s
        rig.screen->refresh();
        QCOMPARE(rig.screen->shownSpan().fromS, 3.0);
        QCOMPARE(rig.screen->shownSpan().toS, 13.0);
        rig.push(5.01, 20.0, 100.0);
        rig.screen->refresh();
        QVERIFY(qAbs(rig.screen->shownSpan().toS - rig.history.latestTimeS()) < 1e-9);
        QVERIFY(qAbs(rig.screen->shownSpan().toS - rig.screen->shownSpan().fromS - 10.0) < 1e-9);
    }

    void thresholdsAreDrawnFromTheSettings()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        ui::TimePlotStack *plot = rig.screen->plot();
        const ui::LiveScreenCharts *charts = rig.screen->charts();
        const control::ControllerSettings defaults;
        QVERIFY(plot->isLevelShown(charts->activationLevel()));
        QVERIFY(plot->isLevelShown(charts->releaseLevel()));
        QCOMPARE(plot->levelValue(charts->activationLevel()), defaults.activationPressureKpa);
        QCOMPARE(plot->levelValue(charts->releaseLevel()),
                 defaults.activationPressureKpa + defaults.activationHysteresisKpa);

        // A session applies new thresholds: the lines follow when the controller accepts them.
        QString error;
        QVERIFY2(rig.connection.connectTo(QStringLiteral("sim"), &error), qPrintable(error));
        control::ControllerSettings changed = rig.connection.session()->activeSettings();
        changed.activationPressureKpa = 265.0;
        changed.activationHysteresisKpa = 8.0;
        QSignalSpy applied(rig.connection.session(), &runtime::SuitSession::settingsApplied);
        rig.connection.session()->applySettings(changed);
        QTRY_COMPARE_WITH_TIMEOUT(applied.count(), 1, 5000);
        QCOMPARE(plot->levelValue(charts->activationLevel()), 265.0);
        QCOMPARE(plot->levelValue(charts->releaseLevel()), 273.0);
        rig.connection.disconnectSuit();
    }

    void pauseAndScrollBackShowOlderData()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 11 * 60.0, 20.0); // eleven minutes
        rig.screen->refresh();
        QVERIFY(rig.screen->isFollowing());
        const double newest = rig.history.latestTimeS();
        QVERIFY(qAbs(rig.screen->shownSpan().toS - newest) < 1e-9);

        auto *pause = rig.screen->findChild<QPushButton *>(QStringLiteral("liveFollowButton"));
        QTest::mouseClick(pause, Qt::LeftButton);
        QVERIFY(!rig.screen->isFollowing());
        auto *scroll = rig.screen->findChild<QScrollBar *>(QStringLiteral("liveScrollBar"));
        QVERIFY(scroll->maximum() >= int((10 * 60.0 - 10.0) / 0.1)); // at least 10 min to scroll back
        scroll->setValue(0);                                         // the oldest window
        QVERIFY(!rig.screen->isFollowing());
        const ui::TimeSpan span = rig.screen->shownSpan();
        QVERIFY2(span.fromS < 1.0 && newest - span.toS >= 10 * 60.0, qPrintable(QString::number(span.fromS)));
        QCOMPARE(rig.screen->plot()->timeFromS(), span.fromS);
        // The plot holds that old data, not the newest: pressure = 300 − t/10.
        const int pressure = rig.screen->charts()->seriesOf(LiveChannel::PressureKpa);
        QVERIFY(qAbs(rig.screen->plot()->valueAt(pressure, 5.0) - (300.0 - 0.5)) < 0.01);
        QVERIFY(std::isnan(rig.screen->plot()->valueAt(pressure, -1.0)));
        // Data keep arriving while paused; the view stays put.
        rig.push(11 * 60.0 + 0.05, 11 * 60.0 + 2.0, 20.0);
        rig.screen->refresh();
        QCOMPARE(rig.screen->shownSpan().fromS, span.fromS);
        // Back to live.
        QTest::mouseClick(pause, Qt::LeftButton);
        QVERIFY(rig.screen->isFollowing());
        QVERIFY(qAbs(rig.screen->shownSpan().toS - rig.history.latestTimeS()) < 1e-9);
        QVERIFY(qAbs(rig.screen->plot()->valueAt(pressure, rig.history.latestTimeS()) -
                     (300.0 - rig.history.latestTimeS() / 10.0)) < 0.01);
    }

    void wheelZoomsTheTimeAxisAndPauses()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 60.0, 50.0);
        rig.screen->refresh();
        rig.settle();
        QWidget *plot = rig.canvas();
        const QRect rect = plot->rect();
        const QPoint at = rect.center();
        QWheelEvent wheel(QPointF(at), plot->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(plot, &wheel);
        QVERIFY(!rig.screen->isFollowing());
        const ui::TimeSpan span = rig.screen->shownSpan();
        QVERIFY2(span.toS - span.fromS < 9.0, qPrintable(QString::number(span.toS - span.fromS)));
        QCOMPARE(rig.screen->plot()->timeToS(), span.toS);
    }

    void draggingTheTimeAxisScrollsBack()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 60.0, 50.0);
        rig.screen->refresh();
        rig.settle();
        QWidget *plot = rig.canvas();
        const QRect rect = plot->rect();
        const QPoint from = rect.center();
        const QPoint to = from + QPoint(rect.width() / 4, 0); // drag right: earlier data come into view
        QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(to), plot->mapToGlobal(QPointF(to)), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(plot, &move);
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, to);
        QVERIFY(!rig.screen->isFollowing());
        const ui::TimeSpan span = rig.screen->shownSpan();
        QVERIFY2(span.toS < 60.0 - 2.0 && span.toS > 60.0 - 3.0, qPrintable(QString::number(span.toS)));
        QVERIFY(qAbs(span.toS - span.fromS - 10.0) < 1e-6); // a pan keeps the window length
    }

    void cursorReadoutShowsValuesAtTheMouseTime()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 30.0, 100.0);
        rig.screen->refresh();
        rig.settle();
        QWidget *plot = rig.canvas();
        const QRect rect = plot->rect();
        const QPoint at(rect.left() + rect.width() / 4, rect.center().y());
        QTest::mouseMove(plot, at);
        const double t = rig.screen->plot()->canvasXToTime(0, at.x());
        QVERIFY(std::abs(rig.screen->plot()->cursorTime() - t) < 1e-9);
        QVERIFY(t > 20.0 && t < 25.0);
        // The newest sample at or before t (pressure = 300 − t/10), not the newest of all.
        const auto before = rig.history.window(LiveChannel::PressureKpa, t - 0.5, t);
        QVERIFY(!before.empty() && before.back().timeS <= t && t - before.back().timeS < 0.011);
        QCOMPARE(rig.screen->readout(LiveChannel::PressureKpa)->valueText(),
                 ui::NumericReadout::format(before.back().value, 1));
        QVERIFY(rig.screen->readout(LiveChannel::PressureKpa)->valueText() !=
                ui::NumericReadout::format(300.0 - 3.0, 1));
        auto *at_ = rig.screen->findChild<QLabel *>(QStringLiteral("liveValuesAt"));
        QVERIFY2(at_->text().contains(QString::number(t, 'f', 2)), qPrintable(at_->text()));
        // The state readout follows the cursor too: Disarmed before 15 s.
        auto *state = rig.screen->findChild<QLabel *>(QStringLiteral("liveStateReadout"));
        QCOMPARE(state->text(), ui::LiveScreenCharts::stateName(2));
        rig.screen->setCursorTime(5.0);
        QCOMPARE(state->text(), ui::LiveScreenCharts::stateName(0));
        rig.screen->setCursorTime(std::nan(""));
        QVERIFY(at_->text() == QStringLiteral("Values now"));
    }

    void windowLengthChoice()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 120.0, 20.0);
        rig.screen->refresh();
        auto *combo = rig.screen->findChild<QComboBox *>(QStringLiteral("liveWindowCombo"));
        QCOMPARE(combo->count(), int(ui::LiveScreen::windowChoicesS().size()));
        combo->setFocus();
        QTest::keyClick(combo, Qt::Key_Down); // 10 s -> 30 s
        const ui::TimeSpan span = rig.screen->shownSpan();
        QVERIFY(qAbs(span.toS - span.fromS - 30.0) < 1e-9);
        QCOMPARE(rig.screen->plot()->timeToS() - rig.screen->plot()->timeFromS(), span.toS - span.fromS);
        rig.screen->setWindowS(5.0);
        QVERIFY(qAbs(rig.screen->shownSpan().toS - rig.screen->shownSpan().fromS - 5.0) < 1e-9);
        QCOMPARE(combo->currentText(), QStringLiteral("5 s"));
        rig.screen->setWindowS(-3.0); // nonsense is clamped, not obeyed
        QVERIFY(rig.screen->shownSpan().toS - rig.screen->shownSpan().fromS >= 0.5);
    }

    void noReplotWhileHiddenOrMinimised()
    {
        Rig rig;
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 2.0, 100.0);
        rig.screen->refresh();
        rig.settle();
        const int replots = rig.screen->plot()->replotCount();
        const int refreshes = rig.screen->refreshCount();
        QVERIFY(replots > 0);

        rig.window.showMinimized();
        QVERIFY(rig.window.isMinimized());
        rig.push(2.01, 3.0, 100.0); // drain() emits appended(): the screen must ignore it
        rig.settle();
        QCOMPARE(rig.screen->plot()->replotCount(), replots);
        QCOMPARE(rig.screen->refreshCount(), refreshes);

        rig.window.hide();
        rig.push(3.01, 4.0, 100.0);
        rig.settle();
        QCOMPARE(rig.screen->plot()->replotCount(), replots);
        QCOMPARE(rig.screen->refreshCount(), refreshes);

        rig.window.showNormal(); // back: catches up at once
        QVERIFY(QTest::qWaitForWindowExposed(&rig.window));
        rig.settle();
        QVERIFY(rig.screen->plot()->replotCount() > replots);
        QVERIFY(qAbs(rig.screen->shownSpan().fromS) < 1e-9);
        const int pressure = rig.screen->charts()->seriesOf(LiveChannel::PressureKpa);
        QVERIFY(rig.screen->plot()->valueAt(pressure, 4.0) < 300.0 - 0.39);
    }

    void readoutsKeepTheirWidthAndNeverReadMinusZero()
    {
        QCOMPARE(ui::NumericReadout::format(-0.04, 1), QStringLiteral("0.0"));
        QCOMPARE(ui::NumericReadout::format(-0.0, 0), QStringLiteral("0"));
        QCOMPARE(ui::NumericReadout::format(-0.4, 0), QStringLiteral("0"));
        QCOMPARE(ui::NumericReadout::format(-1.26, 1), QString(QChar(0x2212)) + QStringLiteral("1.3"));
        QCOMPARE(ui::NumericReadout::format(std::nan(""), 1), QString(QChar(0x2014)));
        QCOMPARE(ui::NumericReadout::format(INFINITY, 1), QString(QChar(0x2014)));

        Rig rig;
        QVERIFY(rig.showAndWait());
        ui::NumericReadout *r = rig.screen->readout(LiveChannel::StrainPct);
        auto *value = r->findChild<QLabel *>(QStringLiteral("readoutValue"));
        r->setValue(0.0);
        QCoreApplication::processEvents();
        const QRect before = value->geometry();
        for (double v : {-88.8, 1.0, 11.1, -0.01, std::nan("")}) {
            r->setValue(v);
            QCoreApplication::processEvents();
            QCOMPARE(value->geometry(), before);
            QVERIFY(value->fontMetrics().horizontalAdvance(value->text()) <= value->width());
        }
        QVERIFY(value->font().pointSizeF() > rig.screen->font().pointSizeF() * 1.5); // large type
    }

    void spineFigureBendsWithFlexion()
    {
        ui::SpineGauge gauge;
        gauge.resize(gauge.sizeHint());
        gauge.setFlexionDeg(0.2);
        QCOMPARE(gauge.shownFlexionDeg(), 0.0);
        const QImage upright = gauge.grab().toImage();
        gauge.setFlexionDeg(45.0);
        QCOMPARE(gauge.shownFlexionDeg(), 45.0);
        const QImage bent = gauge.grab().toImage();
        QVERIFY(upright != bent);
        // Bent forward, the head moves right: more ink in the right half than upright.
        auto inkRight = [](const QImage &img) {
            int n = 0;
            const QRgb bg = img.pixel(1, img.height() - 1);
            for (int y = img.height() / 5; y < img.height() / 2; ++y)
                for (int x = img.width() / 2; x < img.width() * 4 / 5; ++x)
                    n += img.pixel(x, y) != bg;
            return n;
        };
        QVERIFY2(inkRight(bent) > inkRight(upright) + 20,
                 qPrintable(QStringLiteral("%1 vs %2").arg(inkRight(bent)).arg(inkRight(upright))));

        Rig rig; // the screen feeds it the measured flexion
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 1.0, 100.0);
        rig.screen->refresh();
        // Numbers and figure change at most 20 times a second, but the newest always lands.
        QTRY_COMPARE_WITH_TIMEOUT(rig.screen->spineGauge()->shownFlexionDeg(), 20.0, 1000);
    }

    void followsTheDarkPalette()
    {
        Rig rig;
        QPalette dark;
        dark.setColor(QPalette::Base, QColor(30, 30, 34));
        dark.setColor(QPalette::Window, QColor(40, 40, 44));
        dark.setColor(QPalette::WindowText, QColor(230, 230, 230));
        dark.setColor(QPalette::Text, QColor(230, 230, 230));
        rig.window.setPalette(dark);
        QVERIFY(rig.showAndWait());
        rig.push(0.0, 2.0, 100.0);
        rig.screen->refresh();
        rig.settle();
        const QImage image = rig.canvas()->grab().toImage();
        const QRect rect = rig.canvas()->rect();
        int base = 0, all = 0; // most of a plot area is background: the palette's base
        for (int y = rect.top() + 2; y < rect.bottom() - 2; y += 3)
            for (int x = rect.left() + 2; x < rect.right() - 2; x += 3, ++all)
                base += QColor(image.pixel(x, y)) == QColor(30, 30, 34);
        QVERIFY2(base > all * 3 / 4, qPrintable(QStringLiteral("%1 of %2").arg(base).arg(all)));
        QTRY_VERIFY(rig.screen->readout(LiveChannel::ThrustN)->valueText() == QStringLiteral("500"));
        const auto *pane = rig.screen->plot()->findChild<QwtPlot *>();
        QCOMPARE(pane->axisWidget(QwtAxis::YLeft)->palette().color(QPalette::Text), QColor(230, 230, 230));
        QVERIFY(
            sare::ui::captureWidgetToPng(&rig.window, screenshotPath(QStringLiteral("live_dark_1024x640")))
                .isEmpty());
    }

    void screenshotsOfALiveSimulatedSuit_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<double>("fontScale"); // a 4K screen at 192 dpi: twice the font in pixels
        QTest::newRow("1024x640") << QSize(1024, 640) << 1.0;
        QTest::newRow("1920x1080") << QSize(1920, 1080) << 1.0;
        QTest::newRow("3840x2160") << QSize(3840, 2160) << 2.0;
    }
    void screenshotsOfALiveSimulatedSuit()
    {
        QFETCH(QSize, size);
        QFETCH(double, fontScale);
        Rig rig;
        QFont font = rig.window.font();
        font.setPointSizeF(font.pointSizeF() * fontScale);
        rig.window.setFont(font);
        rig.window.resize(size);
        QString error;
        QVERIFY2(rig.connection.connectTo(QStringLiteral("sim"), &error), qPrintable(error));
        rig.history.start();
        QVERIFY(rig.showAndWait());
        rig.connection.session()->arm();
        // Until the simulated worker has stooped and the controller followed.
        QTRY_VERIFY_WITH_TIMEOUT(!rig.history.all(LiveChannel::PressureKpa).empty(), 5000);
        const double first = rig.history.all(LiveChannel::PressureKpa).front().timeS;
        QTRY_VERIFY_WITH_TIMEOUT(rig.history.latestTimeS() - first > 7.0, 15000);
        QVERIFY(rig.screen->plot()->replotCount() > 30);
        qInfo("live screen minimum %dx%d", rig.screen->minimumSizeHint().width(),
              rig.screen->minimumSizeHint().height());
        QVERIFY(rig.window.minimumSizeHint().width() <= size.width());
        QVERIFY(rig.window.minimumSizeHint().height() <= size.height());
        const QString path =
            screenshotPath(QStringLiteral("live_%1x%2").arg(size.width()).arg(size.height()));
        QCOMPARE(sare::ui::captureWidgetToPng(&rig.window, path), QString());
        rig.connection.disconnectSuit();
    }
};

QTEST_MAIN(TestLiveScreen)
#include "tst_livescreen.moc"
