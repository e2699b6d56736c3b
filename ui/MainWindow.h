#pragma once
#include <QMainWindow>

class QLabel;
class QTabWidget;

namespace sare::ui {

// The application frame: menus, tabs for the work screens, and a status bar
// that always shows where the suit connection stands. Screens are added by the
// composition root (app/studio) so this class knows no device or model.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);

    void addScreen(QWidget *screen, const QString &title);
    void showScreen(int index);
    void setConnectionText(const QString &text, bool online);

public Q_SLOTS:
    void showAbout();

private:
    void buildMenus();
    QWidget *buildStartPage();

    QTabWidget *m_tabs = nullptr;
    QLabel *m_connection = nullptr;
};

} // namespace sare::ui
