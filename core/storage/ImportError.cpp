#include "core/storage/ImportError.h"

namespace sare::storage {

namespace {

// Control characters (a NUL from a damaged file above all) would cut the
// message at what() or garble the terminal; everything else, UTF-8 included, is kept.
QString withControlCharactersEscaped(const QString &text)
{
    QString out;
    out.reserve(text.size());
    for (const QChar c : text) {
        if (c.unicode() < 0x20 || c.unicode() == 0x7f)
            out += QStringLiteral("\\x%1").arg(c.unicode(), 2, 16, QLatin1Char('0'));
        else
            out += c;
    }
    return out;
}

} // namespace

ImportError::ImportError(const QString &file, Where where, qint64 position, const QString &field,
                         const QString &message, bool cancelled)
    : std::runtime_error(format(file, where, position, field, message)), m_file(file), m_where(where),
      m_position(position), m_field(field), m_message(message), m_cancelled(cancelled)
{
}

std::string ImportError::format(const QString &file, Where where, qint64 position, const QString &field,
                                const QString &message)
{
    QString text = file;
    if (where == Where::Line)
        text += QStringLiteral(":%1").arg(position);
    text += QStringLiteral(": ");
    if (where == Where::Record)
        text += QStringLiteral("record %1: ").arg(position);
    if (!field.isEmpty())
        text += QStringLiteral("field '%1': ").arg(field);
    text += message;
    return withControlCharactersEscaped(text).toStdString();
}

ImportError ImportError::inFile(const QString &file, const QString &message, const QString &field)
{
    return ImportError(file, Where::File, 0, field, message, false);
}

ImportError ImportError::atLine(const QString &file, qint64 line, const QString &field,
                                const QString &message)
{
    return ImportError(file, Where::Line, line, field, message, false);
}

ImportError ImportError::atRecord(const QString &file, qint64 record, const QString &field,
                                  const QString &message)
{
    return ImportError(file, Where::Record, record, field, message, false);
}

ImportError ImportError::cancelled(const QString &file)
{
    return ImportError(file, Where::File, 0, {}, QStringLiteral("import cancelled"), true);
}

} // namespace sare::storage

namespace sare::storage {

QString ImportError::escapedBytes(const QByteArray &bytes)
{
    QString out;
    out.reserve(bytes.size());
    for (const char b : bytes) {
        const auto u = static_cast<unsigned char>(b);
        if (u >= 0x20 && u < 0x7f)
            out += QLatin1Char(b);
        else
            out += QStringLiteral("\\x%1").arg(u, 2, 16, QLatin1Char('0'));
    }
    return out;
}

} // namespace sare::storage
