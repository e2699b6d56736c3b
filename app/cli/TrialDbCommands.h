#pragma once
// `sare trial list` and `sare trial resume` (TrialDbCommands.cpp), and the
// hook that has a simulated trial register its recordings (TrialCommand.cpp).

#include "app/cli/SimulatedTrial.h"
#include "core/trialdb/TrialRegistration.h"

#include <QStringList>

namespace sare::cli {

using trialdb::countingRuns;
using trialdb::ownerIsGone;
using trialdb::storedSubjectInputs;
using trialdb::TrialRegistration;

int runTrialList(const QStringList &args);
int runTrialResume(const QStringList &args);
int runTrialAttachEmg(const QStringList &args); // TrialAttachCommand.cpp
int runConnectedTrial(const QStringList &args); // ConnectedTrialCommand.cpp: trial run --connect
void registerRecordings(SimulatedTrialOptions &options, TrialRegistration &registration);
// After a failure: marks the trial interrupted, or says on stderr why it could not.
void abandonTrial(TrialRegistration &registration, const QString &why);

} // namespace sare::cli
