#include "app/cli/EmgSummaryInputs.h"

#include <QDir>
#include <QFileInfo>

namespace sare::cli {

namespace {

const QString kStdin = QStringLiteral("-");

void addDirectory(EmgSummaryInputs &out, const QString &path)
{
    QStringList patterns;
    for (const QString &ext : emgRecordingExtensions())
        patterns << QStringLiteral("*.") + ext;
    const QDir dir(path);
    // Name filters match any case; an unreadable file is kept, to fail with the reason.
    const QStringList names = dir.entryList(patterns, QDir::Files, QDir::Name);
    if (names.isEmpty()) {
        out.problems << QStringLiteral("%1: a directory without recordings (*.%2)")
                            .arg(path, emgRecordingExtensions().join(QStringLiteral(", *.")));
        return;
    }
    for (const QString &name : names)
        out.files << (path.endsWith(QLatin1Char('/')) ? path + name : path + QLatin1Char('/') + name);
}

// A path, or a directory's recordings.
void addPath(EmgSummaryInputs &out, const QString &path)
{
    if (QFileInfo(path).isDir())
        addDirectory(out, path);
    else
        out.files << path; // a missing or unreadable file fails when it is read, with the reason
}

// `sare emg summary --input -` once read a recording from stdin: piped into
// the list reading, a CSV would be a million missing files. A first line that
// names nothing here but holds a NUL, a field delimiter or a LabChart key is a
// recording.
bool looksLikeRecording(const QByteArray &text)
{
    QByteArray first;
    for (const QByteArray &line : text.split('\n')) {
        if (!line.trimmed().isEmpty()) {
            first = line.trimmed();
            break;
        }
    }
    if (first.isEmpty() || QFileInfo::exists(QFile::decodeName(first)))
        return false;
    for (const char c : {'\0', ',', '\t', ';', '='})
        if (first.contains(c))
            return true;
    return false;
}

} // namespace

QStringList emgRecordingExtensions()
{
    return {QStringLiteral("csv"), QStringLiteral("txt"), QStringLiteral("edf")};
}

bool isEmgSummaryBatch(const QStringList &inputs)
{
    return inputs.size() != 1 || inputs.first() == kStdin || QFileInfo(inputs.first()).isDir();
}

EmgSummaryInputs expandEmgSummaryInputs(const QStringList &inputs, const QByteArray &stdinText)
{
    EmgSummaryInputs out;
    for (const QString &input : inputs) {
        if (input != kStdin) {
            addPath(out, input);
            continue;
        }
        if (looksLikeRecording(stdinText)) {
            out.problems << QStringLiteral("<stdin>: holds a recording, not a list of paths (--input - reads "
                                           "paths, one per line); for a recording on a pipe give "
                                           "--input /dev/stdin");
            continue;
        }
        int listed = 0, lineNumber = 0;
        for (QByteArray line : stdinText.split('\n')) {
            ++lineNumber;
            if (line.endsWith('\r'))
                line.chop(1);
            if (line.trimmed().isEmpty())
                continue;
            ++listed;
            const QString path = QFile::decodeName(line);
            if (path == kStdin)
                out.problems
                    << QStringLiteral("<stdin>: line %1 is '-'; the list names files").arg(lineNumber);
            else
                addPath(out, path);
        }
        if (listed == 0)
            out.problems << QStringLiteral("<stdin>: --input - read no paths (one per line)");
    }
    return out;
}

} // namespace sare::cli
