#include "ui/BuildInfo.h"
#include "SareVersion.h"

#include <Eigen/Core>
#include <edflib.h>
#include <qcustomplot.h>

namespace sare::ui {

QList<LibraryVersion> buildLibraryVersions()
{
    const int edf = edflib_version(); // e.g. 123 for 1.23
    const QString qt = QStringLiteral("%1 (built with %2)")
                           .arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR));
    return {
        {QStringLiteral("SARE Studio"), QStringLiteral(SARE_VERSION_FULL)},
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
