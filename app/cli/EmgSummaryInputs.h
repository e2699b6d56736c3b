#pragma once
// What a batch `sare emg summary` reads: each --input is a recording, a
// directory (its recordings, by extension, sorted by name, not recursive) or
// "-" (a list of paths on stdin, one per line; blank lines ignored).

#include <QString>
#include <QStringList>

namespace sare::cli {

struct EmgSummaryInputs {
    QStringList files;    // in the order given, directories expanded
    QStringList problems; // an input that yields nothing (a directory without recordings...), in words
};

// The extensions a directory's recordings are picked by (any case).
QStringList emgRecordingExtensions();
// True when `inputs` ask for a batch: several, a directory or "-".
bool isEmgSummaryBatch(const QStringList &inputs);
// `stdinText`: what "-" stands for (read by the caller, once).
EmgSummaryInputs expandEmgSummaryInputs(const QStringList &inputs, const QByteArray &stdinText);

} // namespace sare::cli
