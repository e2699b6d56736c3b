#pragma once
// The one error type every importer throws. It names where the problem is
// (file, line or data record, field) so the message can be acted on:
//   "emg.txt:123: field 'Channel 2': 'abc' is not a number"
//   "trial.edf: record 523: file ends 12 bytes into the record (296 bytes each)"

#include <QByteArray>
#include <QString>
#include <new>
#include <stdexcept>

namespace sare::storage {

class ImportError : public std::runtime_error {
public:
    enum class Where { File, Line, Record };

    static ImportError inFile(const QString &file, const QString &message, const QString &field = {});
    static ImportError atLine(const QString &file, qint64 line, const QString &field, const QString &message);
    static ImportError atRecord(const QString &file, qint64 record, const QString &field,
                                const QString &message);
    static ImportError cancelled(const QString &file);

    // Bytes shown in a message: printable ASCII as is, anything else as \xNN,
    // so a NUL or control byte can neither cut the message nor garble a terminal.
    static QString escapedBytes(const QByteArray &bytes);

    const QString &file() const { return m_file; }
    Where where() const { return m_where; }
    qint64 line() const { return m_where == Where::Line ? m_position : 0; }     // 1-based; 0 if none
    qint64 record() const { return m_where == Where::Record ? m_position : 0; } // 1-based; 0 if none
    const QString &field() const { return m_field; }
    const QString &message() const { return m_message; }
    bool isCancellation() const { return m_cancelled; }
    QString text() const { return QString::fromStdString(what()); }

private:
    ImportError(const QString &file, Where where, qint64 position, const QString &field,
                const QString &message, bool cancelled);
    static std::string format(const QString &file, Where where, qint64 position, const QString &field,
                              const QString &message);

    QString m_file;
    Where m_where;
    qint64 m_position;
    QString m_field;
    QString m_message;
    bool m_cancelled;
};

// Runs an import step and turns running out of memory into an ImportError
// naming the file (std::bad_alloc alone says nothing about which input or why).
template <typename Step> auto reportingOutOfMemory(const QString &file, Step &&step)
{
    try {
        return step();
    } catch (const std::bad_alloc &) {
        throw ImportError::inFile(file, QStringLiteral("out of memory while importing; a smaller file, "
                                                       "fewer channels or more memory is needed"));
    } catch (const std::length_error &) {
        throw ImportError::inFile(file, QStringLiteral("too many samples to hold in memory"));
    }
}

} // namespace sare::storage
