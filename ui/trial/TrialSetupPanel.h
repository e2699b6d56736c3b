#pragma once
// What a trial needs before it starts (docs/trials.md): the protocol (the
// paper's, the counterbalanced one, or a file — a bad file is refused with the
// field named), with a studio database the stored worker and parameter set
// (TrialSubjectPicker; choosing a worker makes their code the subject's), the
// subject's pseudonymous code and number (the Latin-square row) and the
// directory the recordings go to. After a trial the code and number step on to
// the next subject's; a resumed trial shows its own.

#include "core/trial/TrialProtocol.h"
#include "ui/trial/TrialSubjectPicker.h"

#include <QWidget>
#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace sare::storage {
struct StoredTrial;
}

namespace sare::ui {

class TrialSetupPanel : public QWidget {
    Q_OBJECT
public:
    explicit TrialSetupPanel(QWidget *parent = nullptr);

    // The chosen protocol; nullopt with the reason shown (and in *error) when it cannot be used.
    std::optional<trial::TrialProtocol> protocol(QString *error = nullptr);
    // The protocol file chosen (a resource path for the built-in ones).
    QString protocolSource() const;
    QString subject() const;
    int subjectNumber() const;
    QString outputDir() const;

    void setProtocolFile(const QString &path); // chooses "from a file" with this path
    void setSubject(const QString &code, int number);
    // The stored workers and their sets (null: anonymous subjects only).
    void setDatabase(storage::StudioDatabase *database) { m_picker->setDatabase(database); }
    TrialSubjectPicker &subjectPicker() { return *m_picker; }
    // The next subject: number + 1, and an anonymous code's trailing number + 1 (S01 -> S02).
    void stepToNextSubject();
    // A resumed trial's subject, number, worker and set, as it goes on.
    void showResumed(const storage::StoredTrial &trial);
    void setOutputDir(const QString &dir);
    void showError(const QString &text); // empty hides it

Q_SIGNALS:
    void changed();

private:
    void onProtocolChoice();
    void refreshSummary();

    TrialSubjectPicker *m_picker = nullptr;
    QComboBox *m_choice = nullptr;
    QLineEdit *m_file = nullptr;
    QPushButton *m_browseFile = nullptr;
    QLineEdit *m_subject = nullptr;
    QSpinBox *m_number = nullptr;
    QLineEdit *m_outputDir = nullptr;
    QLabel *m_summary = nullptr;
    QLabel *m_error = nullptr;
};

} // namespace sare::ui
