#pragma once
#include <QString>

class QWidget;

namespace sare::ui {

// Renders a widget (offscreen works) to a PNG. Returns an error text, empty on success.
QString captureWidgetToPng(QWidget *widget, const QString &path);

} // namespace sare::ui
