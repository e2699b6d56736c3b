#pragma once
// The whole workstation (app/studio/StudioWorkstation) over a studio database file, on a
// simulated suit in lockstep: the test advances the suit's clock itself, 20 ms at a time, so a
// day of fitting and a four-scenario trial takes seconds and repeats exactly. Between steps the
// Qt event loop runs once, so the screens, their dialogs and their timers behave as they do for
// the operator.

#include "StudioTestRig.h"
#include "app/studio/StudioSuitSession.h"
#include "core/storage/StudioDatabase.h"
#include "ui/LiveHistory.h"
#include "ui/trial/LiveTrialDriver.h"

#include <QAbstractButton>
#include <QApplication>
#include <QLineEdit>
#include <functional>

namespace sare::testing {

struct OperatorDayRig {
    static constexpr double kTickS = 0.02;

    std::unique_ptr<storage::StudioDatabase> database;
    std::unique_ptr<StudioTestRig> studio;
    composition::ComposedSuitSession *composed = nullptr;
    double simulatedS = 0.0;
    ui::LiveTrialDriver *trialDriver = nullptr; // ticked with the suit once the trial starts

    bool open(const QString &dbPath, const control::Actor &actor)
    {
        QString error;
        database = storage::StudioDatabase::open(dbPath, &error);
        if (!database) {
            qWarning("%s", qPrintable(error));
            return false;
        }
        studio = std::make_unique<StudioTestRig>(database.get(), actor);
        composition::SimulatedWorker worker; // subject 1 of seed 1
        worker.lockstep = true;
        studio->workstation.factory().setSimulatedWorker(worker);
        return true;
    }
    bool connect()
    {
        if (!studio->connection.connectTo(QStringLiteral("sim")))
            return false;
        auto *handle = dynamic_cast<studio::StudioSuitSession *>(studio->connection.handle());
        if (!handle || !handle->composed().lockstep())
            return false;
        composed = &handle->composed();
        advance(0.5);
        return true;
    }
    // One step of the suit, then everything the GUI does with it.
    void step()
    {
        composed->advance(kTickS);
        simulatedS += kTickS;
        composed->session().pollEvents();
        studio->workstation.history().drain();
        if (trialDriver && trialDriver->isRunning())
            trialDriver->tick();
        QCoreApplication::processEvents();
    }
    void advance(double seconds)
    {
        for (double t = 0.0; t < seconds - 1e-9; t += kTickS)
            step();
    }
    // Steps until done() or limitS of suit time; false when the limit came first.
    bool advanceUntil(const std::function<bool()> &done, double limitS)
    {
        const double end = simulatedS + limitS;
        while (!done()) {
            if (simulatedS >= end)
                return false;
            step();
        }
        return true;
    }
    template <typename T> T *find(const char *name) const
    {
        return studio->window.findChild<T *>(QLatin1String(name));
    }
    bool click(const char *name) const
    {
        auto *button = find<QAbstractButton>(name);
        if (!button || !button->isEnabled() || !button->isVisible()) {
            qWarning("%s: %s", name, !button ? "missing" : (!button->isEnabled() ? "disabled" : "hidden"));
            return false;
        }
        button->click();
        QCoreApplication::processEvents();
        return true;
    }
};

} // namespace sare::testing
