#pragma once
// Esc is the emergency stop on every screen, in every dialog and while a menu
// is open: an event filter on the application sees the key before any widget,
// dialog or popup can take it for itself (QDialog's reject, QMenu's close).
// The stop is only a request to the session, which sends it from the link
// thread, so the GUI never waits here. Since Esc never cancels a dialog, every
// dialog is told so as it is shown, and its Cancel button gets Alt+C.

#include <QObject>

class QDialog;

namespace sare::ui {

class SuitConnection;

class EmergencyStopFilter : public QObject {
    Q_OBJECT
public:
    // Installs itself on qApp; removed when destroyed.
    explicit EmergencyStopFilter(SuitConnection &connection, QObject *parent = nullptr);
    ~EmergencyStopFilter() override;

    int stopsRequested() const { return m_stops; }

    // "Esc is the E-stop; cancel with the Cancel button or Alt+C." for a cancel button's text.
    static QString escapeNote(const QString &cancelText);
    // Gives the dialog's cancel button its Alt+C mnemonic and adds the note; each dialog once. The
    // filter does it to every dialog as it is shown.
    static void explainEscape(QDialog &dialog);

Q_SIGNALS:
    void emergencyStopRequested();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    SuitConnection &m_connection;
    int m_stops = 0;
};

} // namespace sare::ui
