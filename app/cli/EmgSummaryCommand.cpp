// sare emg summary: per channel and per lift peak, iEMG, duration, MDF and MNF
// of one recording, or one row per file and channel of many (DESIGN §8, §10;
// docs/reports.md, "Batch summary" and "Spectral fatigue indices"). Parsing and dispatch only: the analysis
// is EmgFileSummariser (core/emg/EmgLiftAnalysis underneath), the batch EmgBatchSummary, the single file's
// output EmgSummaryOutput.

#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/EmgBatchSummary.h"
#include "app/cli/EmgFileSummary.h"
#include "app/cli/EmgLiftDetailOutput.h"
#include "app/cli/EmgSummaryInputs.h"
#include "app/cli/EmgSummaryOptions.h"
#include "app/cli/EmgSummaryOutput.h"
#include "app/cli/Output.h"

#include <QFile>
#include <QThread>

#include <cstdio>
#include <optional>
#include <stdexcept>

namespace sare::cli {

namespace {

const char *const kUsage =
    R"(usage: sare emg summary --input FILE|DIR|- [--input ...] [--jobs N] [OPTIONS] [--json]

Filters each EMG channel (band-pass, full-wave rectification, envelope
low-pass, all zero-phase), splits it into lifts and prints the whole-channel
and per-lift peak (max of the envelope), iEMG (trapezoidal integral of the
rectified signal, unit x s), duration, and the median (MDF) and mean (MNF)
frequency of the band-passed signal's Welch spectrum.

Input:
  --input FILE              LabChart text, EDF/EDF+ or CSV recording (a
                            recording on a pipe: --input /dev/stdin)
  --input DIR               every *.csv, *.txt (LabChart text) and *.edf in
                            DIR (any case, sorted by name, not recursive)
  --input -                 the paths listed on stdin, one per line
                            Repeat --input for several; several inputs, a
                            directory or - make a batch (see Batch below)
  --jobs N                  threads, 1 to 1024 (default: the cores, %1):
                            files in parallel, and a file's channels in
                            parallel by pairs (3 or more channels) when
                            fewer files than N are left; at
                            most N recordings in memory. The numbers do not
                            depend on N
  --format auto|csv|labchart|edf   (default auto: from the file's content)
  --channel NAME|N          EMG channel by name or 1-based index; repeat for
                            several (default: the channels labelled EMG, e.g.
                            "EMG 1" in sare's own recordings; when no label
                            names EMG, every channel but the strain one).
                            Channels the filters cannot take (rate too low,
                            too short, gaps) are skipped and listed with why
  --fs HZ                   sample rate of a CSV without a time column

Lifts:
  --strain-channel NAME|N   segment lifts from this strain channel (one lift =
                            one flexion-extension cycle), shared by all EMG
                            channels; without it each channel's envelope bursts
  --strain-polarity rising|falling  falling for raw SKS pressure (default rising)
  --strain-upper F          fraction of the strain range that starts a lift (0.5)
  --strain-lower F          fraction under which the lift ends (0.2)
  --min-lift-s S            shortest strain cycle kept (0.5)
  --onset-rule sd|peak      baseline mean + k SD, or + fraction of (peak - mean) (sd)
  --onset-k K               k for the sd rule (3)
  --onset-fraction F        fraction for the peak rule (0.1)
  --baseline-window quietest|first  which window sets the baseline (quietest)
  --baseline-s S            baseline window length (0.5)
  --min-active-s S          shortest envelope burst kept (0.1)
  --merge-gap-s S           quiet gaps shorter than this are bridged (0.05)

Pipeline (as sare emg filter):
  --bandpass-low HZ         (50)     --bandpass-high HZ     (400)
  --bandpass-order N        (4)      --envelope-lowpass HZ  (10)
  --envelope-order N        (4)      --rms-window-ms MS     (100; 0 = off)
  --notch HZ                add a notch at HZ (off)   --notch-q Q  (30)
  --rectification full-wave

Spectral fatigue indices (on by default):
  --spectral-window S       Welch window (0.25); a channel or lift shorter
                            than two windows gets no MDF/MNF, with the reason
  --spectral-overlap F      overlap of the windows, a fraction from 0 to
                            below 1 (0.5)
  --spectral-low HZ         band of the MDF/MNF (default the band-pass's,
  --spectral-high HZ        --bandpass-low and --bandpass-high)
  --no-spectral             skip MDF and MNF (what they cost:
                            docs/architecture.md, "Spectral stage of the
                            EMG summary")
  --fatigue                 per channel the trend of MDF and MNF over the
                            lifts: least-squares slope against lift number
                            (Hz/lift) and time (Hz/min) with its 95 % CI,
                            and the change from the first quarter of the
                            lifts to the last, in %
  A channel or lift without MDF/MNF (too short, sampled too slowly for the
  band) is named on stderr with the reason; the exit status stays 0.

Output:
  --json                    one JSON object: file, settings (spectral: the
                            Welch settings), channels[] with name, unit,
                            fs_hz, samples, peak, iemg, mdf_hz, mnf_hz
                            (null, and spectral_problem says why), lifts[]
                            (index, start_s, end_s, duration_s, peak, iemg,
                            mdf_hz, mnf_hz, spectral_problem), statistics
                            across lifts (mean, sd, 95 % CI), with --fatigue
                            fatigue (mdf and mnf: per_lift and per_minute
                            slope, ci95_low, ci95_high; quarter_change_pct;
                            the reason for each absent piece), and
                            skipped[] (name, reason))

Batch (several inputs, a directory or -): one row per file and channel on
stdout, in input order, each file's rows as soon as it and the files before
it are done:
  CSV (default)             a header, then file,channel,fs_hz,samples,peak,
                            iemg,lifts,unit,format,start_offset_s,
                            peak_time_s,lift_peak_mean,lift_peak_sd,
                            lift_iemg_mean,lift_iemg_sd,lift_duration_mean_s,
                            lift_duration_sd_s,iemg_cv,mdf_hz,mnf_hz;
                            every number in the
                            shortest text that reads back as the same double;
                            an absent value is empty
  --json                    JSON lines: per file and channel the object of
                            channels[] above plus "file" (--fatigue: with
                            its fatigue object; a CSV row has no room for it)
On stderr, as each file finishes: "[3/20] FILE: 2 channels, 0.41 s", the
channels it skipped and why, or "FAILED" and the reason; then one line
counting the files summarised and failed. A file that fails (unreadable, no
EMG channel, bad format) is skipped and the others go on; the exit status is
then 1 (0 when every file was summarised).)";

QByteArray readStdin()
{
    QFile in;
    if (!in.open(stdin, QIODevice::ReadOnly))
        return {};
    return in.readAll();
}

} // namespace

int runEmgSummary(const QStringList &args)
{
    const int cores = std::max(1, QThread::idealThreadCount());
    const QString usage = QString::fromUtf8(kUsage).arg(cores) + liftDetailUsage();
    if (args.contains(QStringLiteral("--help"))) {
        printText(usage);
        return ExitOk;
    }

    EmgSummaryOptions options;
    QStringList inputs;
    int jobs = cores;
    bool json = false;
    bool fatigue = false;
    try {
        const CommandLine cl(args,
                             emgSummaryValueOptions() << QStringLiteral("input") << QStringLiteral("jobs"),
                             emgSummaryFlags() << QStringLiteral("json") << QStringLiteral("fatigue"));
        if (!cl.positional().isEmpty())
            throw UsageError(QStringLiteral("unexpected argument '%1'").arg(cl.positional().first()));
        cl.requiredText("input");
        inputs = cl.values("input");
        for (const QString &input : inputs)
            if (input.isEmpty())
                throw UsageError(QStringLiteral("--input needs a file, a directory or -"));
        if (inputs.count(QStringLiteral("-")) > 1)
            throw UsageError(QStringLiteral("--input - given more than once (stdin is read once)"));
        options = parseEmgSummaryOptions(cl);
        jobs = cl.integer("jobs", cores, 1, 1024);
        json = cl.flag("json");
        fatigue = cl.flag("fatigue");
        if (fatigue && !options.spectral)
            throw UsageError(QStringLiteral("--fatigue needs MDF and MNF: drop --no-spectral"));
        if (fatigue && !json && isEmgSummaryBatch(inputs))
            throw UsageError(
                QStringLiteral("--fatigue in a batch needs --json (a CSV row has no room for the "
                               "trend)"));
    } catch (const UsageError &e) {
        return usageFailure(e.message(), usage);
    }

    std::optional<EmgFileSummariser> summariser;
    try {
        summariser.emplace(options);
    } catch (const std::invalid_argument &e) {
        return usageFailure(QString::fromUtf8(e.what()), usage);
    }

    if (isEmgSummaryBatch(inputs)) {
        const EmgSummaryInputs expanded =
            expandEmgSummaryInputs(inputs, inputs.contains(QStringLiteral("-")) ? readStdin() : QByteArray());
        for (const QString &problem : expanded.problems)
            runtimeFailure(problem);
        return EmgBatchSummary(*summariser, jobs, json, fatigue)
            .run(expanded.files, int(expanded.problems.size()));
    }

    const QString &input = inputs.first();
    try {
        const EmgFileSummary summary = summariser->summarise(input, std::size_t(jobs));
        if (json) {
            printJson(fileSummaryJson(input, summary, *summariser, fatigue));
        } else {
            printText(fileSummaryText(input, summary, *summariser, fatigue));
            // JSON carries the reasons in spectral_problem; the text table has only a "-".
            for (const QString &problem : fileSpectralProblems(summary))
                std::fprintf(stderr, "sare: warning: no MDF/MNF for %s\n", qPrintable(problem));
        }
        return ExitOk;
    } catch (const EmgSummaryFailure &e) {
        return runtimeFailure(e.message());
    }
}

} // namespace sare::cli
