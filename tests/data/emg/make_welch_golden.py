#!/usr/bin/python3
"""Golden values for SARE Studio's Welch PSD and spectral fatigue indices
(core/emg/WelchPsd, core/emg/SpectralFatigue; tests/emg/tst_welchpsd,
tst_spectralfatigue), made with SciPy.

Run once with Debian's SciPy (/usr/bin/python3, python3-scipy 1.10.1) and a built `sare`:
    /usr/bin/python3 tests/data/emg/make_welch_golden.py tests/data/emg build/release/app/sare
The tests read the outputs; they never need SciPy themselves.

Outputs
  welch_cases.txt        per case: scipy.signal.welch(x, fs, window='hann', nperseg, noverlap,
                         detrend='constant', scaling='density', return_onesided=True,
                         average='mean'), every bin, and MDF/MNF/band power over the band
                         (issue 24's definitions, below). Inputs are either stored sample by
                         sample (noise) or a formula both sides evaluate:
                         x[i] = offset + sum a sin(2 pi f i / fs + phi).
  labchart_emg_cut.csv   20 s of the EMG channel of tests/data/labchart/labchart_file.example.txt
                         (a real recording, 100 Hz; SOURCE.txt there), first block, as time_s,EMG
  labchart_emg_fatigue.txt  SciPy's indices on `sare emg filter`'s band-passed column of that cut
                         (band-pass 5-45 Hz: the 100 Hz rate allows no 50-400 Hz band)
All numbers are written with repr(), i.e. enough digits to round-trip a double.
"""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import scipy
from scipy import signal


def nperseg_of(window_s, fs):
    # C++ std::llround: half-way cases away from zero (Python's round() would go to even).
    return int(math.floor(window_s * fs + 0.5))


def indices(f, p, lo, hi):
    band = (f >= lo) & (f <= hi)
    fb, pb = f[band], p[band]
    total = float(np.sum(pb))
    mnf = float(np.sum(fb * pb)) / total
    c = np.cumsum(pb)
    half = c[-1] / 2.0
    k = int(np.argmax(c >= half))
    if k == 0:
        mdf = float(fb[0])
    else:
        mdf = float(fb[k - 1] + (half - c[k - 1]) / (c[k] - c[k - 1]) * (fb[k] - fb[k - 1]))
    return mdf, mnf, total * (f[1] - f[0]), int(band.sum())


def welch(x, fs, window_s, overlap):
    n = nperseg_of(window_s, fs)
    v = int(math.floor(overlap * n))
    f, p = signal.welch(x, fs, window='hann', nperseg=n, noverlap=v, detrend='constant',
                        scaling='density', return_onesided=True, average='mean')
    return n, v, f, p


def formula(n, fs, offset, sines):
    i = np.arange(n, dtype=float)
    x = np.full(n, offset)
    for (a, f, phi) in sines:
        x = x + a * np.sin(2.0 * math.pi * f * i / fs + phi)
    return x


def noise(n, seed, offset=0.0):
    return offset + np.random.default_rng(seed).standard_normal(n)


# name, fs, window_s, overlap, band, input
IN_OUT_SINES = [(1.0, 120.0, 0.3), (0.5, 333.3, 1.0), (2.0, 20.0, 0.0), (0.8, 450.0, 2.0)]
CASES = [
    ('noise_10k_one_window', 10000.0, 0.25, 0.5, (50.0, 400.0), ('noise', 2500, 1, 0.0)),
    ('noise_2k_2.7_windows', 2000.0, 0.25, 0.5, (50.0, 400.0), ('noise', 1350, 2, 0.0)),
    ('noise_dc_1k_2.7_windows', 1000.0, 0.25, 0.5, (50.0, 400.0), ('noise', 675, 3, 3.25)),
    ('sines_1000.5_odd_rate', 1000.5, 0.25, 0.5, (50.0, 400.0), ('formula', 1800, 0.75, IN_OUT_SINES)),
    ('noise_2004_odd_nperseg', 2004.0, 0.25, 0.5, (50.0, 400.0), ('noise', 2300, 4, -1.5)),
    ('sines_dc_10k_long', 10000.0, 0.25, 0.5, (50.0, 400.0),
     ('formula', 600000, 1.5, [(1.0, 87.3, 0.2), (0.6, 250.0, 1.1), (0.3, 390.0, 0.0),
                               (2.0, 10.0, 0.5), (1.0, 800.0, 0.7)])),
    ('sines_2k_options', 2000.0, 0.1, 0.25, (20.0, 450.0), ('formula', 5000, -0.5, IN_OUT_SINES)),
    ('noise_1k_overlap_0.75_odd', 1000.0, 0.201, 0.75, (50.0, 400.0), ('noise', 1000, 5, 0.0)),
]


def cases(out_dir):
    with open(os.path.join(out_dir, 'welch_cases.txt'), 'w') as out:
        out.write('# scipy %s numpy %s; see make_welch_golden.py for the format\n'
                  % (scipy.__version__, np.__version__))
        for name, fs, window_s, overlap, (lo, hi), spec in CASES:
            if spec[0] == 'noise':
                x = noise(spec[1], spec[2], spec[3])
            else:
                x = formula(spec[1], fs, spec[2], spec[3])
            n, v, f, p = welch(x, fs, window_s, overlap)
            mdf, mnf, power, bins = indices(f, p, lo, hi)
            out.write('case %s\nfs %r\nwindow_s %r\noverlap %r\nnperseg %d\nnoverlap %d\nband %r %r\n'
                      % (name, fs, window_s, overlap, n, v, lo, hi))
            if spec[0] == 'noise':
                out.write('samples %d\n' % len(x))
                out.write(''.join('%r\n' % float(s) for s in x))
            else:
                out.write('formula %d %r %s\n' % (spec[1], spec[2], ','.join('%r:%r:%r' % s for s in spec[3])))
            out.write('segments %d\nmdf %r\nmnf %r\nband_power %r\nband_bins %d\n' % (
                (len(x) - n) // (n - v) + 1, mdf, mnf, power, bins))
            out.write('psd %d\n' % len(p))
            out.write(''.join('%r\n' % float(s) for s in p))
            out.write('end\n')


def real_recording(out_dir, sare):
    source = os.path.join(out_dir, '..', 'labchart', 'labchart_file.example.txt')
    with open(source, newline='') as f:
        rows = f.read().split('\r\n')[9:9 + 2000]  # the first block's first 20 s
    cut = os.path.join(out_dir, 'labchart_emg_cut.csv')
    with open(cut, 'w') as f:
        f.write('time_s,EMG\n')
        for r in rows:
            c = r.split('\t')
            f.write('%s,%s\n' % (c[0], c[3]))
    with tempfile.TemporaryDirectory() as tmp:
        stages = os.path.join(tmp, 'stages.csv')
        run = subprocess.run([sare, 'emg', 'filter', '--input', cut, '--bandpass-low', '5',
                              '--bandpass-high', '45', '--output', stages, '--json'],
                             check=True, capture_output=True, text=True)
        import json
        fs = float(json.loads(run.stdout)['fs_hz'])
        bp = np.loadtxt(stages, delimiter=',', skiprows=1, usecols=2)
    window_s, overlap, lo, hi = 1.0, 0.5, 5.0, 45.0
    n, v, f, p = welch(bp, fs, window_s, overlap)
    mdf, mnf, power, bins = indices(f, p, lo, hi)
    with open(os.path.join(out_dir, 'labchart_emg_fatigue.txt'), 'w') as out:
        out.write('# scipy %s numpy %s: scipy.signal.welch on `sare emg filter --bandpass-low 5 '
                  '--bandpass-high 45`\'s bandpassed column of labchart_emg_cut.csv\n'
                  % (scipy.__version__, np.__version__))
        out.write('fs %r\nbandpass 5.0 45.0\nwindow_s %r\noverlap %r\nband %r %r\nnperseg %d\nnoverlap %d\n'
                  % (fs, window_s, overlap, lo, hi, n, v))
        out.write('segments %d\nmdf %r\nmnf %r\nband_power %r\nband_bins %d\n'
                  % ((len(bp) - n) // (n - v) + 1, mdf, mnf, power, bins))
        out.write('bandpassed_rms %r\n' % float(np.sqrt(np.mean(bp * bp))))


if __name__ == '__main__':
    target = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    cases(target)
    if len(sys.argv) > 2:
        real_recording(target, sys.argv[2])
