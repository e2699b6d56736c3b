// The external EMG dialog offscreen on a real studio database: a suit EDF+
// with strain over three counted lifts, and the lab's files whose EMG bursts
// are those lifts 2.5 s earlier (suit time = file time + 2.5 s). Attaching a
// CSV by offset stores that channel and offset; the EMG channel is preselected;
// Enter attaches and Esc attaches nothing; an unreadable file is named with its
// line and nothing is attached; an offset putting no lift inside the EMG is
// refused with the dialog left open; a missing suit recording is named and
// leaves the offset to align by; an EDF+ sharing the "trigger" annotation
// fills the offset. Screenshots go to the test's screenshots/ directory
// (emgattach-*.png), the aligned dialog at 1024x640 and 1600x1000, light and dark.

#include "tests/ui/EmgAttachFixture.h"
#include "ui/WindowCapture.h"
#include "ui/plot/EmgAlignmentPlot.h"
#include "ui/trial/EmgAttachDialog.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QStandardPaths>
#include <QWheelEvent>
#include <QtTest>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>

#include <cmath>

using namespace sare;
using namespace sare::storage;
using namespace sare::test;

namespace {

template <typename T> T *child(const QWidget &parent, const char *name)
{
    return parent.findChild<T *>(QString::fromLatin1(name));
}

// Under the build tree, not /tmp: a parallel run of this test must not write over it.
QString capture(QWidget *widget, const QString &name)
{
    const QString dir = QCoreApplication::applicationDirPath() + QStringLiteral("/screenshots");
    QDir().mkpath(dir);
    return ui::captureWidgetToPng(widget, dir + QStringLiteral("/emgattach-%1.png").arg(name));
}

} // namespace

class TestEmgAttachDialog : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void attachesTheCsvChannelAtTheOffset()
    {
        Fixture f;
        QString error;
        QVERIFY2(f.setUp(&error), qPrintable(error));
        ui::EmgAttachDialog dialog(*f.store, f.run, f.suitPath, QStringLiteral("Operator A"));
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        auto *attach = child<QPushButton>(dialog, "attachButton");
        QVERIFY(!attach->isEnabled()); // nothing to attach yet

        auto *path = child<QLineEdit>(dialog, "externalPathEdit");
        path->setFocus();
        QTest::keyClicks(path, f.csvPath);
        QTest::keyClick(path, Qt::Key_Return); // reads the file; attaches nothing
        QTRY_VERIFY(!dialog.isReading());
        QCOMPARE(dialog.result(), int(QDialog::Rejected));
        QVERIFY(dialog.isVisible());
        auto *channel = child<QComboBox>(dialog, "channelCombo");
        QCOMPARE(channel->count(), 2);
        QCOMPARE(channel->currentData().toString(), QStringLiteral("EMG L"));
        QVERIFY(attach->isEnabled());
        QVERIFY(!child<QLabel>(dialog, "errorLabel")->isVisible());
        QVERIFY(dialog.alignmentPlot()->strainGraph()->dataSize() > 0);
        QCOMPARE(dialog.alignmentPlot()->liftAreaCount(), 3);

        auto *offset = child<QDoubleSpinBox>(dialog, "offsetSpin");
        QCOMPARE(offset->decimals(), 3);
        QCOMPARE(offset->maximum(), 3600.0);
        QCOMPARE(offset->minimum(), -3600.0);
        offset->setValue(kOffsetS);
        // The plot follows: the envelope starts at the file's start shifted into suit time.
        QCOMPARE(dialog.alignmentPlot()->emgGraph()->sample(0).x(), kOffsetS);
        QVERIFY(child<QLabel>(dialog, "coverageLabel")->text().startsWith(QStringLiteral("3 of 3 valid")));
        QVERIFY(capture(&dialog, QStringLiteral("dialog")).isEmpty());
        child<QCheckBox>(dialog, "rawCheck")->click();
        QVERIFY(dialog.alignmentPlot()->showsRaw());
        QVERIFY(dialog.alignmentPlot()->plot()->axisInterval(QwtAxis::YRight).minValue() <
                0.0); // raw swings both ways
        QCOMPARE(dialog.alignmentPlot()->emgGraph()->sample(0).x(), kOffsetS);
        QVERIFY(capture(&dialog, QStringLiteral("dialog-raw")).isEmpty());

        QTest::mouseClick(attach, Qt::LeftButton);
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        QVERIFY(dialog.attachmentId());
        const auto stored = f.store->emgAttachment(f.run.id);
        QVERIFY(stored);
        QCOMPARE(stored->first.id, *dialog.attachmentId());
        QCOMPARE(stored->first.channel, QStringLiteral("EMG L"));
        QCOMPARE(stored->first.offsetS, kOffsetS);
        QCOMPARE(stored->first.alignment, QStringLiteral("offset"));
        QCOMPARE(stored->first.operatorName, QStringLiteral("Operator A"));
        QCOMPARE(stored->second.path, f.csvPath);
        QCOMPARE(stored->second.kind, TrialFileKind::Csv);
    }

    void escAttachesNothing()
    {
        Fixture f;
        QString error;
        QVERIFY2(f.setUp(&error), qPrintable(error));
        ui::EmgAttachDialog dialog(*f.store, f.run, f.suitPath, QStringLiteral("Operator A"));
        dialog.show();
        dialog.setExternalPath(f.csvPath);
        QTRY_VERIFY(!dialog.isReading());
        QTest::keyClick(&dialog, Qt::Key_Escape);
        QCOMPARE(dialog.result(), int(QDialog::Rejected));
        QVERIFY(!f.store->emgAttachment(f.run.id));
    }

    void unreadableFileIsNamedAndNothingAttached()
    {
        Fixture f;
        QString error;
        QVERIFY2(f.setUp(&error), qPrintable(error));
        const QString bad = f.dir.filePath(QStringLiteral("bad.csv"));
        QVERIFY(writeText(bad, "time_s,EMG L\n0.000,0.1\n0.001,abc\n0.002,0.3\n"));
        ui::EmgAttachDialog dialog(*f.store, f.run, f.suitPath, QStringLiteral("Operator A"));
        dialog.show();
        dialog.setExternalPath(bad);
        QTRY_VERIFY(!dialog.isReading());
        auto *shown = child<QLabel>(dialog, "errorLabel");
        QVERIFY(shown->isVisible());
        QVERIFY2(shown->text().contains(QStringLiteral("bad.csv:3")), qPrintable(shown->text()));
        QCOMPARE(child<QComboBox>(dialog, "channelCombo")->count(), 0);
        QVERIFY(!child<QPushButton>(dialog, "attachButton")->isEnabled());
        QTest::keyClick(&dialog, Qt::Key_Return);
        QVERIFY(dialog.isVisible());
        QVERIFY(!f.store->emgAttachment(f.run.id));
        QVERIFY(capture(&dialog, QStringLiteral("dialog-error")).isEmpty());
    }

    void aNewFileReplacesOneStillBeingRead()
    {
        Fixture f;
        QString error;
        QVERIFY2(f.setUp(&error), qPrintable(error));
        const QString bad = f.dir.filePath(QStringLiteral("bad.csv"));
        QVERIFY(writeText(bad, "time_s,EMG L\n0.000,abc\n"));
        ui::EmgAttachDialog dialog(*f.store, f.run, f.suitPath, QStringLiteral("Operator A"));
        dialog.show();
        dialog.setExternalPath(bad);
        dialog.setExternalPath(f.csvPath); // before the first read is back: its result never shows
        QTRY_VERIFY(!dialog.isReading());
        QTest::qWait(50);
        QVERIFY(!child<QLabel>(dialog, "errorLabel")->isVisible());
        QCOMPARE(child<QComboBox>(dialog, "channelCombo")->currentData().toString(), QStringLiteral("EMG L"));
        QCOMPARE(dialog.choice().path, f.csvPath);
    }

    void missingSuitRecordingIsNamedAndOffsetStillWorks()
    {
        Fixture f;
        QString error;
        QVERIFY2(f.setUp(&error), qPrintable(error));
        ui::EmgAttachDialog dialog(*f.store, f.run, f.dir.filePath(QStringLiteral("gone.edf")),
                                   QStringLiteral("Operator A"));
        dialog.show();
        dialog.setExternalPath(f.csvPath);
        QTRY_VERIFY(!dialog.isReading());
        auto *shown = child<QLabel>(dialog, "errorLabel");
        QVERIFY(shown->isVisible());
        QVERIFY2(shown->text().contains(QStringLiteral("gone.edf")), qPrintable(shown->text()));
        QVERIFY(!child<QRadioButton>(dialog, "annotationRadio")->isEnabled());
        QVERIFY(child<QPushButton>(dialog, "attachButton")->isEnabled());
        QCOMPARE(dialog.alignmentPlot()->strainGraph()->dataSize(), size_t(0));
    }

    void offsetMissingTheLiftsIsRefusedAndTheDialogStays()
    {
        Fixture f;
        QString error;
        QVERIFY2(f.setUp(&error), qPrintable(error));
        ui::EmgAttachDialog dialog(*f.store, f.run, f.suitPath, QStringLiteral("Operator A"));
        dialog.show();
        dialog.setExternalPath(f.csvPath);
        QTRY_VERIFY(!dialog.isReading());
        child<QDoubleSpinBox>(dialog, "offsetSpin")->setValue(100.0);
        QVERIFY(child<QLabel>(dialog, "coverageLabel")->text().startsWith(QStringLiteral("0 of 3 valid")));
        QTest::mouseClick(child<QPushButton>(dialog, "attachButton"), Qt::LeftButton);
        QVERIFY(dialog.isVisible());
        QVERIFY(!dialog.attachmentId());
        auto *shown = child<QLabel>(dialog, "errorLabel");
        QVERIFY(shown->isVisible());
        QVERIFY2(shown->text().startsWith(QStringLiteral("Not attached")), qPrintable(shown->text()));
        QVERIFY(!f.store->emgAttachment(f.run.id));
        QVERIFY(capture(&dialog, QStringLiteral("dialog-refused")).isEmpty());
    }

    void annotationFillsTheOffsetAndEnterAttaches()
    {
        Fixture f;
        QString error;
        QVERIFY2(f.setUp(&error), qPrintable(error));
        const QString lab = f.dir.filePath(QStringLiteral("lab.edf"));
        QVERIFY2(writeExternalEdf(lab, &error), qPrintable(error));
        ui::EmgAttachDialog dialog(*f.store, f.run, f.suitPath, QStringLiteral("Operator A"));
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.setExternalPath(lab);
        QTRY_VERIFY(!dialog.isReading());
        auto *byAnnotation = child<QRadioButton>(dialog, "annotationRadio");
        QVERIFY(byAnnotation->isEnabled());
        auto *labels = child<QComboBox>(dialog, "annotationCombo");
        QCOMPARE(labels->count(), 1);
        QCOMPARE(labels->currentText(), QStringLiteral("trigger"));
        QTest::mouseClick(byAnnotation, Qt::LeftButton);
        QVERIFY(byAnnotation->isChecked());
        auto *offset = child<QDoubleSpinBox>(dialog, "offsetSpin");
        QVERIFY(offset->isReadOnly());
        QVERIFY(std::abs(offset->value() - kOffsetS) < 1e-3);
        QVERIFY(std::abs(dialog.alignmentPlot()->offset() - kOffsetS) < 1e-3);
        QVERIFY2(child<QLabel>(dialog, "annotationInfoLabel")->text().contains(QStringLiteral("2.500")),
                 qPrintable(child<QLabel>(dialog, "annotationInfoLabel")->text()));
        QVERIFY(capture(&dialog, QStringLiteral("dialog-annotation")).isEmpty());

        offset->setFocus();
        QTest::keyClick(offset, Qt::Key_Return);
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        const auto stored = f.store->emgAttachment(f.run.id);
        QVERIFY(stored);
        QCOMPARE(stored->first.channel, QStringLiteral("EMG L"));
        QCOMPARE(stored->first.alignment, QStringLiteral("annotation:trigger"));
        QVERIFY(std::abs(stored->first.offsetS - kOffsetS) < 1e-3);
        QCOMPARE(stored->second.kind, TrialFileKind::Edf);
    }

    void alignedDialogFollowsThePaletteAtBothSizes_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<bool>("dark");
        for (const QSize size : {QSize(1024, 640), QSize(1600, 1000)})
            for (const bool dark : {false, true})
                QTest::addRow("%s-%dx%d", dark ? "dark" : "light", size.width(), size.height())
                    << size << dark;
    }

    void alignedDialogFollowsThePaletteAtBothSizes()
    {
        QFETCH(QSize, size);
        QFETCH(bool, dark);
        Fixture f;
        QString error;
        QVERIFY2(f.setUp(&error), qPrintable(error));
        ui::EmgAttachDialog dialog(*f.store, f.run, f.suitPath, QStringLiteral("Operator A"));
        const QColor base = dark ? QColor(30, 30, 34) : dialog.palette().color(QPalette::Base);
        if (dark) {
            QPalette palette;
            palette.setColor(QPalette::Base, base);
            palette.setColor(QPalette::Window, QColor(40, 40, 44));
            palette.setColor(QPalette::WindowText, QColor(230, 230, 230));
            palette.setColor(QPalette::Text, QColor(230, 230, 230));
            dialog.setPalette(palette);
        }
        dialog.resize(size);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.setExternalPath(f.csvPath);
        QTRY_VERIFY(!dialog.isReading());
        child<QDoubleSpinBox>(dialog, "offsetSpin")->setValue(kOffsetS);
        QVERIFY(capture(&dialog, QStringLiteral("aligned-%1%2x%3")
                                     .arg(dark ? QStringLiteral("dark-") : QString())
                                     .arg(size.width())
                                     .arg(size.height()))
                    .isEmpty());
        // Most of the plot's middle is background, and that background is the palette's base.
        const QImage image = dialog.alignmentPlot()->grab().toImage();
        int onBase = 0, all = 0;
        for (int y = image.height() / 4; y < image.height() * 3 / 4; y += 3)
            for (int x = image.width() / 4; x < image.width() * 3 / 4; x += 3, ++all)
                onBase += QColor(image.pixel(x, y)) == base;
        QVERIFY2(onBase > all / 2, qPrintable(QStringLiteral("%1 of %2 on the base").arg(onBase).arg(all)));
    }

    void wheelZoomsTheTimeAxisOnly()
    {
        ui::EmgAlignmentPlot plot;
        Channel strain;
        strain.sampleRateHz = 100;
        strain.samples.assign(2000, 5.0);
        plot.setStrain(&strain);
        plot.setLifts(kLifts);
        plot.resize(800, 300);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QwtPlot *p = plot.plot();
        const QwtInterval time = p->axisInterval(QwtAxis::XBottom);
        const QwtInterval value = p->axisInterval(QwtAxis::YLeft);
        const QwtInterval emg = p->axisInterval(QwtAxis::YRight);
        const QPointF centre = QRectF(p->canvas()->rect()).center();
        QWheelEvent wheel(centre, p->canvas()->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(p->canvas(), &wheel);
        QVERIFY(p->axisInterval(QwtAxis::XBottom).width() < time.width());
        QCOMPARE(p->axisInterval(QwtAxis::YLeft).minValue(), value.minValue());
        QCOMPARE(p->axisInterval(QwtAxis::YLeft).maxValue(), value.maxValue());
        QCOMPARE(p->axisInterval(QwtAxis::YRight), emg);
    }

    void displayEnvelopeFollowsTheBursts()
    {
        Channel c;
        c.sampleRateHz = 1000;
        c.startOffsetS = 1.0;
        for (int i = 0; i < 20000; ++i)
            c.samples.push_back(emgAt(i / 1000.0));
        const ui::DisplayTrace trace = ui::displayEnvelope(c);
        QCOMPARE(trace.timesS.size(), std::size_t(4000)); // 200 per second
        QCOMPARE(trace.timesS.front(), 1.0);
        const auto at = [&trace](double t) { return trace.values[std::size_t((t - 1.0) * 200.0)]; };
        QVERIFY(at(1.0 + 1.5) > 10 * at(1.0 + 4.0)); // inside the first burst vs between bursts
        // Raw: each 5-sample stretch's extremes, so a burst keeps its full height.
        const ui::DisplayTrace raw = ui::displayRaw(c);
        QCOMPARE(raw.timesS.size(), std::size_t(8000));
        QVERIFY(std::is_sorted(raw.timesS.begin(), raw.timesS.end()));
        QVERIFY(*std::max_element(raw.values.begin(), raw.values.end()) > 1.0);
    }
};

QTEST_MAIN(TestEmgAttachDialog)
#include "tst_emgattachdialog.moc"
