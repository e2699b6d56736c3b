// MappedReadWindow on a real mapped file: walking it front to back leaves only
// a window of it in the process (the mapping's Rss in /proc/self/smaps), every
// byte still reads as the file holds it, a small file is kept whole, and memory
// that is not a file mapping is never touched.

#include "core/storage/MappedReadWindow.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cstdint>
#include <string_view>

using sare::storage::MappedReadWindow;

namespace {

constexpr qint64 kFileBytes = qint64(40) << 20;

// Resident kB of the mapping that starts at `begin`, from /proc/self/smaps; -1 when not found.
qint64 residentKb(const void *begin)
{
    QFile smaps(QStringLiteral("/proc/self/smaps"));
    if (!smaps.open(QIODevice::ReadOnly | QIODevice::Text))
        return -1;
    const auto address = reinterpret_cast<std::uintptr_t>(begin);
    bool inside = false;
    // Read whole: a /proc file has size 0, so QFile::atEnd() would end at once.
    for (const QByteArray &line : smaps.readAll().split('\n')) {
        const int dash = line.indexOf('-');
        const int space = line.indexOf(' ');
        if (dash > 0 && space > dash && line.at(space - 1) != ':') { // "start-end perms ...": a mapping
            bool ok = false;
            inside = line.left(dash).toULongLong(&ok, 16) == address && ok;
        } else if (inside && line.startsWith("Rss:")) {
            return line.mid(4).trimmed().split(' ').front().toLongLong();
        }
    }
    return -1;
}

// The test file mapped read-only from its start; nullptr when it cannot be.
const uchar *mapWhole(QFile &f)
{
    return f.open(QIODevice::ReadOnly) ? f.map(0, kFileBytes) : nullptr;
}

std::uint64_t checksum(std::string_view bytes)
{
    std::uint64_t h = 1469598103934665603ULL;
    for (std::size_t i = 0; i < bytes.size(); i += 511)
        h = (h ^ std::uint8_t(bytes[i])) * 1099511628211ULL;
    return h;
}

} // namespace

class TestMappedReadWindow : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_path;
    QByteArray m_content;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("big.txt"));
        m_content.resize(kFileBytes);
        for (qint64 i = 0; i < kFileBytes; ++i)
            m_content[i] = char('a' + (i * 7 + i / 4099) % 26);
        QFile f(m_path);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write(m_content) == kFileBytes);
    }

    void testWalkingAFileKeepsOnlyAWindowResident()
    {
        QFile f(m_path);
        const uchar *mapped = mapWhole(f);
        QVERIFY(mapped);
        const std::string_view bytes(reinterpret_cast<const char *>(mapped), std::size_t(kFileBytes));
        MappedReadWindow window(bytes, true, 0); // no file is small enough to keep whole
        std::uint64_t h = 1469598103934665603ULL;
        for (std::size_t i = 0; i < bytes.size(); i += 511) { // read as a parser does, front to back
            window.reached(bytes.data() + i);
            h = (h ^ std::uint8_t(bytes[i])) * 1099511628211ULL;
        }
        QCOMPARE(h, checksum(std::string_view(m_content.constData(), std::size_t(m_content.size()))));
        const qint64 resident = residentKb(mapped);
        QVERIFY2(resident >= 0, "mapping not found in /proc/self/smaps");
        // Ahead 16 MiB and behind 1 MiB at most, of 40 MiB.
        QVERIFY2(resident <= 18 * 1024, qPrintable(QString::number(resident)));
        // Dropped pages read back as the file holds them.
        QCOMPARE(checksum(bytes),
                 checksum(std::string_view(m_content.constData(), std::size_t(m_content.size()))));
    }

    void testASmallFileIsKeptWhole()
    {
        QFile f(m_path);
        const uchar *mapped = mapWhole(f);
        QVERIFY(mapped);
        const std::string_view bytes(reinterpret_cast<const char *>(mapped), std::size_t(kFileBytes));
        MappedReadWindow window(bytes, true); // 40 MiB is under the 64 MiB default
        for (std::size_t i = 0; i < bytes.size(); i += 4096)
            window.reached(bytes.data() + i);
        QVERIFY(residentKb(mapped) >= 39 * 1024);
    }

    void testMemoryThatIsNotAMappingIsLeftAlone()
    {
        QByteArray copy = m_content; // heap memory: dropping its pages would zero them
        copy.detach();
        const std::string_view bytes(copy.constData(), std::size_t(copy.size()));
        MappedReadWindow window(bytes, false, 0);
        for (std::size_t i = 0; i < bytes.size(); i += 4096)
            window.reached(bytes.data() + i);
        QCOMPARE(copy, m_content);
    }
};

QTEST_GUILESS_MAIN(TestMappedReadWindow)
#include "tst_mappedreadwindow.moc"
