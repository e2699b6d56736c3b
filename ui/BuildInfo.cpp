#include "ui/BuildInfo.h"

#include <QCoreApplication>

#include <Eigen/Core>
#include <edflib.h>
#include <qwt_global.h>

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
        {QStringLiteral("SARE Studio"), app.isEmpty() ? QStringLiteral(SARE_VERSION) : app,
         QStringLiteral("MIT (Expat)")},
        {QStringLiteral("Qt"), qt, QStringLiteral("LGPL-3")},
        // Static: the Qwt licence's exceptions keep the program under its own licence.
        {QStringLiteral("Qwt"), QStringLiteral(QWT_VERSION_STR),
         QStringLiteral("Qwt licence 1.0 (LGPL-2.1 with exceptions)")},
        {QStringLiteral("Eigen"),
         QStringLiteral("%1.%2.%3")
             .arg(EIGEN_WORLD_VERSION)
             .arg(EIGEN_MAJOR_VERSION)
             .arg(EIGEN_MINOR_VERSION),
         QStringLiteral("MPL-2.0")},
        {QStringLiteral("EDFlib"),
         QStringLiteral("%1.%2").arg(edf / 100).arg(edf % 100, 2, 10, QLatin1Char('0')),
         QStringLiteral("BSD-2-clause")},
    };
}

} // namespace sare::ui
