#include "ui/WindowCapture.h"

#include <QPixmap>
#include <QWidget>

namespace sare::ui {

QString captureWidgetToPng(QWidget *widget, const QString &path)
{
    const QPixmap pixmap = widget->grab();
    if (pixmap.isNull())
        return QStringLiteral("could not render the window");
    if (!pixmap.save(path, "PNG"))
        return QStringLiteral("could not write %1").arg(path);
    return {};
}

} // namespace sare::ui
