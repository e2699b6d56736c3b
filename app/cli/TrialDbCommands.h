#pragma once
// `sare trial list` and `sare trial resume` (TrialDbCommands.cpp).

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

} // namespace sare::cli
