#!/usr/bin/env python3
"""A batch of recordings: `sare emg summary` on every core against pandas + SciPy.

Run (after building `sare`):

    cmake --build build/release --target bench_emg_batch_vs_scipy
or
    python3 benchmarks/emg_batch_vs_scipy.py --sare build/release/app/sare [--files 20] [--minutes 2] [--repeat 1]

It writes --files recordings of 2 EMG channels at 10 kHz (default 20 of 2
minutes, the size of a lifting trial each) to a temporary directory, once as
CSV (time_s and two channels, as emg_summary_vs_scipy.py writes) and once as
EDF (the same samples as 16-bit integers, 1 s data records, written by this
script: no `sare` command writes EDF from samples). Then, in this one run and
per format, it times wall clock, as a user would wait for it:
  - `sare emg summary --input DIR --jobs CORES` (one process, all inputs);
  - the pandas + SciPy pipeline of emg_summary_vs_scipy.py (read, band-pass
    50-400 Hz sosfiltfilt, rectify, 10 Hz envelope, peak, trapezoid iEMG per
    channel) over the files one after the other in one `python3` process;
  - the same Python over all cores with concurrent.futures.ProcessPoolExecutor.
EDF is read in Python with numpy from the data records (no MNE or pyedflib:
neither is installed on the build machine), the reading an analyst without
them would write. It checks that all three give the same peak and iEMG per
file and channel (relative difference <= 1e-9) and prints the seconds and the
speed-up ratios of wall time (goal: >= 15x the single process, >= 8x the
process pool), and CPU time (user + system) beside it: on a shared machine
wall time also counts other processes' turns.
Speed is never a test (DESIGN §11): this is a custom target, not a ctest.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

FS = 10000
PHYS_MIN, PHYS_MAX, DIG_MIN, DIG_MAX = -2.0, 2.0, -32768, 32767

# The Python an analyst would write for a folder of recordings; argv: jobs, paths.
ANALYST_SCRIPT = r"""
import sys, json
import numpy as np, pandas as pd
from concurrent.futures import ProcessPoolExecutor
from scipy.signal import butter, sosfiltfilt
from scipy.integrate import trapezoid

def read_csv(path):
    frame = pd.read_csv(path)
    t = frame.iloc[:, 0].to_numpy()
    fs = (len(t) - 1) / (t[-1] - t[0])
    return fs, {name.split(' (')[0]: frame[name].to_numpy() for name in frame.columns[1:]}

def field(head, at, width):
    return head[at:at + width].decode('ascii').strip()

def read_edf(path):
    with open(path, 'rb') as f:
        data = f.read()
    ns = int(field(data, 252, 4))
    records, duration = int(field(data, 236, 8)), float(field(data, 244, 8))
    base = 256
    def column(k, width):
        return [field(data, base + ns * sum(w for w in widths[:k]) + i * width, width) for i in range(ns)]
    widths = [16, 80, 8, 8, 8, 8, 8, 80, 8, 32]
    labels = column(0, 16)
    pmin, pmax = [float(v) for v in column(3, 8)], [float(v) for v in column(4, 8)]
    dmin, dmax = [float(v) for v in column(5, 8)], [float(v) for v in column(6, 8)]
    per_record = [int(v) for v in column(8, 8)]
    digital = np.frombuffer(data, dtype='<i2', offset=base + 256 * ns).reshape(records, sum(per_record))
    channels, at = {}, 0
    for i in range(ns):
        d = digital[:, at:at + per_record[i]].reshape(-1).astype(np.float64)
        at += per_record[i]
        scale = (pmax[i] - pmin[i]) / (dmax[i] - dmin[i])
        channels[labels[i]] = scale * (pmax[i] / scale - dmax[i] + d)
    return per_record[0] / duration, channels

def summary(path):
    fs, channels = read_edf(path) if path.lower().endswith('.edf') else read_csv(path)
    band = butter(4, [50.0, 400.0], btype='bandpass', fs=fs, output='sos')
    low = butter(4, 10.0, btype='lowpass', fs=fs, output='sos')
    out = {}
    for name, x in channels.items():
        rectified = np.abs(sosfiltfilt(band, x))
        envelope = sosfiltfilt(low, rectified)
        out[name] = {'peak': float(envelope.max()), 'iemg': float(trapezoid(rectified, dx=1.0 / fs))}
    return path, out

if __name__ == '__main__':
    jobs, paths = int(sys.argv[1]), sys.argv[2:]
    if jobs == 1:
        results = [summary(p) for p in paths]
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            results = list(pool.map(summary, paths))
    print(json.dumps(dict(results)))
"""


def signals(seed, n):
    """Two channels of bursty noise (lifts every 4 s) on a slow offset, in mV."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / float(FS)
    out = []
    for c in range(2):
        burst = np.where((t + 0.7 * c) % 4.0 < 1.5, 1.0, 0.03)
        out.append(0.05 * np.sin(2 * np.pi * 0.3 * t) + burst * rng.uniform(-1.0, 1.0, n))
    return t, out


def write_csv(path, t, channels):
    flat = np.column_stack([t] + channels).ravel().tolist()
    with open(path, "w") as f:
        f.write("time_s,EMG 1 (mV),EMG 2 (mV)\n")
        f.write(("%.4f,%.6f,%.6f\n" * len(t)) % tuple(flat))


def edf_field(text, width):
    return ("%-*s" % (width, text))[:width].encode("ascii")


def write_edf(path, channels):
    """EDF (not EDF+): 1 s records, 16-bit samples over +-2 mV."""
    ns, n = len(channels), len(channels[0])
    records = n // FS
    head = b"".join([edf_field("0", 8), edf_field("X X X X", 80), edf_field("Startdate 01-JAN-2026 X X X", 80),
                     edf_field("01.01.26", 8), edf_field("00.00.00", 8), edf_field(str(256 * (ns + 1)), 8),
                     edf_field("", 44), edf_field(str(records), 8), edf_field("1", 8), edf_field(str(ns), 4)])
    columns = [["EMG %d" % (i + 1) for i in range(ns)], ["AgAgCl electrode"] * ns, ["mV"] * ns,
               [str(PHYS_MIN)] * ns, [str(PHYS_MAX)] * ns, [str(DIG_MIN)] * ns, [str(DIG_MAX)] * ns,
               ["HP:0Hz LP:0Hz"] * ns, [str(FS)] * ns, [""] * ns]
    widths = [16, 80, 8, 8, 8, 8, 8, 80, 8, 32]
    for values, width in zip(columns, widths):
        head += b"".join(edf_field(v, width) for v in values)
    scale = (DIG_MAX - DIG_MIN) / (PHYS_MAX - PHYS_MIN)
    digital = [np.clip(np.round((x[:records * FS] - PHYS_MIN) * scale + DIG_MIN), DIG_MIN, DIG_MAX)
               .astype("<i2").reshape(records, FS) for x in channels]
    with open(path, "wb") as f:
        f.write(head)
        f.write(np.concatenate(digital, axis=1).tobytes())


def timed(argv):
    """Wall seconds, CPU seconds (user + system, with the process pool's
    workers: wait4 counts waited-for descendants) and stdout of one child."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        child = subprocess.Popen(argv, stdout=out, stderr=err)
        _, status, usage = os.wait4(child.pid, 0)
        seconds = time.perf_counter() - start
        code = os.waitstatus_to_exitcode(status)
        if code != 0:
            err.seek(0)
            sys.exit("%s failed (%d): %s" % (argv[0], code, err.read().decode(errors="replace")))
        out.seek(0)
        return seconds, usage.ru_utime + usage.ru_stime, out.read()


def best(argvs, repeat):
    """Best wall and best CPU time of `repeat` runs (each its own minimum: other
    processes on a shared machine only ever add to them)."""
    runs = [timed(argvs) for _ in range(repeat)]
    return min(r[0] for r in runs), min(r[1] for r in runs), runs[0][2]


def sare_results(out):
    """{path: {channel: {peak, iemg}}} from the batch's CSV rows."""
    lines = out.decode().splitlines()
    header = lines[0].split(",")
    col = {name: header.index(name) for name in ("file", "channel", "peak", "iemg")}
    results = {}
    for line in lines[1:]:
        f = line.split(",")
        results.setdefault(f[col["file"]], {})[f[col["channel"]]] = {
            "peak": float(f[col["peak"]]), "iemg": float(f[col["iemg"]])}
    return results


def worst_difference(a, b, what):
    if sorted(a) != sorted(b):
        sys.exit("%s: different files (%d against %d)" % (what, len(a), len(b)))
    worst = 0.0
    for path, channels in a.items():
        for name, values in channels.items():
            other = b[path].get(name)
            if other is None:
                sys.exit("%s: %s has no channel %r" % (what, path, name))
            for key in ("peak", "iemg"):
                worst = max(worst, abs(values[key] - other[key]) / abs(other[key]))
    return worst


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sare", required=True, help="path of the built sare binary")
    parser.add_argument("--files", type=int, default=20)
    parser.add_argument("--minutes", type=float, default=2.0)
    parser.add_argument("--repeat", type=int, default=1, help="best of this many runs of each side")
    parser.add_argument("--workdir", default=None, help="where to put the recordings (default: a temporary dir)")
    args = parser.parse_args()
    try:
        import pandas  # noqa: F401
        import scipy  # noqa: F401
    except ImportError:
        sys.exit("pandas/SciPy not installed (apt-get install python3-scipy python3-pandas)")
    cores = os.cpu_count() or 1

    with tempfile.TemporaryDirectory(dir=args.workdir) as tmp:
        script = os.path.join(tmp, "analyst.py")
        with open(script, "w") as f:
            f.write(ANALYST_SCRIPT)
        n = int(round(args.minutes * 60.0 * FS))
        t0 = time.perf_counter()
        dirs = {"csv": os.path.join(tmp, "csv"), "edf": os.path.join(tmp, "edf")}
        for d in dirs.values():
            os.mkdir(d)
        for k in range(args.files):
            t, channels = signals(1000 + k, n)
            write_csv(os.path.join(dirs["csv"], "trial%02d.csv" % k), t, channels)
            write_edf(os.path.join(dirs["edf"], "trial%02d.edf" % k), channels)
        print("%d recordings x 2 channels x %d samples at 10 kHz (%.1f min): CSV %.0f MB, EDF %.0f MB "
              "(written in %.0f s); %d cores [load %.1f]"
              % (args.files, n, args.minutes,
                 sum(os.path.getsize(os.path.join(dirs["csv"], p)) for p in os.listdir(dirs["csv"])) / 1e6,
                 sum(os.path.getsize(os.path.join(dirs["edf"], p)) for p in os.listdir(dirs["edf"])) / 1e6,
                 time.perf_counter() - t0, cores, os.getloadavg()[0]))

        goals_met = True
        for fmt, d in dirs.items():
            paths = sorted(os.path.join(d, p) for p in os.listdir(d))
            # --no-spectral: the Python side computes no MDF/MNF (emg_fatigue_cost.py times those).
            sare_s, sare_cpu, out = best([args.sare, "emg", "summary", "--input", d, "--jobs", str(cores), "--no-spectral"],
                                         args.repeat)
            one_s, one_cpu, one_out = best([sys.executable, script, "1"] + paths, args.repeat)
            pool_s, pool_cpu, pool_out = best([sys.executable, script, str(cores)] + paths, args.repeat)
            sare, one, pool = sare_results(out), json.loads(one_out), json.loads(pool_out)
            worst = max(worst_difference(sare, one, fmt + " sare vs Python"),
                        worst_difference(pool, one, fmt + " pool vs Python"))
            if worst > 1e-9:
                sys.exit("%s: sare and SciPy disagree: relative difference %.3g > 1e-9" % (fmt, worst))
            print("%s: sare emg summary --jobs %d      %7.2f s wall %7.2f s CPU"
                  % (fmt.upper(), cores, sare_s, sare_cpu))
            print("%s: pandas + SciPy, one process     %7.2f s wall %7.2f s CPU  -> sare %.1fx faster "
                  "(goal >= 15x; CPU %.1fx)" % (fmt.upper(), one_s, one_cpu, one_s / sare_s, one_cpu / sare_cpu))
            print("%s: pandas + SciPy, %d-process pool  %7.2f s wall %7.2f s CPU  -> sare %.1fx faster "
                  "(goal >= 8x; CPU %.1fx)"
                  % (fmt.upper(), cores, pool_s, pool_cpu, pool_s / sare_s, pool_cpu / sare_cpu))
            print("%s: answers agree, %d files x 2 channels, max relative difference %.2g [load %.1f]"
                  % (fmt.upper(), len(paths), worst, os.getloadavg()[0]))
            goals_met = goals_met and one_s / sare_s >= 15 and pool_s / sare_s >= 8
        print("goals %s" % ("met" if goals_met else "NOT met"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
