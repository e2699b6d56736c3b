// Which channels the EMG pipeline runs on: by label in the suit's own
// recordings, every channel when no label names EMG, and every channel that
// cannot take the filters skipped with a reason instead of failing the file.

#include "core/emg/EmgChannelSelection.h"

#include <QTest>

using namespace sare::emg;

namespace {

// The channels `sare simulate` records (core/storage suitRecordingChannels).
std::vector<EmgChannelCandidate> suitRecording()
{
    std::vector<EmgChannelCandidate> c;
    for (const char *name : {"SKS pressure", "Strain", "Curvature", "Lumbar flexion", "Controller state"})
        c.push_back({QString::fromLatin1(name), 500.0, 5000, 0});
    for (const char *name : {"Actuator stroke", "Thrust", "Line pressure"})
        c.push_back({QString::fromLatin1(name), 200.0, 2000, 0});
    c.push_back({QStringLiteral("EMG 1"), 10000.0, 100000, 0});
    return c;
}

QStringList names(const std::vector<EmgChannelCandidate> &c, const std::vector<std::size_t> &indices)
{
    QStringList out;
    for (std::size_t i : indices)
        out << c[i].name;
    return out;
}

} // namespace

class TestEmgChannelSelection : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testLabelsNameEmg()
    {
        for (const char *yes : {"EMG", "EMG 1", "emg left", "sEMG", "LES EMG (mV)", "EMG_2", "L-EMG"})
            QVERIFY2(isEmgLabel(QString::fromLatin1(yes)), yes);
        for (const char *no : {"SKS pressure", "Strain", "gemgem", "femg", "Thrust", ""})
            QVERIFY2(!isEmgLabel(QString::fromLatin1(no)), no);
    }

    void testSuitRecordingPicksEmgByLabel()
    {
        const auto c = suitRecording();
        const EmgChannelSelection s = selectEmgChannels(c, EmgPipelineSettings{}, std::nullopt, std::nullopt);
        QCOMPARE(names(c, s.selected), QStringList{QStringLiteral("EMG 1")});
        QCOMPARE(s.skipped.size(), std::size_t(8));
        QCOMPARE(s.skipped[0].name, QStringLiteral("SKS pressure"));
        QVERIFY2(s.skipped[0].reason.startsWith(QStringLiteral("not EMG")), qPrintable(s.skipped[0].reason));
    }

    void testRequestedChannelTooSlowIsSkippedWithTheRate()
    {
        const auto c = suitRecording();
        const EmgChannelSelection s =
            selectEmgChannels(c, EmgPipelineSettings{}, std::vector<std::size_t>{0, 8}, std::nullopt);
        QCOMPARE(names(c, s.selected), QStringList{QStringLiteral("EMG 1")});
        QCOMPARE(s.skipped.size(), std::size_t(1));
        QCOMPARE(s.skipped[0].index, std::size_t(0));
        // 400 Hz is above the 250 Hz Nyquist frequency of a 500 Hz channel.
        QVERIFY2(s.skipped[0].reason.contains(QStringLiteral("500 Hz")), qPrintable(s.skipped[0].reason));
        QVERIFY2(s.skipped[0].reason.contains(QStringLiteral("band-pass")), qPrintable(s.skipped[0].reason));
    }

    void testAChannelRequestedTwiceIsAnalysedOnce()
    {
        // `sare emg summary --channel 9 --channel "EMG 1"`: the analysis
        // overwrites a channel's samples, so it must not see the channel twice.
        const auto c = suitRecording();
        const EmgChannelSelection s =
            selectEmgChannels(c, EmgPipelineSettings{}, std::vector<std::size_t>{8, 0, 8}, std::nullopt);
        QCOMPARE(s.selected, (std::vector<std::size_t>{8}));
        QCOMPARE(s.skipped.size(), std::size_t(1));
    }

    void testWithoutEmgLabelsEveryChannelButStrainIsACandidate()
    {
        const std::vector<EmgChannelCandidate> c{
            {QStringLiteral("ch1"), 2000.0, 4000, 0},    {QStringLiteral("ch2"), 2000.0, 4000, 0},
            {QStringLiteral("strain"), 2000.0, 4000, 0}, {QStringLiteral("short"), 2000.0, 10, 0},
            {QStringLiteral("gappy"), 2000.0, 4000, 3},  {QStringLiteral("slow"), 100.0, 400, 0}};
        const EmgChannelSelection s = selectEmgChannels(c, EmgPipelineSettings{}, std::nullopt, 2);
        QCOMPARE(names(c, s.selected), (QStringList{QStringLiteral("ch1"), QStringLiteral("ch2")}));
        QCOMPARE(s.skipped.size(), std::size_t(3));
        QVERIFY2(s.skipped[0].reason.contains(QStringLiteral("10 samples; the filters need at least 28")),
                 qPrintable(s.skipped[0].reason));
        QVERIFY2(s.skipped[1].reason.contains(QStringLiteral("3 empty or NaN samples")),
                 qPrintable(s.skipped[1].reason));
        QVERIFY2(s.skipped[2].reason.contains(QStringLiteral("100 Hz")), qPrintable(s.skipped[2].reason));
    }

    void testNothingFitsLeavesNoSelectionAndEveryReason()
    {
        // The shared LabChart export: every channel at 100 Hz, one labelled EMG.
        const std::vector<EmgChannelCandidate> c{{QStringLiteral("Force"), 100.0, 36000, 0},
                                                 {QStringLiteral("EMG"), 100.0, 36000, 0}};
        const EmgChannelSelection s = selectEmgChannels(c, EmgPipelineSettings{}, std::nullopt, std::nullopt);
        QVERIFY(s.selected.empty());
        QCOMPARE(s.skipped.size(), std::size_t(2));
        QVERIFY(s.skipped[0].reason.startsWith(QStringLiteral("not EMG")));
        QVERIFY(s.skipped[1].reason.contains(QStringLiteral("100 Hz")));
        // A band that fits 100 Hz takes the EMG channel.
        EmgPipelineSettings low;
        low.bandPassLowHz = 10.0;
        low.bandPassHighHz = 40.0;
        low.envelopeLowPassHz = 2.0;
        const EmgChannelSelection fits = selectEmgChannels(c, low, std::nullopt, std::nullopt);
        QCOMPARE(names(c, fits.selected), QStringList{QStringLiteral("EMG")});
    }
};

QTEST_APPLESS_MAIN(TestEmgChannelSelection)
#include "tst_emgchannelselection.moc"
