#pragma once
// Asks which pooled study report the Reports screen opens (docs/reports.md, "Pooled reports"):
// the study database (an SQLite file or a postgresql:// URL), one of its studies, and the sites
// to pool as a checkable list filled from the database (all checked: every site). The studies
// and sites are read off the GUI thread, on a database connection of the reading thread's own:
// a server may take seconds to answer, and the GUI thread serves the E-stop.

#include <QDialog>
#include <QFutureWatcher>
#include <QStringList>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QListWidget;

namespace sare::ui {

// What a study database holds for the dialog; error says why there is nothing.
struct StudyCatalogueListing {
    QStringList studies;
    QStringList sites;
    QString error;
};
// Reads them on the calling thread (opening `database` read-only there).
StudyCatalogueListing readStudyCatalogue(const QString &database);

class StudyReportDialog : public QDialog {
    Q_OBJECT
public:
    explicit StudyReportDialog(const QString &database, QWidget *parent = nullptr);
    ~StudyReportDialog() override;

    QString database() const;
    QString study() const;
    QStringList sites() const; // the checked sites; empty when every site is checked
    // Reads the studies and sites of database() off the GUI thread; catalogueLoaded() answers.
    void loadCatalogue();
    bool isLoading() const { return m_watcher.isRunning(); }
    QComboBox *studyCombo() const { return m_study; }
    QListWidget *siteList() const { return m_sites; }
    QString statusText() const;

Q_SIGNALS:
    void catalogueLoaded(bool ok);

private:
    void catalogueDone();
    void updateOk();

    QLineEdit *m_database = nullptr;
    QComboBox *m_study = nullptr;
    QListWidget *m_sites = nullptr;
    QLabel *m_status = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    QFutureWatcher<StudyCatalogueListing> m_watcher;
    QString m_loading; // the database being read
};

} // namespace sare::ui
