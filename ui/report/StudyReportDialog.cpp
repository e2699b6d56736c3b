#include "ui/report/StudyReportDialog.h"

#include "core/storage/DatabaseLocation.h"
#include "core/storage/StudioDatabase.h"
#include "core/study/StudyCatalog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent>

namespace sare::ui {

StudyCatalogueListing readStudyCatalogue(const QString &database)
{
    StudyCatalogueListing out;
    if (database.trimmed().isEmpty()) {
        out.error = QCoreApplication::translate("sare::ui::StudyReportDialog", "Name a study database.");
        return out;
    }
    if (!storage::databaseExists(database)) {
        out.error =
            QCoreApplication::translate("sare::ui::StudyReportDialog", "%1: no such database.").arg(database);
        return out;
    }
    QString error;
    const auto db = storage::StudioDatabase::openReadOnly(database, &error);
    if (!db) {
        out.error = error;
        return out;
    }
    QSqlDatabase connection = db->connection();
    for (const study::StudyRecord &s : study::studies(connection, &error))
        out.studies << s.name;
    for (const study::SiteRecord &s : study::sites(connection, &error))
        out.sites << s.name;
    if (!error.isEmpty())
        out.error = error;
    else if (out.studies.isEmpty())
        out.error = QCoreApplication::translate("sare::ui::StudyReportDialog",
                                                "%1 holds no study: sites push their sessions to one first.")
                        .arg(storage::databaseDisplayName(database));
    return out;
}

StudyReportDialog::StudyReportDialog(const QString &database, QWidget *parent) : QDialog(parent)
{
    setObjectName(QStringLiteral("studyReportDialog"));
    setWindowTitle(tr("Open a pooled study report"));
    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    auto *databaseRow = new QHBoxLayout;
    m_database = new QLineEdit(database, this);
    m_database->setObjectName(QStringLiteral("studyReportDatabase"));
    m_database->setPlaceholderText(tr("study.sqlite or postgresql://user@host/dbname"));
    m_database->setMinimumWidth(360);
    auto *browse = new QPushButton(tr("Browse…"), this);
    auto *list = new QPushButton(tr("List studies"), this);
    list->setObjectName(QStringLiteral("studyReportListButton"));
    databaseRow->addWidget(m_database, 1);
    databaseRow->addWidget(browse);
    databaseRow->addWidget(list);
    form->addRow(tr("Study database"), databaseRow);
    m_study = new QComboBox(this);
    m_study->setObjectName(QStringLiteral("studyReportStudy"));
    form->addRow(tr("Study"), m_study);
    m_sites = new QListWidget(this);
    m_sites->setObjectName(QStringLiteral("studyReportSites"));
    m_sites->setMaximumHeight(140);
    form->addRow(tr("Sites"), m_sites);
    layout->addLayout(form);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("studyReportStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
    m_buttons->button(QDialogButtonBox::Open)->setText(tr("Open report"));
    layout->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(list, &QPushButton::clicked, this, &StudyReportDialog::loadCatalogue);
    connect(m_database, &QLineEdit::returnPressed, this, &StudyReportDialog::loadCatalogue);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Study database"), m_database->text(),
                                         tr("SQLite studio database (*.sqlite *.db);;Any file (*)"));
        if (!path.isEmpty()) {
            m_database->setText(path);
            loadCatalogue();
        }
    });
    connect(m_sites, &QListWidget::itemChanged, this, &StudyReportDialog::updateOk);
    connect(m_study, &QComboBox::currentTextChanged, this, &StudyReportDialog::updateOk);
    connect(&m_watcher, &QFutureWatcher<StudyCatalogueListing>::finished, this,
            &StudyReportDialog::catalogueDone);
    updateOk();
    if (!database.isEmpty())
        loadCatalogue();
}

StudyReportDialog::~StudyReportDialog()
{
    m_watcher.waitForFinished(); // its thread holds a connection of its own until it is done
}

QString StudyReportDialog::database() const
{
    return m_database->text().trimmed();
}

QString StudyReportDialog::study() const
{
    return m_study->currentText();
}

QStringList StudyReportDialog::sites() const
{
    QStringList checked;
    for (int i = 0; i < m_sites->count(); ++i)
        if (m_sites->item(i)->checkState() == Qt::Checked)
            checked << m_sites->item(i)->text();
    return checked.size() == m_sites->count() ? QStringList() : checked;
}

QString StudyReportDialog::statusText() const
{
    return m_status->text();
}

void StudyReportDialog::loadCatalogue()
{
    if (m_watcher.isRunning())
        return; // the answer under way comes first; List studies again then
    m_loading = database();
    m_study->clear();
    m_sites->clear();
    m_status->setStyleSheet(QString());
    m_status->setText(tr("Reading the studies of %1…").arg(storage::databaseDisplayName(m_loading)));
    m_watcher.setFuture(QtConcurrent::run(&readStudyCatalogue, m_loading));
    updateOk();
}

void StudyReportDialog::catalogueDone()
{
    const StudyCatalogueListing listing = m_watcher.result();
    m_study->addItems(listing.studies);
    for (const QString &site : listing.sites) {
        auto *item = new QListWidgetItem(site, m_sites);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Checked);
    }
    const bool ok = listing.error.isEmpty();
    m_status->setStyleSheet(ok ? QString() : QStringLiteral("color: #b00020;"));
    m_status->setText(ok ? tr("%1: %2 studies, %3 sites. Untick a site to leave it out.")
                               .arg(storage::databaseDisplayName(m_loading))
                               .arg(listing.studies.size())
                               .arg(listing.sites.size())
                         : listing.error);
    if (database() != m_loading) // edited meanwhile: read what is there now
        loadCatalogue();
    updateOk();
    emit catalogueLoaded(ok);
}

void StudyReportDialog::updateOk()
{
    bool anySite = false;
    for (int i = 0; i < m_sites->count(); ++i)
        anySite |= m_sites->item(i)->checkState() == Qt::Checked;
    m_buttons->button(QDialogButtonBox::Open)
        ->setEnabled(!m_watcher.isRunning() && !m_study->currentText().isEmpty() && anySite);
}

} // namespace sare::ui
