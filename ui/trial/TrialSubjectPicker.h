#pragma once
// Who the trial is of, on the Trials screen (docs/trials.md, "One thread"): a worker fitted on
// the Fitting screen (code, height, mass, latest fitting date) and one of their parameter sets
// (newest first) from the studio database, or an anonymous subject (no worker, a free code).
// Before a trial with a set starts, the controller must hold exactly the set's values; when it
// does not, the picker names what differs and offers "Load on Thresholds…", which asks the
// composition root to stage the set there (the Trials screen never edits thresholds itself).

#include "core/control/ControllerParameters.h"
#include "core/storage/StudioDatabase.h"

#include <QWidget>
#include <optional>

class QComboBox;
class QLabel;
class QPushButton;

namespace sare::ui {

class TrialSubjectPicker : public QWidget {
    Q_OBJECT
public:
    explicit TrialSubjectPicker(QWidget *parent = nullptr);

    // null: no database, the picker hides itself (every subject is anonymous).
    void setDatabase(storage::StudioDatabase *database);
    void reload(); // the workers and sets again (the Fitting screen may have added some)

    std::optional<qint64> workerId() const; // none: an anonymous subject
    QString workerCode() const;
    std::optional<qint64> parameterSetId() const;
    QString parameterSetName() const;
    // Chooses this worker (none: anonymous) and set (none: the worker's newest).
    void choose(std::optional<qint64> workerId, std::optional<qint64> setId = std::nullopt);

    // True when no set is chosen or the controller holds every value of it. Otherwise the
    // difference is shown with "Load on Thresholds…" and *why says so in one line.
    bool controllerHoldsSet(const control::ParameterValues &controller, QString *why);
    void clearMismatch();

Q_SIGNALS:
    void workerChosen(const QString &code); // empty: anonymous
    void loadOnThresholdsRequested(std::optional<qint64> workerId, qint64 setId);

private:
    void reloadSets();

    storage::StudioDatabase *m_database = nullptr;
    control::ControllerParameters m_metadata;
    QComboBox *m_workers = nullptr;
    QComboBox *m_sets = nullptr;
    QLabel *m_mismatch = nullptr;
    QPushButton *m_load = nullptr;
};

} // namespace sare::ui
