#pragma once
// Versions of the libraries this build was compiled and linked against,
// shown in the About dialog and useful in bug reports.
#include <QList>
#include <QPair>
#include <QString>

namespace sare::ui {

struct LibraryVersion {
    QString library;
    QString version;
    QString licence; // as packaging/copyright names it
};

QList<LibraryVersion> buildLibraryVersions();

} // namespace sare::ui
