#include "ui/EmergencyStopFilter.h"

#include "ui/SuitConnection.h"

#include <QAbstractButton>
#include <QApplication>
#include <QBoxLayout>
#include <QDialog>
#include <QDialogButtonBox>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>

namespace sare::ui {

EmergencyStopFilter::EmergencyStopFilter(SuitConnection &connection, QObject *parent)
    : QObject(parent), m_connection(connection)
{
    qApp->installEventFilter(this);
}

EmergencyStopFilter::~EmergencyStopFilter()
{
    if (qApp)
        qApp->removeEventFilter(this);
}

namespace {
const char *const kExplainedProperty = "sareEscapeExplained";

bool mentionsEscape(const QString &text)
{
    return text.contains(QLatin1String("E-stop"));
}

// The button that cancels (or closes) the dialog, given its mnemonic: Esc does not cancel here.
QAbstractButton *mnemonicCancel(QDialog &dialog)
{
    QAbstractButton *cancel = nullptr;
    const auto consider = [&cancel](QAbstractButton *b, bool rejects) {
        if (!rejects || cancel)
            return;
        cancel = b;
        const QString plain = b->text();
        if (plain == QLatin1String("Cancel") || plain == EmergencyStopFilter::tr("Cancel"))
            b->setText(EmergencyStopFilter::tr("&Cancel"));
        else if (plain == QLatin1String("Close") || plain == EmergencyStopFilter::tr("Close"))
            b->setText(EmergencyStopFilter::tr("&Close"));
    };
    if (auto *box = qobject_cast<QMessageBox *>(&dialog)) {
        for (QAbstractButton *b : box->buttons())
            consider(b, box->buttonRole(b) == QMessageBox::RejectRole ||
                            box->buttonRole(b) == QMessageBox::NoRole);
        return cancel;
    }
    for (QDialogButtonBox *buttons : dialog.findChildren<QDialogButtonBox *>())
        for (QAbstractButton *b : buttons->buttons())
            consider(b, buttons->buttonRole(b) == QDialogButtonBox::RejectRole);
    return cancel;
}
} // namespace

QString EmergencyStopFilter::escapeNote(const QString &cancelText)
{
    // Named by the word that holds its mnemonic ("&Cancel: keep assisting" is "the Cancel button").
    const qsizetype amp = cancelText.indexOf(QLatin1Char('&'));
    QString plain = cancelText;
    plain.remove(QLatin1Char('&'));
    if (plain.isEmpty())
        return tr("Esc is the E-stop; it does not close this window.");
    if (amp < 0 || amp >= plain.size())
        return tr("Esc is the E-stop; cancel with the %1 button.").arg(plain);
    qsizetype from = amp, to = amp;
    while (from > 0 && plain.at(from - 1).isLetter())
        --from;
    while (to < plain.size() && plain.at(to).isLetter())
        ++to;
    const QString word = plain.mid(from, to - from);
    if (word == tr("Close"))
        return tr("Esc is the E-stop; close this window with the Close button or Alt+%1.")
            .arg(plain.at(amp).toUpper());
    return tr("Esc is the E-stop; cancel with the %1 button or Alt+%2.").arg(word, plain.at(amp).toUpper());
}

void EmergencyStopFilter::explainEscape(QDialog &dialog)
{
    if (dialog.property(kExplainedProperty).toBool())
        return;
    dialog.setProperty(kExplainedProperty, true);
    // A dialog that already says so (its own note) is left as it is.
    for (const QLabel *label : dialog.findChildren<QLabel *>())
        if (mentionsEscape(label->text()))
            return;
    const QAbstractButton *cancel = mnemonicCancel(dialog);
    const QString note = escapeNote(cancel ? cancel->text() : QString());
    if (auto *box = qobject_cast<QMessageBox *>(&dialog)) {
        box->setInformativeText(
            box->informativeText().isEmpty() ? note : box->informativeText() + QStringLiteral("\n\n") + note);
        return;
    }
    auto *label = new QLabel(note, &dialog);
    label->setObjectName(QStringLiteral("escapeNote"));
    label->setWordWrap(true);
    if (auto *grid = qobject_cast<QGridLayout *>(dialog.layout()))
        grid->addWidget(label, grid->rowCount(), 0, 1, -1);
    else if (auto *box = qobject_cast<QBoxLayout *>(dialog.layout())) {
        // Just above the buttons, where the eye goes to cancel.
        const auto *buttons = dialog.findChild<QDialogButtonBox *>();
        const int at = buttons ? box->indexOf(buttons) : -1;
        box->insertWidget(at < 0 ? box->count() : at, label);
    } else {
        delete label; // a dialog without a layout we can extend: its own text must say it
        return;
    }
    label->show(); // added as the dialog shows, after Qt showed its children
    // Room for the line: the dialog was sized before it was there.
    dialog.layout()->activate();
    dialog.resize(dialog.size().expandedTo(dialog.sizeHint()));
}

bool EmergencyStopFilter::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::Show) {
        // Every dialog of the program, the ones Qt builds (file, input, message boxes) included,
        // says that Esc stops the suit rather than closing it, and how to cancel instead.
        if (auto *dialog = qobject_cast<QDialog *>(watched); dialog && dialog->isWindow())
            explainEscape(*dialog);
        return QObject::eventFilter(watched, event);
    }
    if (event->type() != QEvent::KeyPress && event->type() != QEvent::ShortcutOverride)
        return QObject::eventFilter(watched, event);
    auto *key = static_cast<QKeyEvent *>(event);
    if (key->key() != Qt::Key_Escape)
        return QObject::eventFilter(watched, event);
    if (event->type() == QEvent::ShortcutOverride) {
        // Claim Esc so no shortcut takes it; the key press that follows stops the suit.
        event->accept();
        return true;
    }
    // Consumed here, so the same press is not seen again as it travels from the window to the
    // focus widget and its parents.
    if (!key->isAutoRepeat()) {
        m_connection.emergencyStop();
        ++m_stops;
        Q_EMIT emergencyStopRequested();
        // An open menu would hide the safety strip's E-stop state: close it as Esc always did.
        // Dialogs stay open (the operator may be reading them): each says how to cancel instead,
        // and one whose question the stop answers changes it (AssistGuard).
        if (QWidget *popup = QApplication::activePopupWidget())
            popup->close();
    }
    return true;
}

} // namespace sare::ui
