#pragma once
// Fitting the suit to a worker (screen id "fitting"; DESIGN §4 calibration,
// §9 storage): choose or create the worker, tick the donning checklist,
// capture the still upright baseline and three full stoops from the live
// history, see the captured pairs and the fitted SKS cubic with its R², read
// every refusal in words, review the suggested thresholds and save the
// worker's profile. The steps themselves are core/fitting/FittingProcedure;
// this screen feeds it samples from LiveHistory (never draining LiveSignals).

#include "core/control/ControllerParameters.h"
#include "core/fitting/FittingProcedure.h"
#include "core/fitting/SksReferenceStrain.h"

#include <QElapsedTimer>
#include <QMap>
#include <QWidget>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QStackedWidget;

namespace sare::storage {
class WorkerRegistry;
}
namespace sare::runtime {
class SuitSession;
}

namespace sare::ui {

class CalibrationPlot;
class LiveHistory;
class SuggestionTable;
class SuitConnection;
class WorkerPicker;

class FittingScreen : public QWidget {
    Q_OBJECT
public:
    // Where each pressure's reference strain comes from (see core/fitting/SksReferenceStrain.h).
    enum class StrainSource {
        SksModel,   // the SKS geometric model at the worker's baseline (the default)
        SuitDecoded // the controller's strain on the live channel: re-fits the calibration in force
    };

    FittingScreen(LiveHistory &history, SuitConnection &connection, storage::WorkerRegistry *registry,
                  QWidget *parent = nullptr);
    ~FittingScreen() override;

    static QString screenId() { return QStringLiteral("fitting"); }

    // Applies from the next worker chosen (the site's acceptance limits).
    void setLimits(const fitting::FittingLimits &limits) { m_limits = limits; }
    void setStrainSource(StrainSource source);
    StrainSource strainSource() const { return m_source; }

    const fitting::FittingProcedure *procedure() const { return m_procedure.get(); }
    QString refusalText() const;
    QString statusText() const;
    CalibrationPlot *plot() const { return m_plot; }

Q_SIGNALS:
    // The suggested thresholds (controller.json keys -> values) for the thresholds screen.
    void reviewThresholdsRequested(const QMap<QString, double> &values);
    void fittingSaved(qint64 workerId, qint64 fittingId);

private:
    QWidget *buildWorkerPage();
    QWidget *buildDonningPage();
    QWidget *buildBaselinePage();
    QWidget *buildFlexionPage();
    QWidget *buildReviewPage();

    void onWorkerChosen(const storage::WorkerRecord &worker);
    void onSessionClosing();
    void startBaseline();
    void startFlexion();
    void finishFlexion();
    void save();
    void goBack();
    void onAppended();
    void feedNewSamples();
    bool captureAllowed();
    void updateView();
    void instructSimulatedWorker();
    void showRefusal(const QString &text);

    LiveHistory &m_history;
    SuitConnection &m_connection;
    storage::WorkerRegistry *m_registry;
    control::ControllerParameters m_parameters;
    control::ParameterValues m_current;
    fitting::FittingLimits m_limits;
    StrainSource m_source = StrainSource::SksModel;
    std::unique_ptr<fitting::FittingProcedure> m_procedure;
    std::optional<fitting::SksReferenceStrain> m_reference;
    QString m_screenRefusal; // refusals of the screen itself (no suit, armed), beside the procedure's
    QString m_savedSet;      // "parameter set 4 “fitted …”", stored with the fitting
    std::optional<bool> m_workerInstructed; // what the simulated worker was last told (per session)
    double m_consumedUntilS = 0.0;
    QElapsedTimer m_replotClock;
    fitting::FittingStep m_shownStep = fitting::FittingStep::ChooseWorker;

    QList<QLabel *> m_stepLabels;
    QStackedWidget *m_pages = nullptr;
    QLabel *m_workerLabel = nullptr;
    WorkerPicker *m_picker = nullptr;
    QList<QCheckBox *> m_checks;
    QPushButton *m_donned = nullptr;
    QPushButton *m_baselineButton = nullptr;
    QProgressBar *m_baselineProgress = nullptr;
    QLabel *m_baselineCountdown = nullptr;
    QComboBox *m_sourceBox = nullptr;
    QPushButton *m_flexionButton = nullptr;
    QPushButton *m_finishButton = nullptr;
    QProgressBar *m_stoopProgress = nullptr;
    QLabel *m_stoopCount = nullptr;
    QLabel *m_fitSummary = nullptr;
    SuggestionTable *m_suggestions = nullptr;
    QLineEdit *m_operator = nullptr;
    QPushButton *m_save = nullptr;
    QPushButton *m_review = nullptr;
    QPushButton *m_back = nullptr;
    QLabel *m_refusal = nullptr;
    QLabel *m_status = nullptr;
    CalibrationPlot *m_plot = nullptr;
};

} // namespace sare::ui
