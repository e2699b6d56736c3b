// EdfReader decodes a 16-bit EDF's samples from the mapped data records itself
// (EDFlib reads them a byte at a time); the values must be EDFlib's to the bit,
// clamping of digital values outside [dmin, dmax] and inverted ranges included.
// Several readers at once on as many threads (a batch `sare emg summary`), of
// different files and of one file, give the same values as one.

#include "core/storage/EdfReader.h"
#include "core/storage/ImportError.h"
#include "tests/storage/EdfBytes.h"

#include <QTemporaryDir>
#include <QTest>

#include <cstdint>
#include <cstring>
#include <edflib.h>
#include <memory>
#include <thread>

using sare::storage::EdfReader;
using sare::storage::Recording;
using sare::test::EdfSignalBytes;

namespace {

std::vector<qint16> randomDigital(std::size_t n, std::uint64_t seed)
{
    std::vector<qint16> out(n);
    for (auto &v : out) {
        seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
        v = qint16(std::uint16_t(seed >> 48)); // the whole int16 range, beyond any dmin..dmax
    }
    return out;
}

// Every ordinary signal as EDFlib's edfread_physical_samples gives it.
std::vector<std::vector<double>> edflibSamples(const QString &path)
{
    auto header = std::make_unique<edf_hdr_struct>();
    if (edfopen_file_readonly(QFile::encodeName(path).constData(), header.get(),
                              EDFLIB_READ_ALL_ANNOTATIONS) < 0)
        qFatal("EDFlib cannot open %s: %d", qPrintable(path), header->filetype);
    std::vector<std::vector<double>> out;
    for (int s = 0; s < header->edfsignals; ++s) {
        std::vector<double> v(std::size_t(header->signalparam[s].smp_in_file));
        if (edfread_physical_samples(header->handle, s, int(v.size()), v.data()) != int(v.size()))
            qFatal("EDFlib cannot read signal %d", s);
        out.push_back(std::move(v));
    }
    edfclose_file(header->handle);
    return out;
}

bool sameBits(const std::vector<double> &a, const std::vector<double> &b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace

class TestEdfDirectSamples : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    QString write(const QString &name, const std::vector<EdfSignalBytes> &signalList, int records, bool plus)
    {
        const QString path = m_dir.filePath(name);
        if (!sare::test::writeBytes(path, sare::test::edfBytes(signalList, records, plus)))
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

    void compareWithEdflib(const QString &path, int expectedSignals)
    {
        const Recording r = EdfReader().read(path);
        const auto reference = edflibSamples(path);
        QCOMPARE(int(r.channels.size()), expectedSignals);
        QCOMPARE(reference.size(), r.channels.size());
        for (std::size_t s = 0; s < reference.size(); ++s)
            QVERIFY2(sameBits(r.channels[s].samples, reference[s]), qPrintable(r.channels[s].name));
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void testValuesAreEdflibsToTheBit_data()
    {
        QTest::addColumn<bool>("edfPlus");
        QTest::newRow("EDF") << false;
        QTest::newRow("EDF+C, annotations between the signals") << true;
    }

    void testValuesAreEdflibsToTheBit()
    {
        QFETCH(bool, edfPlus);
        constexpr int records = 7;
        std::vector<EdfSignalBytes> signalList{
            {"EMG 1", "mV", "-3.3", "7.1", -1000, 1000, 50, randomDigital(records * 50, 1)},       // clamps
            {"EMG 2", "uV", "12345.6", "-0.7", -32768, 32767, 30, randomDigital(records * 30, 2)}, // inverted
            {"Odd", "", "0.1", "0.30000001", -7, 9, 3, randomDigital(records * 3, 3)}};
        if (edfPlus)
            signalList.insert(signalList.begin() + 1, {"", "", "-1", "1", -32768, 32767, 16, {}, true});
        const QString path = write(edfPlus ? "plus.edf" : "plain.edf", signalList, records, edfPlus);
        compareWithEdflib(path, 3);
    }

    void testRealEdfPlusFile()
    {
        compareWithEdflib(QStringLiteral(SARE_TEST_DATA_DIR "/edf/test_subsecond.edf"), 1);
    }

    void testConcurrentReadersGiveTheSameValues()
    {
        constexpr int records = 20;
        std::vector<QString> paths;
        for (int k = 0; k < 8; ++k) {
            std::vector<EdfSignalBytes> signalList{
                {"EMG 1", "mV", "-2", "2", -32768, 32767, 500, randomDigital(records * 500, 10 + k)},
                {"EMG 2", "mV", "-2", "2", -32768, 32767, 500, randomDigital(records * 500, 20 + k)}};
            const bool plus = k % 2 == 1; // EDF+ and EDF in turn
            if (plus)
                signalList.push_back({"", "", "-1", "1", -32768, 32767, 16, {}, true});
            paths.push_back(write(QStringLiteral("c%1.edf").arg(k), signalList, records, plus));
        }
        // One file on several threads at once too: EDFlib refuses to open a file it has open.
        for (int k = 0; k < 4; ++k)
            paths.push_back(paths.front());
        std::vector<std::vector<std::vector<double>>> reference;
        for (const QString &p : paths)
            reference.push_back(edflibSamples(p));
        for (int round = 0; round < 5; ++round) {
            std::vector<Recording> got(paths.size());
            std::vector<QString> errors(paths.size());
            {
                std::vector<std::jthread> readers;
                for (std::size_t k = 0; k < paths.size(); ++k)
                    readers.emplace_back([&, k] {
                        try {
                            got[k] = EdfReader().read(paths[k]);
                        } catch (const std::exception &e) {
                            errors[k] = QString::fromUtf8(e.what());
                        }
                    });
            }
            for (std::size_t k = 0; k < paths.size(); ++k) {
                QVERIFY2(errors[k].isEmpty(), qPrintable(errors[k]));
                QCOMPARE(got[k].channels.size(), std::size_t(2));
                for (std::size_t s = 0; s < 2; ++s)
                    QVERIFY(sameBits(got[k].channels[s].samples, reference[k][s]));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestEdfDirectSamples)
#include "tst_edfdirectsamples.moc"
