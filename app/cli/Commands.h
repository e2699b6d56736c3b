#pragma once
// Entry points of the `sare` subcommands. Each takes the arguments after its
// own name (`sare emg filter --input x` -> runEmg({"filter", "--input", "x"}))
// and returns the process exit code (see ExitCode in CommandLine.h).

#include <QStringList>

namespace sare::cli {

int runModel(const QStringList &args);       // ModelCommands.cpp: sare model sks|msam|lift
int runEmg(const QStringList &args);         // EmgCommands.cpp: sare emg filter|summary|channels (dispatch)
int runBenchEmg(const QStringList &args);    // EmgCommands.cpp: sare bench emg
int runEmgSummary(const QStringList &args);  // EmgSummaryCommand.cpp: sare emg summary
int runEmgChannels(const QStringList &args); // ImportCommands.cpp: sare emg channels FILE
int runBenchImport(const QStringList &args); // ImportCommands.cpp: sare bench import
int runCan(const QStringList &args);         // CanCommands.cpp: sare can dbc | decode
int runCanDecode(const QStringList &args, const QString &usage); // CanDecodeCommand.cpp
int runSimulate(const QStringList &args);                        // SimulateCommand.cpp: sare simulate
int runBenchControl(const QStringList &args);                    // SimulateCommand.cpp: sare bench control
int runRecord(const QStringList &args);                          // RecordCommand.cpp: sare record
int runEmulate(const QStringList &args);                         // EmulateCommand.cpp: sare emulate
int runRecover(const QStringList &args);                         // RecoverCommand.cpp: sare recover FILE.edf
int runTrial(const QStringList &args);                           // TrialCommand.cpp: sare trial run
int runFit(const QStringList &args);                             // FitCommand.cpp: sare fit
int runDb(const QStringList &args);                              // DbCommand.cpp: sare db verify|push|study
int runDbVerify(const QStringList &args);                        // DbVerifyCommand.cpp
int runDbPush(const QStringList &args);                          // DbPushCommand.cpp
int runDbStudy(const QStringList &args);                         // DbPushCommand.cpp
int runReplay(const QStringList &args);                          // ReplayCommand.cpp: sare replay RECORDING
int runReport(const QStringList &args); // ReportCommand.cpp: sare report (needs a QGuiApplication)
int offscreenMain(int argc,
                  char **argv); // ReportCommand.cpp: `sare report|trial ...` in an offscreen QGuiApplication

} // namespace sare::cli
