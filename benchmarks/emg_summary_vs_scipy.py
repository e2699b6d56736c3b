#!/usr/bin/env python3
"""`sare emg summary` against the pandas + SciPy script an analyst would write.

Run (after building `sare`):

    cmake --build build/release --target bench_emg_summary_vs_scipy
or
    python3 benchmarks/emg_summary_vs_scipy.py --sare build/release/app/sare [--minutes 2] [--repeat 3]

It writes a CSV of 2 EMG channels at 10 kHz (default 2 minutes, ~35 MB, the
size of a lifting trial) to a temporary directory, then times, best of
--repeat wall-clock runs:
  - `sare emg summary --input FILE --json` as a process (import, pipeline,
    lifts, JSON: what a user runs), and `sare emg channels FILE` (the import
    alone) to show the import's share;
  - pandas.read_csv + scipy.signal.sosfiltfilt computing the same peak (max of
    the 10 Hz envelope of the rectified 50-400 Hz band-pass) and iEMG
    (trapezoid of the rectified signal), once in this process (imports not
    counted, the kindest reading for Python) and once as a `python3 -c`
    process (imports counted, as a user's script pays them).
It checks that both give the same peak and iEMG per channel (relative
difference <= 1e-9), and prints wall and CPU (user + system) times, the
ratios and each side's peak resident memory. On a shared machine the CPU
ratio is the steadier figure: wall time also counts other processes' turns. Without python3-scipy/python3-pandas only the sare side runs.
Speed is never a test (DESIGN §11): this is a custom target, not a ctest.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

FS = 10000.0

# The Python a user would write; run in-process and as its own process.
SCIPY_SCRIPT = r"""
import sys, json
import numpy as np, pandas as pd
from scipy.signal import butter, sosfiltfilt
from scipy.integrate import trapezoid
def summary(path):
    frame = pd.read_csv(path)
    t = frame.iloc[:, 0].to_numpy()
    fs = (len(t) - 1) / (t[-1] - t[0])
    band = butter(4, [50.0, 400.0], btype='bandpass', fs=fs, output='sos')
    low = butter(4, 10.0, btype='lowpass', fs=fs, output='sos')
    out = {}
    for name in frame.columns[1:]:
        rectified = np.abs(sosfiltfilt(band, frame[name].to_numpy()))
        envelope = sosfiltfilt(low, rectified)
        out[name] = {'peak': float(envelope.max()), 'iemg': float(trapezoid(rectified, dx=1.0 / fs))}
    return out
if __name__ == '__main__':
    print(json.dumps(summary(sys.argv[1])))
"""


def write_csv(path, minutes):
    """Two channels of bursty noise (lifts every 4 s) on a slow offset, in mV."""
    n = int(round(minutes * 60.0 * FS))
    state = [12345, 67890]
    rows = ["time_s,EMG 1 (mV),EMG 2 (mV)\n"]
    with open(path, "w") as f:
        for i in range(n):
            t = i / FS
            values = []
            for c in range(2):
                state[c] = (state[c] * 6364136223846793005 + 1442695040888963407) % (1 << 64)
                noise = 2.0 * (state[c] >> 11) / float(1 << 53) - 1.0
                burst = 1.0 if (t + 0.7 * c) % 4.0 < 1.5 else 0.03
                values.append(0.05 * math.sin(2 * math.pi * 0.3 * t) + burst * noise)
            rows.append("%.4f,%.6f,%.6f\n" % (t, values[0], values[1]))
            if len(rows) >= 100000:
                f.writelines(rows)
                rows = []
        f.writelines(rows)
    return n


def run_measured(argv, env=None):
    """Wall and CPU (user + system) seconds, stdout and peak RSS (MiB) of one
    child process, from wait4: its own figures, not those of earlier children."""
    with tempfile.TemporaryFile() as out:
        start = time.perf_counter()
        child = subprocess.Popen(argv, stdout=out, stderr=subprocess.PIPE, env=env)
        _, status, usage = os.wait4(child.pid, 0)
        seconds = time.perf_counter() - start
        err = child.stderr.read()
        child.stderr.close()
        code = os.waitstatus_to_exitcode(status)
        if code != 0:
            sys.exit("%s failed (%d): %s" % (argv[0], code, err.decode(errors="replace")))
        out.seek(0)
        return Run(seconds, usage.ru_utime + usage.ru_stime, out.read(), usage.ru_maxrss / 1024.0)


class Run:
    def __init__(self, wall, cpu, out=b"", rss=0.0):
        self.wall, self.cpu, self.out, self.rss = wall, cpu, out, rss


def best_of(runs):
    """Best wall and best CPU time (each its own minimum: on a shared machine
    other processes inflate wall time, and page-cache state varies), max RSS."""
    return Run(min(r.wall for r in runs), min(r.cpu for r in runs), runs[0].out, max(r.rss for r in runs))


def line(label, run, repeat, note=""):
    rss = ", peak RSS %.0f MiB" % run.rss if run.rss else ""
    # The machine's load beside each figure: wall times on a shared machine depend on it.
    load = " [load %.1f]" % os.getloadavg()[0]
    print("%-28s %6.3f s wall, %6.3f s CPU (best of %d)%s%s%s"
          % (label, run.wall, run.cpu, repeat, rss, note, load))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sare", required=True, help="path of the built sare binary")
    parser.add_argument("--minutes", type=float, default=2.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--workdir", default=None, help="where to put the CSV (default: a temporary dir)")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory(dir=args.workdir) as tmp:
        csv = os.path.join(tmp, "emg_2ch_10khz.csv")
        t0 = time.perf_counter()
        n = write_csv(csv, args.minutes)
        size_mb = os.path.getsize(csv) / 1e6
        print("CSV: 2 channels x %d samples at 10 kHz (%.1f min), %.1f MB (written in %.1f s)"
              % (n, args.minutes, size_mb, time.perf_counter() - t0))

        # --no-spectral: the script's pipeline computes no MDF/MNF (emg_fatigue_cost.py times those).
        summary = best_of([run_measured([args.sare, "emg", "summary", "--input", csv, "--json", "--no-spectral"])
                           for _ in range(args.repeat)])
        sare = {c["name"]: c for c in json.loads(summary.out)["channels"]}
        line("sare emg summary:", summary, args.repeat)
        # The import alone (read, list channels): how much of the summary it is.
        imported = best_of([run_measured([args.sare, "emg", "channels", csv, "--json"])
                            for _ in range(args.repeat)])
        line("  of which import (channels):", imported, args.repeat,
             " = %.0f %% of the summary's CPU" % (100.0 * imported.cpu / summary.cpu))

        try:
            import pandas  # noqa: F401
            import scipy  # noqa: F401
        except ImportError:
            print("pandas/SciPy not installed (apt-get install python3-scipy python3-pandas): no comparison")
            return 0

        namespace = {}
        exec(compile(SCIPY_SCRIPT, "scipy_summary", "exec"), namespace)
        in_process = []
        for _ in range(args.repeat):
            wall, cpu = time.perf_counter(), time.process_time()
            reference = namespace["summary"](csv)
            in_process.append(Run(time.perf_counter() - wall, time.process_time() - cpu))
        python = best_of(in_process)
        script = best_of([run_measured([sys.executable, "-c", SCIPY_SCRIPT, csv]) for _ in range(args.repeat)])
        line("pandas + SciPy in-process:", python, args.repeat, " (imports not counted)")
        line("pandas + SciPy as process:", script, args.repeat, " (imports counted)")

        worst = 0.0
        for name, ref in reference.items():
            got = sare.get(name.split(" (")[0]) or sare.get(name)
            if got is None:
                sys.exit("sare did not report channel %r (it reported %s)" % (name, sorted(sare)))
            for key in ("peak", "iemg"):
                rel = abs(got[key] - ref[key]) / abs(ref[key])
                worst = max(worst, rel)
                print("  %-12s %-4s sare %.12g  scipy %.12g  relative difference %.2g"
                      % (name, key, got[key], ref[key], rel))
        if worst > 1e-9:
            sys.exit("sare and SciPy disagree: relative difference %.3g > 1e-9" % worst)
        print("answers agree (max relative difference %.2g)" % worst)
        print("speed-up, wall: %.1fx vs in-process pandas+SciPy, %.1fx vs the script as a process"
              % (python.wall / summary.wall, script.wall / summary.wall))
        print("speed-up, CPU:  %.1fx vs in-process pandas+SciPy, %.1fx vs the script as a process (goal >= 8x)"
              % (python.cpu / summary.cpu, script.cpu / summary.cpu))
    return 0


if __name__ == "__main__":
    sys.exit(main())
