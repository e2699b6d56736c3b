#include "core/storage/LabChartTextReader.h"

#include "core/storage/ImportError.h"
#include "core/storage/LabChartHeader.h"
#include "core/storage/MappedReadWindow.h"
#include "core/storage/SampleMemory.h"
#include "core/storage/TextFields.h"
#include "core/storage/TextFile.h"

#include <cmath>

namespace sare::storage {

using namespace text;

namespace {

constexpr std::size_t kRowsBeforeReserve = 4096;

class LabChartParser {
public:
    LabChartParser(std::string_view text, const QString &file, const ImportOptions &options,
                   bool mapped = false)
        : m_text(text), m_file(file), m_progress(options.progress, qint64(text.size()), file),
          m_window(text, mapped), m_maxSamples(options.maxSamples)
    {
    }

    Recording run()
    {
        m_rec.sourcePath = m_file;
        m_rec.format = QStringLiteral("labchart");
        m_text = withoutByteOrderMark(m_text); // editors and some exports prepend one
        LineCursor lines(m_text);
        std::string_view line, key, values;
        bool lastWasData = false;
        while (lines.next(line)) {
            m_progress.update(qint64(lines.offset()));
            m_window.reached(m_text.data() + lines.offset());
            if (line.empty())
                continue;
            m_line = lines.lineNumber();
            if (isLabChartHeaderLine(line, key, values)) {
                if (lastWasData)
                    m_pending = LabChartHeader();
                m_pending.addLine(key, values, m_line, m_file);
                lastWasData = false;
                continue;
            }
            if (!m_pending.isEmpty()) {
                startBlock();
                m_pending = LabChartHeader();
            }
            if (m_channels == 0)
                throw ImportError::atLine(m_file, m_line, {},
                                          QStringLiteral("data row before any LabChart header "
                                                         "(Interval=, ChannelTitle=)"));
            m_offset = lines.offset();
            parseRow(line);
            lastWasData = true;
            if (m_rec.channels.front().samples.size() > m_sampleLimitRows)
                throw ImportError::atLine(m_file, m_line, {},
                                          QStringLiteral("more than %1 samples (%2 channels x %3 rows), the "
                                                         "import limit; a larger recording must be split")
                                              .arg(m_maxSamples)
                                              .arg(m_channels)
                                              .arg(m_rec.channels.front().samples.size()));
        }
        if (m_channels == 0)
            throw ImportError::inFile(m_file, m_pending.isEmpty()
                                                  ? QStringLiteral("no LabChart header and no data")
                                                  : QStringLiteral("LabChart header but no data rows"));
        if (m_rec.channels.front().samples.empty())
            throw ImportError::inFile(m_file, QStringLiteral("LabChart header but no data rows"));
        m_progress.finish();
        return std::move(m_rec);
    }

private:
    void startBlock()
    {
        m_pending.finish(m_file);
        if (m_channels == 0) {
            m_first = m_pending;
            m_channels = std::size_t(m_first.titles.size());
            m_sampleLimitRows =
                std::size_t(std::max<qint64>(0, m_maxSamples)) / std::max<std::size_t>(1, m_channels);
            m_rec.start = m_first.recordedAt;
            for (std::size_t c = 0; c < m_channels; ++c) {
                Channel ch;
                ch.name = m_first.titles[qsizetype(c)];
                ch.unit = m_first.units[qsizetype(c)];
                ch.sampleRateHz = 1.0 / m_first.intervalS;
                ch.physicalMin = m_first.bottomValues[c];
                ch.physicalMax = m_first.topValues[c];
                m_rec.channels.push_back(std::move(ch));
            }
        } else {
            checkMatchesFirstBlock();
        }
        m_current = m_pending;
        m_hasTimeKnown = false;
        m_rowsInBlock = 0;
        m_rec.blocks.push_back(
            {0.0, m_rec.channels.front().samples.size(), m_pending.recordedAt, m_pending.firstLine});
    }

    void checkMatchesFirstBlock() const
    {
        const double a = m_first.intervalS, b = m_pending.intervalS;
        if (std::abs(a - b) > 1e-9 * a)
            throw ImportError::atLine(
                m_file, m_pending.intervalLine, QStringLiteral("Interval"),
                QStringLiteral("block %1 samples every %2 s (%3 Hz) but block 1 every %4 s "
                               "(%5 Hz); blocks are joined into continuous channels and "
                               "must share one rate")
                    .arg(m_rec.blocks.size() + 1)
                    .arg(b)
                    .arg(1.0 / b)
                    .arg(a)
                    .arg(1.0 / a));
        if (m_pending.titles != m_first.titles)
            throw ImportError::atLine(m_file, m_pending.channelTitleLine, QStringLiteral("ChannelTitle"),
                                      QStringLiteral("block %1 has channels '%2' but block 1 has '%3'")
                                          .arg(m_rec.blocks.size() + 1)
                                          .arg(m_pending.titles.join(QStringLiteral("', '")),
                                               m_first.titles.join(QStringLiteral("', '"))));
        for (std::size_t c = 0; c < m_channels; ++c) {
            if (m_pending.units[qsizetype(c)] != m_first.units[qsizetype(c)])
                throw ImportError::atLine(
                    m_file, m_pending.unitNameLine ? m_pending.unitNameLine : m_pending.firstLine,
                    m_first.titles[qsizetype(c)],
                    QStringLiteral("unit '%1' in block %2 differs from '%3' in block 1")
                        .arg(m_pending.units[qsizetype(c)])
                        .arg(m_rec.blocks.size() + 1)
                        .arg(m_first.units[qsizetype(c)]));
        }
    }

    // The first row of a block decides whether there is a time column: LabChart
    // writes one whenever TimeFormat= is present.
    void decideTimeColumn(std::string_view line)
    {
        std::size_t fields = 0;
        FieldCursor f(line, '\t');
        std::string_view field;
        while (f.next(field) && !(field.size() > 0 && field.front() == '#'))
            ++fields;
        m_hasTime = !m_current.timeFormat.isEmpty() || fields != m_channels;
        m_hasTimeKnown = true;
    }

    [[noreturn]] void failColumns(std::size_t found) const
    {
        const std::size_t expected = m_channels + (m_hasTime ? 1 : 0);
        throw ImportError::atLine(
            m_file, m_line, {},
            QStringLiteral("row has %1 columns but the block header (line %2) has %3 (%4%5 "
                           "channels)")
                .arg(found)
                .arg(m_current.channelTitleLine)
                .arg(expected)
                .arg(m_hasTime ? QStringLiteral("time + ") : QString())
                .arg(m_channels));
    }

    void parseRow(std::string_view line)
    {
        if (!m_hasTimeKnown)
            decideTimeColumn(line);
        FieldCursor f(line, '\t');
        std::string_view field;
        std::size_t found = 0;
        double timeS = 0.0;
        if (m_hasTime) {
            ++found;
            if (!f.nextPlainNumber(timeS)) {
                f.next(field);
                if (parseNumber(field, timeS) != FieldValue::Number)
                    throw ImportError::atLine(
                        m_file, m_line, QStringLiteral("time"),
                        QStringLiteral("%1 is not a number").arg(quoteForMessage(field)));
            }
            if (f.atEnd())
                failColumns(found);
            if (!f.rest().empty() && f.rest().front() == '#') { // a comment without samples
                f.next(field);
                addComments(
                    std::string_view(field.data(), std::size_t(line.data() + line.size() - field.data())),
                    commentTime(timeS));
                return;
            }
            checkTime(timeS);
        }
        const std::size_t row = m_rec.channels.front().samples.size();
        if (m_rowsInBlock == 0)
            m_rec.blocks.back().startS = sampleTime(row);
        for (std::size_t c = 0; c < m_channels; ++c) {
            Channel &ch = m_rec.channels[c];
            double v = 0.0;
            if (f.nextPlainNumber(v)) { // the common case, in one pass over the bytes
                ++found;
                ch.samples.push_back(v);
                continue;
            }
            if (!f.next(field) || (!field.empty() && field.front() == '#'))
                failColumns(found);
            ++found;
            const FieldValue kind = parseNumber(field, v);
            if (kind == FieldValue::Number) {
                ch.samples.push_back(v);
            } else if (kind == FieldValue::Missing || trimmed(field) == "*") {
                ch.samples.push_back(std::nan(""));
                ++ch.gapSamples;
            } else {
                throw ImportError::atLine(m_file, m_line, ch.name,
                                          QStringLiteral("%1 is not a number").arg(quoteForMessage(field)));
            }
        }
        while (f.next(field)) {
            if (!field.empty() && field.front() == '#') {
                addComments(
                    std::string_view(field.data(), std::size_t(line.data() + line.size() - field.data())),
                    sampleTime(row));
                break;
            }
            if (!trimmed(field).empty())
                failColumns(found + 1);
        }
        ++m_rowsInBlock;
        if (row + 1 == kRowsBeforeReserve)
            reserveForRest(row + 1);
    }

    void checkTime(double timeS)
    {
        const double interval = m_first.intervalS;
        if (m_rowsInBlock == 0) {
            m_blockFirstTime = timeS;
            if (m_rec.blocks.size() == 1 && m_first.timeFormat == QLatin1String("StartOfBlock")) {
                for (Channel &ch : m_rec.channels)
                    ch.startOffsetS = timeS;
            }
            m_prevTime = timeS;
            return;
        }
        const double expected = m_blockFirstTime + double(m_rowsInBlock) * interval;
        // LabChart prints times with about 7 significant digits and drops trailing zeros.
        const double tolerance = 0.5 * interval + 1e-6 * std::abs(timeS);
        if (std::abs(timeS - expected) > tolerance) {
            if (timeS < m_prevTime) { // time restarts: a new block under the same header
                m_rec.blocks.push_back({0.0, m_rec.channels.front().samples.size(), QDateTime(), m_line});
                m_rowsInBlock = 0;
                checkTime(timeS);
                return;
            }
            throw ImportError::atLine(
                m_file, m_line, QStringLiteral("time"),
                QStringLiteral("%1 s where %2 s was expected from Interval= %3 s (line %4): "
                               "rows are missing or out of order")
                    .arg(timeS)
                    .arg(expected)
                    .arg(interval)
                    .arg(m_current.intervalLine));
        }
        m_prevTime = timeS;
    }

    double sampleTime(std::size_t row) const
    {
        return m_rec.channels.front().startOffsetS + double(row) * m_first.intervalS;
    }
    // A comment on a row of its own: its time relative to the next sample.
    double commentTime(double rowTimeS) const
    {
        const double next = sampleTime(m_rec.channels.front().samples.size());
        if (m_rowsInBlock == 0)
            return next;
        return next + rowTimeS - (m_blockFirstTime + double(m_rowsInBlock) * m_first.intervalS);
    }

    // "#* INSPI #* Para" -> two events; "#3 text" -> an event on channel 3.
    void addComments(std::string_view text, double timeS)
    {
        std::size_t pos = 0;
        while (pos < text.size()) {
            std::size_t markEnd = pos + 1;
            QString channel;
            if (markEnd < text.size() && text[markEnd] == '*') {
                ++markEnd;
            } else {
                std::size_t digitsEnd = markEnd;
                while (digitsEnd < text.size() && std::isdigit(static_cast<unsigned char>(text[digitsEnd])))
                    ++digitsEnd;
                const int number = QByteArray(text.data() + markEnd, qsizetype(digitsEnd - markEnd)).toInt();
                if (number >= 1 && std::size_t(number) <= m_channels)
                    channel = m_rec.channels[std::size_t(number - 1)].name;
                markEnd = digitsEnd;
            }
            std::size_t next = markEnd;
            while ((next = text.find('#', next)) != std::string_view::npos) {
                const bool afterSpace = text[next - 1] == ' ' || text[next - 1] == '\t';
                const bool marker =
                    next + 1 < text.size() &&
                    (text[next + 1] == '*' || std::isdigit(static_cast<unsigned char>(text[next + 1])));
                if (afterSpace && marker)
                    break;
                ++next;
            }
            const std::size_t end = next == std::string_view::npos ? text.size() : next;
            const QString comment = decodeText(trimmed(text.substr(markEnd, end - markEnd)));
            if (!comment.isEmpty())
                m_rec.events.push_back({timeS, 0.0, comment, channel});
            pos = end;
        }
    }

    // Memory stays proportional to the samples: once the typical row length is
    // known, reserve for the whole file instead of letting vectors double.
    void reserveForRest(std::size_t rowsSoFar)
    {
        const double bytesPerRow = double(m_offset) / double(rowsSoFar);
        const auto rows =
            std::min(std::size_t(double(m_text.size()) / bytesPerRow * 1.02) + 16, m_sampleLimitRows + 1);
        for (Channel &ch : m_rec.channels)
            reserveSamples(ch.samples, rows);
    }

    std::string_view m_text;
    QString m_file;
    ProgressReporter m_progress;
    MappedReadWindow m_window;
    Recording m_rec;
    LabChartHeader m_pending, m_first, m_current;
    std::size_t m_offset = 0; // bytes consumed up to the current row
    std::size_t m_channels = 0;
    qint64 m_maxSamples;
    std::size_t m_sampleLimitRows = 0; // rows per channel within ImportOptions::maxSamples
    qint64 m_line = 0;
    qint64 m_rowsInBlock = 0;
    bool m_hasTime = true;
    bool m_hasTimeKnown = false;
    double m_blockFirstTime = 0.0;
    double m_prevTime = 0.0;
};

} // namespace

LabChartTextReader::LabChartTextReader(ImportOptions options) : m_options(std::move(options)) {}

Recording LabChartTextReader::read(const QString &path) const
{
    return reportingOutOfMemory(TextFile::displayName(path),
                                [&] { return parse(TextFile(path, m_options)); });
}

Recording LabChartTextReader::parse(const TextFile &file) const
{
    return reportingOutOfMemory(file.name(), [&] {
        return LabChartParser(file.bytes(), file.name(), m_options, file.isMapped()).run();
    });
}

Recording LabChartTextReader::parse(std::string_view text, const QString &sourceName) const
{
    return reportingOutOfMemory(sourceName,
                                [&] { return LabChartParser(text, sourceName, m_options).run(); });
}

bool LabChartTextReader::looksLikeLabChart(std::string_view head)
{
    LineCursor lines(withoutByteOrderMark(head));
    std::string_view line, key, values;
    int checked = 0;
    while (lines.next(line) && checked++ < 64) {
        if (isLabChartHeaderLine(line, key, values) && (key == "Interval" || key == "ChannelTitle"))
            return true;
    }
    return false;
}

} // namespace sare::storage
