#include "ui/BuildInfo.h"

#include <QCoreApplication>

#include <Eigen/Core>
#include <edflib.h>
#include <qcustomplot.h>

namespace sare::ui {

QList<LibraryVersion> buildLibraryVersions()
{
    const int edf = edflib_version(); // e.g. 123 for 1.23
    const QString qt = QStringLiteral("%1 (built with %2)")
                           .arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR));
    // sare-studio sets "0.1.0 (commit abc1234)" (SareVersion.h); the header is not read
    // here so a new commit does not relink this library and everything linking it.
    const QString app = QCoreApplication::applicationVersion();
    return {
        {QStringLiteral("SARE Studio"), app.isEmpty() ? QStringLiteral(SARE_VERSION) : app},
        {QStringLiteral("Qt"), qt},
        {QStringLiteral("QCustomPlot"), QStringLiteral(QCUSTOMPLOT_VERSION_STR)},
        {QStringLiteral("Eigen"), QStringLiteral("%1.%2.%3")
                                      .arg(EIGEN_WORLD_VERSION)
                                      .arg(EIGEN_MAJOR_VERSION)
                                      .arg(EIGEN_MINOR_VERSION)},
        {QStringLiteral("EDFlib"),
         QStringLiteral("%1.%2").arg(edf / 100).arg(edf % 100, 2, 10, QLatin1Char('0'))},
    };
}

} // namespace sare::ui
