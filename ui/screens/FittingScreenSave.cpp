// The Fitting screen's Save: the fitting, with the worker's parameter set in the studio database.

#include "core/fitting/FittedWorkerStore.h"
#include "core/storage/StudioDatabase.h"
#include "ui/screens/FittingScreen.h"

#include <QLineEdit>

namespace sare::ui {

using fitting::FittingStep;

void FittingScreen::save()
{
    if (!m_procedure || m_procedure->step() != FittingStep::Review || !m_registry)
        return;
    const QString operatorName = m_operator->text().trimmed();
    const QDateTime now = QDateTime::currentDateTimeUtc();
    QString error;
    // In the studio database the fitting goes with its parameter set, as `sare fit` stores it, so
    // the Trials screen offers the worker with the values this fitting suggested.
    if (auto *studio = dynamic_cast<storage::StudioDatabase *>(m_registry)) {
        const qint64 workerId = m_procedure->worker().id;
        const auto stored =
            fitting::storeFitting(*studio, m_procedure->worker(), *m_procedure, operatorName, now, &error);
        if (!stored) {
            m_screenRefusal = tr("The profile was not saved: %1").arg(error);
            updateView();
            return;
        }
        m_screenRefusal.clear();
        m_savedSet = tr("parameter set %1 “%2”").arg(stored->parameterSetId).arg(stored->parameterSetName);
        Q_EMIT fittingSaved(workerId, stored->fittingId);
        updateView();
        return;
    }
    const storage::FittingRecord record = m_procedure->record(operatorName, now);
    const std::optional<qint64> id = m_registry->saveFitting(record, &error);
    if (!id) {
        m_screenRefusal = tr("The profile was not saved: %1").arg(error);
        updateView();
        return;
    }
    m_screenRefusal.clear();
    m_savedSet.clear();
    m_procedure->markSaved(*id);
    Q_EMIT fittingSaved(record.workerId, *id);
    updateView();
}

} // namespace sare::ui
