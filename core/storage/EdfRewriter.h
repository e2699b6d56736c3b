#pragma once
// Copies an EDF+ file record by record through EDFlib (digital samples, so
// bit for bit) into a new file that also holds extra annotations, with as
// many annotation signals as they need. Used by recovery to merge the
// annotation journal: EDFlib offers no way to add annotations to a file.

#include "core/storage/EdfAnnotationJournal.h"

#include <QString>
#include <vector>

namespace sare::storage {

struct EdfRewriteResult {
    int annotationsWritten = 0;
    int annotationsNotWritten = 0; // beyond 64 annotation signals x records
};

// Reads the annotations EDFlib finds in a file; throws EdfFileError.
std::vector<EdfAnnotationEntry> readEdfAnnotations(const QString &path);

// source must open with EDFlib; target must not exist. Throws EdfFileError.
EdfRewriteResult rewriteEdfWithAnnotations(const QString &source, const QString &target,
                                           const std::vector<EdfAnnotationEntry> &annotations);

} // namespace sare::storage
