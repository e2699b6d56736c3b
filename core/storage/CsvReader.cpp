#include "core/storage/CsvReader.h"

#include "core/storage/ImportError.h"
#include "core/storage/MappedReadWindow.h"
#include "core/storage/SampleMemory.h"
#include "core/storage/TextFields.h"
#include "core/storage/TextFile.h"
#include "core/storage/UniformTimeGrid.h"

#include <QRegularExpression>
#include <cmath>

namespace sare::storage {

using namespace text;

namespace {

constexpr std::size_t kRowsBeforeReserve = 4096;
constexpr std::size_t kMaxFastColumns = 64; // wider rows take the general path
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

char detectDelimiter(std::string_view header)
{
    const auto count = [&](char c) { return std::count(header.begin(), header.end(), c); };
    const auto commas = count(','), semicolons = count(';'), tabs = count('\t');
    if (tabs > commas && tabs >= semicolons)
        return '\t';
    if (semicolons > commas)
        return ';';
    return ',';
}

struct Column {
    QString name;
    QString unit;
};

Column parseHeaderName(std::string_view field, int index)
{
    std::string_view f = trimmed(field);
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"')
        f = trimmed(f.substr(1, f.size() - 2));
    QString name = decodeText(f);
    QString unit;
    static const QRegularExpression withUnit(QStringLiteral("^(.*\\S)\\s*[\\(\\[]([^\\)\\]]*)[\\)\\]]$"));
    if (const auto m = withUnit.match(name); m.hasMatch()) {
        name = m.captured(1);
        unit = m.captured(2).trimmed();
    }
    if (name.isEmpty())
        name = QStringLiteral("Column %1").arg(index + 1);
    return {name, unit};
}

bool isTimeColumn(const Column &c)
{
    const QString n = c.name.toLower();
    return (n == QLatin1String("time") || n == QLatin1String("time_s")) &&
           (c.unit.isEmpty() || c.unit == QLatin1String("s"));
}

class CsvParser {
public:
    CsvParser(std::string_view text, const QString &file, const ImportOptions &options, bool mapped = false)
        : m_text(text), m_file(file), m_options(options),
          m_progress(options.progress, qint64(text.size()), file), m_window(text, mapped)
    {
    }

    Recording run()
    {
        m_text = withoutByteOrderMark(m_text);
        LineCursor lines(m_text);
        std::string_view line;
        while (lines.next(line) && trimmed(line).empty()) {
        }
        if (trimmed(line).empty())
            throw ImportError::inFile(m_file,
                                      QStringLiteral("no header row (the file holds only empty lines)"));
        m_headerLine = lines.lineNumber();
        checkHeaderIsText(line);
        if (isAllNumbers(line))
            readHeaderlessFirstRow(line);
        else
            readHeader(line);

        qint64 blankLine = 0;
        for (;;) {
            m_progress.update(qint64(lines.offset()));
            m_window.reached(m_text.data() + lines.offset());
            if (blankLine == 0 && parsePlainRow(lines)) {
                countRow(lines.lineNumber(), lines.offset());
                continue;
            }
            if (!lines.next(line))
                break;
            if (trimmed(line).empty()) {
                if (blankLine == 0)
                    blankLine = lines.lineNumber();
                continue;
            }
            if (blankLine != 0)
                throw ImportError::atLine(m_file, blankLine, {},
                                          QStringLiteral("empty line inside the data"));
            parseRow(line, lines.lineNumber());
            countRow(lines.lineNumber(), lines.offset());
        }
        if (m_rows == 0)
            throw ImportError::atLine(m_file, m_headerLine, {},
                                      QStringLiteral("header row but no data rows"));
        applyRate();
        m_progress.finish();
        m_rec.sourcePath = m_file;
        m_rec.format = QStringLiteral("csv");
        return std::move(m_rec);
    }

private:
    // A binary file or a single endless line (an all-zero file given with
    // --format csv) must not be decoded as a header of gigabytes.
    void checkHeaderIsText(std::string_view line) const
    {
        const std::string_view head = line.substr(0, kMaxHeaderBytes);
        if (head.find('\0') != std::string_view::npos)
            throw ImportError::atLine(m_file, m_headerLine, {},
                                      QStringLiteral("binary content (NUL bytes), not CSV text"));
        if (line.size() > kMaxHeaderBytes)
            throw ImportError::atLine(m_file, m_headerLine, {},
                                      QStringLiteral("first row is %1 bytes long without a line break; "
                                                     "not a CSV header row")
                                          .arg(line.size()));
    }

    bool isAllNumbers(std::string_view line) const
    {
        FieldCursor f(line, detectDelimiter(line));
        std::string_view field;
        double v = 0.0;
        while (f.next(field)) {
            if (parseNumber(field, v) != FieldValue::Number)
                return false;
        }
        return true;
    }

    // The first row holds numbers only: it is data, not a header (taking it
    // as one would silently lose a sample per channel). Without names or a
    // time column the rate must come from the caller.
    void readHeaderlessFirstRow(std::string_view line)
    {
        if (m_options.fsHz <= 0)
            throw ImportError::atLine(
                m_file, m_headerLine, {},
                QStringLiteral("no header row: the first row holds numbers only (%1); add a header "
                               "row naming the columns (time_s,EMG 1,...), or give the sample rate (--fs) "
                               "to read every column as a channel named Column 1, Column 2, ...")
                    .arg(quoteForMessage(line)));
        m_headerless = true;
        m_delimiter = detectDelimiter(line);
        FieldCursor f(line, m_delimiter);
        std::string_view field;
        while (f.next(field)) {
            Channel ch;
            ch.name = QStringLiteral("Column %1").arg(m_rec.channels.size() + 1);
            m_rec.channels.push_back(std::move(ch));
        }
        m_columns = m_rec.channels.size();
        for (Channel &ch : m_rec.channels)
            m_targets.push_back(&ch.samples);
        m_sampleLimitRows = std::size_t(std::max<qint64>(0, m_options.maxSamples)) / m_columns;
        parseRow(line, m_headerLine);
        countRow(m_headerLine, line.size());
    }

    void countRow(qint64 lineNumber, std::size_t consumed)
    {
        if (++m_rows > m_sampleLimitRows)
            throw ImportError::atLine(
                m_file, lineNumber, {},
                QStringLiteral("more than %1 samples (%2 columns x %3 rows), the import "
                               "limit; a larger recording must be split")
                    .arg(m_options.maxSamples)
                    .arg(m_columns)
                    .arg(m_rows));
        if (m_rows == kRowsBeforeReserve)
            reserveForRest(consumed);
    }

    void readHeader(std::string_view line)
    {
        m_delimiter = detectDelimiter(line);
        FieldCursor f(line, m_delimiter);
        std::string_view field;
        int index = 0;
        while (f.next(field)) {
            const Column c = parseHeaderName(field, index);
            if (isTimeColumn(c) && m_timeColumn < 0) {
                m_timeColumn = index;
            } else {
                Channel ch;
                ch.name = c.name;
                ch.unit = c.unit;
                m_rec.channels.push_back(std::move(ch));
            }
            ++index;
        }
        m_columns = std::size_t(index);
        m_sampleLimitRows = std::size_t(std::max<qint64>(0, m_options.maxSamples)) / m_columns;
        if (m_rec.channels.empty())
            throw ImportError::atLine(m_file, m_headerLine, {},
                                      QStringLiteral("header row names no channel besides the time column"));
        // Pointers are taken once the channel vector no longer grows; the
        // time column has none: its values go to m_grid.
        std::size_t c = 0;
        for (std::size_t col = 0; col < m_columns; ++col)
            m_targets.push_back(int(col) == m_timeColumn ? nullptr : &m_rec.channels[c++].samples);
    }

    // The common row, plain decimals with the delimiter between and LF or CRLF
    // after, parsed in one pass over its bytes: finding the line's end first
    // (memchr) was a second pass and a third of the import's time. Anything
    // else (a gap, NaN, quotes, spaces, a wrong column count) returns false
    // with nothing consumed, and the general path reads the line.
    bool parsePlainRow(LineCursor &lines)
    {
        if (m_columns > kMaxFastColumns)
            return false;
        const char *const begin = m_text.data() + lines.offset();
        const char *const end = m_text.data() + m_text.size();
        const char *p = begin;
        double values[kMaxFastColumns];
        for (std::size_t col = 0; col < m_columns; ++col) {
            const char *stop = parsePlainDecimal(p, end, values[col]);
            if (!stop)
                return false;
            if (col + 1 < m_columns) {
                if (stop == end || *stop != m_delimiter)
                    return false;
                p = stop + 1;
                continue;
            }
            if (stop != end && *stop == '\r')
                ++stop;
            if (stop != end && *stop != '\n')
                return false;
            p = stop == end ? end : stop + 1;
        }
        for (std::size_t col = 0; col < m_columns; ++col)
            store(col, values[col]);
        lines.skipLine(std::size_t(p - begin));
        return true;
    }

    void parseRow(std::string_view line, qint64 lineNumber)
    {
        FieldCursor f(line, m_delimiter);
        std::string_view field;
        std::size_t channel = 0;
        for (std::size_t col = 0; col < m_columns; ++col) {
            double v = 0.0;
            if (f.nextPlainNumber(v)) { // the common case, in one pass over the bytes
                store(col, v);
                if (int(col) != m_timeColumn)
                    ++channel;
                continue;
            }
            if (!f.next(field))
                throw ImportError::atLine(m_file, lineNumber, {},
                                          QStringLiteral("row has %1 columns but the %2 (line %3) has %4")
                                              .arg(col)
                                              .arg(firstRowName())
                                              .arg(m_headerLine)
                                              .arg(m_columns));
            const FieldValue kind = parseNumber(field, v);
            const bool isTime = int(col) == m_timeColumn;
            if (kind == FieldValue::NotNumber || (isTime && kind != FieldValue::Number))
                throw ImportError::atLine(m_file, lineNumber, columnName(col),
                                          QStringLiteral("%1 is not a number").arg(quoteForMessage(field)));
            store(col, v);
            if (!isTime) {
                if (kind == FieldValue::Missing)
                    ++m_rec.channels[channel].gapSamples;
                ++channel;
            }
        }
        while (f.next(field)) {
            if (!trimmed(field).empty())
                throw ImportError::atLine(
                    m_file, lineNumber, {},
                    QStringLiteral("row has more columns than the %1 (line %2) has (%3)")
                        .arg(firstRowName())
                        .arg(m_headerLine)
                        .arg(m_columns));
        }
    }

    QString firstRowName() const
    {
        return m_headerless ? QStringLiteral("first row") : QStringLiteral("header");
    }

    QString columnName(std::size_t col) const
    {
        if (int(col) == m_timeColumn)
            return QStringLiteral("time");
        const std::size_t channel = m_timeColumn >= 0 && int(col) > m_timeColumn ? col - 1 : col;
        return m_rec.channels[channel].name;
    }

    void reserveForRest(std::size_t consumed)
    {
        const double bytesPerRow = double(consumed) / double(m_rows);
        const auto rows =
            std::min(std::size_t(double(m_text.size()) / bytesPerRow * 1.02) + 16, m_sampleLimitRows + 1);
        for (auto *target : m_targets) {
            if (target)
                reserveSamples(*target, rows);
        }
    }

    qint64 lineOfRow(std::size_t row) const { return m_headerLine + 1 + qint64(row); }

    void applyRate()
    {
        double fsHz = m_options.fsHz;
        double startS = 0.0;
        if (m_timeColumn >= 0) {
            if (m_grid.count() < 2) {
                if (fsHz <= 0)
                    throw ImportError::atLine(
                        m_file, lineOfRow(0), QStringLiteral("time"),
                        QStringLiteral("one row is not enough to derive a sample rate"));
            } else {
                fsHz = checkedRateFromTimes();
            }
            startS = m_grid.first();
        } else if (fsHz <= 0) {
            throw ImportError::inFile(m_file,
                                      QStringLiteral("no 'time' or 'time_s' column and no sample rate given"),
                                      QStringLiteral("fs"));
        }
        for (Channel &ch : m_rec.channels) {
            ch.sampleRateHz = fsHz;
            ch.startOffsetS = startS;
        }
    }

    void store(std::size_t col, double v)
    {
        if (std::vector<double> *target = m_targets[col])
            target->push_back(v);
        else
            m_grid.add(v);
    }

    double checkedRateFromTimes() const
    {
        const std::size_t n = m_grid.count();
        const double stepS = m_grid.stepS();
        if (!(stepS > 0))
            throw ImportError::atLine(m_file, lineOfRow(n - 1), QStringLiteral("time"),
                                      QStringLiteral("time does not increase (first %1 s, last %2 s)")
                                          .arg(m_grid.first())
                                          .arg(m_grid.last()));
        if (const auto v = m_grid.violation())
            throw ImportError::atLine(
                m_file, lineOfRow(v->row), QStringLiteral("time"),
                QStringLiteral("%1 s after %2 s is not on the uniform %3 s grid (%4 Hz) "
                               "the time column gives")
                    .arg(v->timeS)
                    .arg(v->previousS)
                    .arg(stepS)
                    .arg(1.0 / stepS));
        const double fsHz = 1.0 / stepS;
        if (m_options.fsHz > 0 && std::abs(m_options.fsHz - fsHz) > 1e-3 * fsHz)
            throw ImportError::inFile(
                m_file,
                QStringLiteral("sample rate %1 Hz disagrees with %2 Hz from the time column")
                    .arg(m_options.fsHz)
                    .arg(fsHz),
                QStringLiteral("fs"));
        return fsHz;
    }

    std::string_view m_text;
    QString m_file;
    const ImportOptions &m_options;
    ProgressReporter m_progress;
    MappedReadWindow m_window;
    Recording m_rec;
    char m_delimiter = ',';
    qint64 m_headerLine = 1;
    int m_timeColumn = -1;
    std::size_t m_columns = 0;
    std::size_t m_rows = 0;
    std::size_t m_sampleLimitRows = 0; // rows that stay within ImportOptions::maxSamples
    bool m_headerless = false;
    UniformTimeGrid m_grid;                       // the time column, checked as it streams past
    std::vector<std::vector<double> *> m_targets; // per column: where its values go; nullptr: time
};

} // namespace

CsvReader::CsvReader(ImportOptions options) : m_options(std::move(options)) {}

Recording CsvReader::read(const QString &path) const
{
    return reportingOutOfMemory(TextFile::displayName(path),
                                [&] { return parse(TextFile(path, m_options)); });
}

Recording CsvReader::parse(const TextFile &file) const
{
    return reportingOutOfMemory(
        file.name(), [&] { return CsvParser(file.bytes(), file.name(), m_options, file.isMapped()).run(); });
}

Recording CsvReader::parse(std::string_view text, const QString &sourceName) const
{
    return reportingOutOfMemory(sourceName, [&] { return CsvParser(text, sourceName, m_options).run(); });
}

} // namespace sare::storage
