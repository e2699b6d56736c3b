#!/usr/bin/env python3
"""What MDF and MNF cost `sare emg summary`, and the same indices from SciPy.

Run (after building `sare`):

    cmake --build build/release --target bench_emg_fatigue_cost
or
    python3 benchmarks/emg_fatigue_cost.py --sare build/release/app/sare [--minutes 10] [--repeat 5]

Issue 24, part 4: the spectral stage may cost at most 30 % on top of `sare emg
summary` on a 10-minute, 2-channel, 10 kHz recording. This script writes such
a recording (bursty noise, a lift every 4 s, as emg_batch_vs_scipy.py writes
it) as CSV and as EDF+ (16-bit, 1 s records, an annotation signal), then per format, in one run and interleaved (so both
sides see the same machine load), times best of --repeat:
  - `sare emg summary --input FILE --json` (the users' path: spectra on);
  - the same with `--no-spectral`;
and prints the spectral stage's cost, wall and CPU (user + system), in % of
the summary without it. Then, in this one Python process, it times
scipy.signal.welch with the same settings (Hann window of 0.25 s, half
overlap, constant detrend, density) plus MDF and MNF over the same whole
channels and the same lifts (taken from sare's own JSON, so they are the same
samples), on the signal band-passed by scipy.signal.sosfiltfilt as
emg_summary_vs_scipy.py does (the filter is not timed), and checks that sare's
MDF and MNF equal SciPy's to 1e-9 relative.
Speed is never a test (DESIGN §11): this is a custom target, not a ctest.
"""

import argparse
import json
import os
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import emg_batch_vs_scipy as batch  # noqa: E402  (its recording writers and the analyst's readers)

WINDOW_S, OVERLAP, BAND = 0.25, 0.5, (50.0, 400.0)  # SpectralFatigueSettings' defaults


def write_csv(path, t, channels, rows_per_chunk=200000):
    """emg_batch_vs_scipy.write_csv in chunks: one format string for 6 M rows takes gigabytes."""
    with open(path, "w") as f:
        f.write("time_s,EMG 1 (mV),EMG 2 (mV)\n")
        for at in range(0, len(t), rows_per_chunk):
            part = [t[at:at + rows_per_chunk]] + [c[at:at + rows_per_chunk] for c in channels]
            flat = np.column_stack(part).ravel().tolist()
            f.write(("%.4f,%.6f,%.6f\n" * len(part[0])) % tuple(flat))


def write_edf_plus(path, channels):
    """EDF+C: emg_batch_vs_scipy.write_edf's signals and 1 s records plus the
    "EDF Annotations" signal each EDF+ record starts with (its time-keeping
    TAL "+<onset>" 0x14 0x14 0x00), as the PowerLab's EDF+ export carries."""
    fs, ns, n = batch.FS, len(channels) + 1, len(channels[0])
    records, tal_samples = n // fs, 16  # 32 bytes: room for "+599" and its separators
    field = batch.edf_field
    head = b"".join([field("0", 8), field("X X X X", 80), field("Startdate 01-JAN-2026 X X X", 80),
                     field("01.01.26", 8), field("00.00.00", 8), field(str(256 * (ns + 1)), 8),
                     field("EDF+C", 44), field(str(records), 8), field("1", 8), field(str(ns), 4)])
    emg = len(channels)
    columns = [["EMG %d" % (i + 1) for i in range(emg)] + ["EDF Annotations"],
               ["AgAgCl electrode"] * emg + [""], ["mV"] * emg + [""],
               [str(batch.PHYS_MIN)] * emg + ["-1"], [str(batch.PHYS_MAX)] * emg + ["1"],
               [str(batch.DIG_MIN)] * ns, [str(batch.DIG_MAX)] * ns,
               ["HP:0Hz LP:0Hz"] * emg + [""], [str(fs)] * emg + [str(tal_samples)], [""] * ns]
    for values, width in zip(columns, [16, 80, 8, 8, 8, 8, 8, 80, 8, 32]):
        head += b"".join(field(v, width) for v in values)
    scale = (batch.DIG_MAX - batch.DIG_MIN) / (batch.PHYS_MAX - batch.PHYS_MIN)
    digital = [np.clip(np.round((x[:records * fs] - batch.PHYS_MIN) * scale + batch.DIG_MIN),
                       batch.DIG_MIN, batch.DIG_MAX).astype("<i2").reshape(records, fs) for x in channels]
    tal = np.zeros((records, 2 * tal_samples), dtype=np.uint8)
    for r in range(records):
        text = b"+%d\x14\x14\x00" % r
        tal[r, :len(text)] = np.frombuffer(text, dtype=np.uint8)
    with open(path, "wb") as f:
        f.write(head)
        f.write(np.concatenate([d.view(np.uint8) for d in digital] + [tal], axis=1).tobytes())


def indices(x, fs, welch):
    """MDF and MNF as docs/architecture.md, "Spectral fatigue indices", defines them."""
    nperseg = int(np.floor(WINDOW_S * fs + 0.5))
    f, p = welch(x, fs=fs, window="hann", nperseg=nperseg, noverlap=int(np.floor(OVERLAP * nperseg)),
                 detrend="constant", scaling="density", return_onesided=True, average="mean")
    keep = (f >= BAND[0]) & (f <= BAND[1])
    f, p = f[keep], p[keep]
    c = np.cumsum(p)
    half = c[-1] / 2.0
    k = int(np.argmax(c >= half))
    mdf = f[0] if k == 0 else f[k - 1] + (half - c[k - 1]) / (c[k] - c[k - 1]) * (f[k] - f[k - 1])
    return float(mdf), float(np.sum(f * p) / np.sum(p))


def sare_lifts(channel, fs):
    """Each lift's sample range, as LiftWindow::fromSamples numbered it."""
    out = []
    for lift in channel["lifts"]:
        if lift.get("mdf_hz") is None:
            continue
        begin = int(round((lift["start_s"] - channel["start_offset_s"]) * fs))
        end = int(round((lift["end_s"] - channel["start_offset_s"]) * fs))
        out.append((lift["index"], begin, end, lift["mdf_hz"], lift["mnf_hz"]))
    return out


def scipy_side(path, summary, repeat, reader):
    """Best-of-repeat wall and CPU of welch + MDF/MNF over the channels and lifts, and the worst
    relative difference to sare's numbers."""
    from scipy.signal import butter, sosfiltfilt, welch
    fs, channels = reader(path)
    band = butter(4, [50.0, 400.0], btype="bandpass", fs=fs, output="sos")
    work = []  # (signal, its rate as sare read it, sare's mdf, sare's mnf)
    for ch in summary["channels"]:
        x = sosfiltfilt(band, channels[ch["name"]])
        work.append((x, ch["fs_hz"], ch["mdf_hz"], ch["mnf_hz"]))
        for _, begin, end, mdf, mnf in sare_lifts(ch, ch["fs_hz"]):
            work.append((x[begin:end], ch["fs_hz"], mdf, mnf))
    best_wall = best_cpu = float("inf")
    for _ in range(repeat):
        wall, cpu = time.perf_counter(), time.process_time()
        got = [indices(x, rate, welch) for x, rate, _, _ in work]
        best_wall = min(best_wall, time.perf_counter() - wall)
        best_cpu = min(best_cpu, time.process_time() - cpu)
    worst = 0.0
    for (_, _, mdf, mnf), (smdf, smnf) in zip(work, got):
        worst = max(worst, abs(mdf - smdf) / abs(smdf), abs(mnf - smnf) / abs(smnf))
    return best_wall, best_cpu, worst, len(work), sum(len(w[0]) for w in work)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sare", required=True, help="path of the built sare binary")
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--repeat", type=int, default=5, help="best of this many runs of each side")
    parser.add_argument("--workdir", default=None, help="where to put the recordings (default: a temporary dir)")
    args = parser.parse_args()
    try:
        import pandas  # noqa: F401
        import scipy  # noqa: F401
    except ImportError:
        sys.exit("pandas/SciPy not installed (apt-get install python3-scipy python3-pandas)")
    readers = {}
    exec(batch.ANALYST_SCRIPT, readers)  # defines read_csv, read_edf (not run: no __main__)

    with tempfile.TemporaryDirectory(dir=args.workdir) as tmp:
        n = int(round(args.minutes * 60.0 * batch.FS))
        t0 = time.perf_counter()
        t, channels = batch.signals(2024, n)
        paths = {"csv": os.path.join(tmp, "trial.csv"), "edf+": os.path.join(tmp, "trial.edf")}
        write_csv(paths["csv"], t, channels)
        write_edf_plus(paths["edf+"], channels)
        print("2 channels x %d samples at 10 kHz (%.1f min): CSV %.0f MB, EDF+ %.0f MB (written in %.0f s); "
              "%d cores [load %.1f]"
              % (n, args.minutes, os.path.getsize(paths["csv"]) / 1e6, os.path.getsize(paths["edf+"]) / 1e6,
                 time.perf_counter() - t0, os.cpu_count() or 1, os.getloadavg()[0]))
        print("%-4s %-34s %9s %9s" % ("", "", "wall s", "CPU s"))
        worst_all = 0.0
        for fmt, path in paths.items():
            base = [args.sare, "emg", "summary", "--input", path, "--json"]
            with_spectra, without = [], []
            for _ in range(args.repeat):  # interleaved: both see the same load
                with_spectra.append(batch.timed(base))
                without.append(batch.timed(base + ["--no-spectral"]))
            on_wall, on_cpu = min(r[0] for r in with_spectra), min(r[1] for r in with_spectra)
            off_wall, off_cpu = min(r[0] for r in without), min(r[1] for r in without)
            summary = json.loads(with_spectra[0][2])
            reader = readers["read_edf"] if fmt == "edf+" else readers["read_csv"]
            py_wall, py_cpu, worst, signals_n, samples = scipy_side(path, summary, args.repeat, reader)
            worst_all = max(worst_all, worst)
            lifts = sum(len(c["lifts"]) for c in summary["channels"])
            print("%-4s %-34s %9.3f %9.3f" % (fmt.upper(), "sare emg summary --no-spectral", off_wall, off_cpu))
            print("%-4s %-34s %9.3f %9.3f" % ("", "sare emg summary (MDF/MNF on)", on_wall, on_cpu))
            print("%-4s %-34s %9.3f %9.3f   = %+.1f %% wall, %+.1f %% CPU of the summary (goal <= 30 %%)"
                  % ("", "  the spectral stage", on_wall - off_wall, on_cpu - off_cpu,
                     100.0 * (on_wall - off_wall) / off_wall, 100.0 * (on_cpu - off_cpu) / off_cpu))
            print("%-4s %-34s %9.3f %9.3f   (%d signals: 2 channels + %d lifts, %.1f M samples; "
                  "%.1f ns/sample CPU)"
                  % ("", "  scipy.signal.welch + MDF/MNF", py_wall, py_cpu, signals_n, lifts, samples / 1e6,
                     1e9 * py_cpu / samples))
            print("%-4s MDF/MNF equal SciPy's: worst relative difference %.2g over %d signals [load %.1f]"
                  % ("", worst, signals_n, os.getloadavg()[0]))
        if worst_all > 1e-9:
            sys.exit("sare and SciPy disagree: relative difference %.3g > 1e-9" % worst_all)
    return 0


if __name__ == "__main__":
    sys.exit(main())
