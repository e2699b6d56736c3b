#pragma once
// sare report --db FILE|URL --study NAME [--site S]... --out DIR: the efficiency report pooled
// across the sites of a multi-site study (docs/reports.md, "Pooled reports").

#include "app/cli/CommandLine.h"

#include <QElapsedTimer>
#include <QPageSize>
#include <QString>
#include <QStringList>

namespace sare::cli {

struct StudyReportOptions {
    QString db; // an SQLite file holding a study, or a postgresql:// URL
    QString study;
    QStringList sites; // empty: every site
    QString outDir;
    QPageSize::PageSizeId pageSize = QPageSize::A4;
    bool force = false;
    bool json = false;
};

// --study NAME and each --site S (repeated; duplicates dropped) of `sare report --db`: false
// without --study. Throws UsageError for an empty name, --study beside --session or --recompute,
// and --site without --study.
bool readStudyOptions(const CommandLine &cl, QString &study, QStringList &sites);

// DIR/report.pdf, results.csv and results.json; throws std::runtime_error in words (exit 1).
int reportStudy(const StudyReportOptions &options, QElapsedTimer &clock);

} // namespace sare::cli
