#!/usr/bin/python3
"""Golden vectors for SARE Studio's EMG filters (tests/emg), made with SciPy.

Run once with Debian's SciPy (apt-get install python3-scipy; /usr/bin/python3):
    /usr/bin/python3 tests/data/emg/make_golden.py tests/data/emg
The tests read the outputs; they never need SciPy themselves.

Outputs
  butter_sos.csv    scipy.signal.butter(N, Wn, btype, fs=fs, output='sos') for a grid of
                    orders 1..10 x btypes x cut-offs x fs (1, 2, 10 kHz), and iirnotch rows
  sosfilt_zi.csv    scipy.signal.sosfilt_zi for some of those designs
  filter_cases.txt  sosfiltfilt / sosfilt / EMG-pipeline outputs for closed-form inputs
                    (the same generator as core/emg/SyntheticEmg.cpp); long outputs are
                    stored as a subsample: every 997th sample plus the first/last 300 (2000 from 100000 samples on)
All numbers are written with repr(), i.e. enough digits to round-trip a double.
"""
import math
import sys
import os

import numpy as np
import scipy
from scipy import signal

MASK64 = (1 << 64) - 1


def synthetic(n, fs, seed, offset, noise, burst_period, burst_floor, sines):
    """Exactly core/emg/SyntheticEmg.cpp (math.sin is the C library's sin, as std::sin)."""
    x = np.empty(n)
    state = seed
    pi = math.pi
    for i in range(n):
        state = (state * 6364136223846793005 + 1442695040888963407) & MASK64
        uniform = float(state >> 11) * 2.0 ** -53
        t = float(i) / fs
        value = offset
        for (a, f, phi) in sines:
            value += a * math.sin(2.0 * pi * f * t + phi)
        envelope = 1.0
        if burst_period > 0.0:
            b = math.sin(pi * t / burst_period)
            envelope = burst_floor + (1.0 - burst_floor) * (b * b)
        value += noise * envelope * (2.0 * uniform - 1.0)
        x[i] = value
    return x


def design(spec, fs):
    """spec: 'butter:band:order:low[:high]' or 'notch:f0:q'; returns an sos array."""
    parts = spec.split(':')
    if parts[0] == 'notch':
        b, a = signal.iirnotch(float(parts[1]), float(parts[2]), fs=fs)
        return np.array([np.concatenate((b, a))])
    band, order = parts[1], int(parts[2])
    wn = float(parts[3]) if band in ('lowpass', 'highpass') else [float(parts[3]), float(parts[4])]
    return signal.butter(order, wn, btype=band, fs=fs, output='sos')


def cascade(specs, fs):
    return np.vstack([design(s, fs) for s in specs.split(';')])


def subsample_indices(n):
    if n <= 1200:
        return list(range(n))
    edge = 2000 if n >= 100000 else 300
    keep = set(range(0, edge)) | set(range(n - edge, n)) | set(range(0, n, 997))
    return sorted(keep)


def rms(v):
    return float(np.sqrt(np.mean(np.square(v))))


def write_series(out, name, values):
    idx = subsample_indices(len(values))
    out.write('series %s %d %d\n' % (name, len(values), len(idx)))
    for i in idx:
        out.write('%d %r\n' % (i, float(values[i])))


def grid(out_dir):
    with open(os.path.join(out_dir, 'butter_sos.csv'), 'w') as f:
        f.write('# scipy %s numpy %s: scipy.signal.butter(N, Wn, btype, fs=fs, output="sos")\n'
                % (scipy.__version__, np.__version__))
        f.write('# notch rows: scipy.signal.iirnotch(f0 = low_hz, Q = high_hz, fs) as one section\n')
        f.write('order,band,low_hz,high_hz,fs_hz,section,b0,b1,b2,a0,a1,a2\n')
        for fs in (1000.0, 2000.0, 10000.0):
            single = [10.0, 123.4, 0.45 * fs]
            pairs = [(50.0, 400.0), (20.0, 0.45 * fs), (45.0, 55.0), (0.01 * fs, 0.02 * fs)]
            for order in range(1, 11):
                for band in ('lowpass', 'highpass', 'bandpass', 'bandstop'):
                    cuts = [(c, 0.0) for c in single] if band in ('lowpass', 'highpass') else pairs
                    for (lo, hi) in cuts:
                        wn = lo if band in ('lowpass', 'highpass') else [lo, hi]
                        sos = signal.butter(order, wn, btype=band, fs=fs, output='sos')
                        for s, row in enumerate(sos):
                            f.write('%d,%s,%r,%r,%r,%d,%s\n' % (order, band, lo, hi, fs, s,
                                                                 ','.join(repr(float(v)) for v in row)))
            for (f0, q) in ((50.0, 30.0), (60.0, 30.0), (50.0, 5.0), (0.3 * fs, 10.0)):
                b, a = signal.iirnotch(f0, q, fs=fs)
                row = np.concatenate((b, a))
                f.write('0,notch,%r,%r,%r,0,%s\n' % (f0, q, fs, ','.join(repr(float(v)) for v in row)))

    with open(os.path.join(out_dir, 'sosfilt_zi.csv'), 'w') as f:
        f.write('# scipy.signal.sosfilt_zi(scipy.signal.butter(...)) per section\n')
        f.write('spec,fs_hz,section,zi0,zi1\n')
        for fs in (1000.0, 10000.0):
            for spec in ('butter:bandpass:4:50:400', 'butter:lowpass:4:10', 'butter:highpass:3:20',
                         'butter:bandstop:5:45:55', 'butter:lowpass:7:123.4', 'notch:50:30'):
                zi = signal.sosfilt_zi(cascade(spec, fs))
                for s, row in enumerate(zi):
                    f.write('%s,%r,%d,%r,%r\n' % (spec, fs, s, float(row[0]), float(row[1])))


SIGNALS = {
    # name: (offset, noise, burst_period_s, burst_floor, sines)
    'emg': (0.3, 1.0, 2.0, 0.1, [(0.5, 50.0, 0.1), (2.0, 0.7, 1.0)]),
    'sines': (1.5, 0.05, 0.0, 0.1, [(1.0, 5.0, 0.0), (0.7, 120.0, 0.3), (0.2, 300.0, 2.0)]),
}


def signal_line(kind, n, seed):
    offset, noise, period, floor, sines = SIGNALS[kind]
    s = ','.join('%r:%r:%r' % sn for sn in sines) if sines else '-'
    return 'signal %d %d %r %r %r %r %s\n' % (n, seed, offset, noise, period, floor, s)


def make_input(kind, n, fs, seed):
    offset, noise, period, floor, sines = SIGNALS[kind]
    return synthetic(n, fs, seed, offset, noise, period, floor, sines)


def cases(out_dir):
    pipeline_bp = 'butter:bandpass:4:50:400'
    pipeline_env = 'butter:lowpass:4:10'
    items = []
    for fs in (1000.0, 2000.0, 10000.0):
        tag = '%dk' % int(fs / 1000)
        for spec in (pipeline_bp, pipeline_env, 'butter:highpass:3:20', 'butter:bandstop:5:45:55',
                     'butter:bandpass:10:20:%r' % (0.4 * fs), 'butter:lowpass:1:30',
                     pipeline_bp + ';notch:50:30'):
            pad = 3 * (2 * len(cascade(spec, fs)) + 1 - min((cascade(spec, fs)[:, 2] == 0).sum(),
                                                            (cascade(spec, fs)[:, 5] == 0).sum()))
            for n in (pad + 1, pad + 2, 1000, 4999):
                items.append(('filtfilt_%s_%s_n%d' % (tag, spec.replace(':', '-').replace(';', '+'), n),
                              'filtfilt', spec, fs, 'emg' if n % 2 else 'sines', n))
        items.append(('sosfilt_%s_bp4' % tag, 'sosfilt', pipeline_bp, fs, 'emg', 3000))
        items.append(('pipeline_%s' % tag, 'pipeline', pipeline_bp + '|' + pipeline_env, fs, 'emg', 20000))
    # Long recordings, stored as subsamples.
    items.append(('pipeline_10k_long', 'pipeline', pipeline_bp + '|' + pipeline_env, 10000.0, 'emg', 2000000))
    items.append(('filtfilt_2k_long', 'filtfilt', pipeline_bp, 2000.0, 'emg', 1000000))
    items.append(('filtfilt_1k_long', 'filtfilt', 'butter:highpass:3:20', 1000.0, 'sines', 1000000))

    with open(os.path.join(out_dir, 'filter_cases.txt'), 'w') as out:
        out.write('# scipy %s numpy %s; see make_golden.py for the format\n' % (scipy.__version__, np.__version__))
        for seed, (name, op, spec, fs, kind, n) in enumerate(items, start=1000):
            x = make_input(kind, n, fs, seed)
            out.write('case %s\nop %s\nfilter %s\nfs %r\n' % (name, op, spec, fs))
            out.write(signal_line(kind, n, seed))
            if op == 'filtfilt':
                y = signal.sosfiltfilt(cascade(spec, fs), x)
                out.write('rms %r\n' % rms(y))
                write_series(out, 'y', y)
            elif op == 'sosfilt':
                sos = cascade(spec, fs)
                y, zf = signal.sosfilt(sos, x, zi=signal.sosfilt_zi(sos) * x[0])
                out.write('rms %r\n' % rms(y))
                out.write('final_state %s\n' % ' '.join(repr(float(v)) for v in zf.ravel()))
                write_series(out, 'y', y)
            else:
                bp_spec, env_spec = spec.split('|')
                bp = signal.sosfiltfilt(cascade(bp_spec, fs), x)
                rect = np.abs(bp)
                env = signal.sosfiltfilt(cascade(env_spec, fs), rect)
                out.write('rms_bandpassed %r\nrms_envelope %r\n' % (rms(bp), rms(env)))
                out.write('iemg %r\n' % float(np.trapz(rect, dx=1.0 / fs)))
                k = int(np.argmax(env))
                out.write('peak %r %d\n' % (float(env[k]), k))
                write_series(out, 'bandpassed', bp)
                write_series(out, 'envelope', env)
            out.write('end\n')


if __name__ == '__main__':
    target = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    grid(target)
    cases(target)
