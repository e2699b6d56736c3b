#include "ui/trial/TrialSubjectPicker.h"

#include "core/trialdb/TrialSubject.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>

namespace sare::ui {

TrialSubjectPicker::TrialSubjectPicker(QWidget *parent)
    : QWidget(parent), m_metadata(control::ControllerParameters::loadBuiltIn())
{
    setObjectName(QStringLiteral("trialSubjectPicker"));
    auto *form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    m_workers = new QComboBox(this);
    m_workers->setObjectName(QStringLiteral("trialWorkerCombo"));
    m_workers->setToolTip(
        tr("A worker fitted on the Fitting screen, or an anonymous subject with a free code"));
    m_workers->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_workers->setMinimumContentsLength(24);
    form->addRow(tr("Worker"), m_workers);
    m_sets = new QComboBox(this);
    m_sets->setObjectName(QStringLiteral("trialParameterSetCombo"));
    m_sets->setToolTip(tr("The worker's parameter set the controller must hold for this trial"));
    m_sets->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_sets->setMinimumContentsLength(24);
    form->addRow(tr("Parameter set"), m_sets);
    auto *mismatchRow = new QHBoxLayout;
    m_mismatch = new QLabel(this);
    m_mismatch->setObjectName(QStringLiteral("trialSetMismatch"));
    m_mismatch->setWordWrap(true);
    m_mismatch->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_load = new QPushButton(tr("Load on Thresholds…"), this);
    m_load->setObjectName(QStringLiteral("trialLoadSetButton"));
    m_load->setToolTip(tr("Stage this set on the Thresholds screen: review it there, then Apply"));
    mismatchRow->addWidget(m_mismatch, 1);
    mismatchRow->addWidget(m_load, 0, Qt::AlignTop);
    form->addRow(QString(), mismatchRow);
    clearMismatch();

    connect(m_workers, &QComboBox::currentIndexChanged, this, [this] {
        reloadSets();
        clearMismatch();
        Q_EMIT workerChosen(workerCode());
    });
    connect(m_sets, &QComboBox::currentIndexChanged, this, &TrialSubjectPicker::clearMismatch);
    connect(m_load, &QPushButton::clicked, this, [this] {
        if (const std::optional<qint64> set = parameterSetId())
            Q_EMIT loadOnThresholdsRequested(workerId(), *set);
    });
    setDatabase(nullptr);
}

void TrialSubjectPicker::setDatabase(storage::StudioDatabase *database)
{
    m_database = database;
    setVisible(database != nullptr);
    reload();
}

void TrialSubjectPicker::reload()
{
    const std::optional<qint64> keepWorker = workerId();
    const std::optional<qint64> keepSet = parameterSetId();
    {
        const QSignalBlocker block(m_workers);
        m_workers->clear();
        m_workers->addItem(tr("(anonymous subject: type a code below)"));
        if (m_database)
            for (const storage::WorkerRecord &w : m_database->workers()) {
                const auto fitting = m_database->latestFitting(w.id);
                m_workers->addItem(tr("%1 · %2 m · %3 kg · %4")
                                       .arg(w.code)
                                       .arg(w.heightM, 0, 'f', 2)
                                       .arg(w.massKg, 0, 'f', 1)
                                       .arg(fitting ? tr("fitted %1")
                                                          .arg(fitting->whenUtc.toLocalTime().toString(
                                                              QStringLiteral("yyyy-MM-dd")))
                                                    : tr("not fitted")),
                                   w.id);
                m_workers->setItemData(m_workers->count() - 1, w.code, Qt::UserRole + 1);
            }
        const int i = keepWorker ? m_workers->findData(*keepWorker) : 0;
        m_workers->setCurrentIndex(i < 0 ? 0 : i);
    }
    reloadSets();
    if (keepSet && workerId() == keepWorker)
        if (const int i = m_sets->findData(*keepSet); i >= 0)
            m_sets->setCurrentIndex(i);
}

void TrialSubjectPicker::reloadSets()
{
    const QSignalBlocker block(m_sets);
    m_sets->clear();
    const std::optional<qint64> worker = workerId();
    if (!m_database || !worker) {
        m_sets->addItem(tr("(none: the controller's values as they are)"));
        m_sets->setEnabled(false);
        return;
    }
    // Newest first, as the database gives them: the set saved last is the likely one.
    for (const storage::ParameterSetRecord &s : m_database->parameterSets(*worker))
        m_sets->addItem(tr("%1 · %2 · %3")
                            .arg(s.name,
                                 s.savedUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                                 s.savedBy),
                        s.id);
    m_sets->addItem(tr("(none: the controller's values as they are)"));
    m_sets->setEnabled(true);
    m_sets->setCurrentIndex(0);
}

std::optional<qint64> TrialSubjectPicker::workerId() const
{
    const QVariant id = m_workers->currentData();
    return id.isValid() ? std::optional<qint64>(id.toLongLong()) : std::nullopt;
}

QString TrialSubjectPicker::workerCode() const
{
    return m_workers->currentData(Qt::UserRole + 1).toString();
}

std::optional<qint64> TrialSubjectPicker::parameterSetId() const
{
    const QVariant id = m_sets->currentData();
    return id.isValid() ? std::optional<qint64>(id.toLongLong()) : std::nullopt;
}

QString TrialSubjectPicker::parameterSetName() const
{
    const std::optional<qint64> id = parameterSetId();
    const auto set = id && m_database ? m_database->parameterSet(*id) : std::nullopt;
    return set ? set->name : QString();
}

void TrialSubjectPicker::choose(std::optional<qint64> workerId, std::optional<qint64> setId)
{
    const int i = workerId ? m_workers->findData(*workerId) : 0;
    m_workers->setCurrentIndex(i < 0 ? 0 : i);
    if (setId)
        if (const int s = m_sets->findData(*setId); s >= 0)
            m_sets->setCurrentIndex(s);
}

bool TrialSubjectPicker::controllerHoldsSet(const control::ParameterValues &controller, QString *why)
{
    const std::optional<qint64> id = parameterSetId();
    if (!id || !m_database) {
        clearMismatch();
        return true;
    }
    const auto fail = [&](const QString &line, const QString &detail, const QString &shortLine = {}) {
        m_mismatch->setText(detail.isEmpty() ? line : line + QLatin1Char('\n') + detail);
        m_mismatch->show();
        m_load->show();
        if (why)
            *why = shortLine.isEmpty() ? line : shortLine;
        return false;
    };
    QString error;
    const std::optional<storage::ParameterSetRecord> record = m_database->parameterSet(*id);
    if (!record)
        return fail(tr("The parameter set %1 is no longer in the database.").arg(*id), {});
    const std::optional<control::ParameterSet> set = trialdb::parseStoredSet(*record, m_metadata, &error);
    if (!set)
        return fail(error, {});
    const QStringList differences = trialdb::differencesFromSet(controller, set->values, m_metadata);
    if (differences.isEmpty()) {
        clearMismatch();
        return true;
    }
    const QString count =
        differences.size() == 1 ? tr("1 value differs") : tr("%1 values differ").arg(differences.size());
    return fail(tr("Not started: the controller does not hold %1 of %2 (%3). Load it on the Thresholds "
                   "screen and apply it first.")
                    .arg(trialdb::describeSet(*record), workerCode(), count),
                differences.join(QLatin1Char('\n')),
                // The screen's message line: the values are listed beside the set.
                tr("Not started: the controller does not hold parameter set %1 (\"%2\") of %3.")
                    .arg(*id)
                    .arg(record->name, workerCode()));
}

void TrialSubjectPicker::clearMismatch()
{
    m_mismatch->clear();
    m_mismatch->hide();
    m_load->hide();
}

} // namespace sare::ui
