#pragma once
#include <QDialog>

namespace sare::ui {

// What the program is, and the library versions it was built with.
class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget *parent = nullptr);
};

} // namespace sare::ui
