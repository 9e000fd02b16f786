#!/usr/bin/python3
"""Reference spectra for tests/unit/test_spectrum.c, from scipy.signal.

Usage:  /usr/bin/python3 tests/ref/spectrum_ref.py [OUTPUT]
(default OUTPUT: tests/ref/spectrum_ref.txt beside this script).

Needs Debian's python3-scipy and python3-numpy.  Run once; the test reads
the file and needs no Python.

Input data: two tracks x, y made by a formula that C reproduces exactly
(integer LCG, then double additions and multiplications only):

    u_{k+1} = (1103515245 u_k + 12345) mod 2^31,  e_k = u_k / 2^31 - 0.5
    x_k = 0.9 x_{k-1} + e_k            (stream seeded u_0 = 1972)
    z_k = 0.5 z_{k-1} + f_k            (stream seeded u_0 = 4242)
    y_k = 0.6 x_{k-2} + z_k            (x_{-1} = x_{-2} = 0, z_{-1} = 0)

so y is coherent with x, delayed by two samples (a non-zero quad-spectrum).
Spacing dx = 0.1 m, so fs = 10 samples/m.

Sections of the output, each a line "@ KIND key=value ..." then one value
per line (%.17e; csd lines hold real and imaginary parts):
  input      x_0, x_1, x_{N-1}, y_{N-1} and the sums of x and y, so the
             test can check it regenerated the same series
  welch      scipy.signal.welch(x[:n], fs, window, nperseg, noverlap)
  csd        scipy.signal.csd(x[:n], y[:n], ...)           (conj(X) Y)
  coherence  scipy.signal.coherence(x[:n], y[:n], ...)
  periodogram scipy.signal.periodogram(x[:n], fs)           (boxcar)
  bt, btcross  Blackman-Tukey by the formulas of thesis A2.6, A2.12,
             A2.13 written out here in numpy (an implementation
             independent of pave's): auto spectrum of x; co- and
             quad-spectrum of x and y.
All scipy calls use detrend='constant', scaling='density', one-sided.
"""

import os
import sys

import numpy as np
import scipy.signal as sig

DX = 0.1
FS = 1.0 / DX
N = 5000


def lcg(seed, n):
    u = seed
    out = np.empty(n)
    for k in range(n):
        out[k] = u / 2147483648.0 - 0.5
        u = (1103515245 * u + 12345) % 2147483648
    return out


def series(n):
    e = lcg(1972, n)
    f = lcg(4242, n)
    x = np.empty(n)
    z = np.empty(n)
    xp = zp = 0.0
    for k in range(n):
        xp = 0.9 * xp + e[k]
        zp = 0.5 * zp + f[k]
        x[k] = xp
        z[k] = zp
    y = np.empty(n)
    for k in range(n):
        y[k] = 0.6 * (x[k - 2] if k >= 2 else 0.0) + z[k]
    return x, y


def bt_reference(x, y, m, dx):
    """A2.6 (divide by N - r, mean removed), A2.12 and A2.13 directly."""
    n = len(x)
    x = x - x.mean()
    y = y - y.mean()

    def cross(a, b, r):       # sum a_k b_{k+r} / (N - |r|)
        if r >= 0:
            return np.dot(a[:n - r], b[r:]) / (n - r)
        return np.dot(b[:n + r], a[-r:]) / (n + r)

    rp = np.array([cross(x, y, r) for r in range(m + 1)])
    rn = np.array([cross(x, y, -r) for r in range(m + 1)])
    ra = np.array([cross(x, x, r) for r in range(m + 1)])
    k = np.arange(1, m)

    def rough(p, q):
        out = np.empty(m + 1, dtype=complex)
        for r in range(m + 1):
            b = np.pi * k * r / m
            out[r] = (p[0] + np.sum(p[1:m] * np.exp(-1j * b))
                      + np.sum(q[1:m] * np.exp(1j * b))
                      + (-1) ** r * 0.5 * (p[m] + q[m]))
        return 2 * dx * out

    def smooth(j):
        out = np.empty_like(j)
        for r in range(m + 1):
            lo = j[r - 1] if r > 0 else np.conj(j[1])
            hi = j[r + 1] if r < m else np.conj(j[m - 1])
            out[r] = 0.23 * lo + 0.54 * j[r] + 0.23 * hi
        return out

    return smooth(rough(ra, ra)).real, smooth(rough(rp, rn))


def emit(out, head, values):
    out.append("@ " + head)
    for v in values:
        if np.iscomplexobj(v) or isinstance(v, complex):
            out.append("%.17e %.17e" % (v.real, v.imag))
        else:
            out.append("%.17e" % v)


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    path = argv[0] if argv else os.path.join(here, "spectrum_ref.txt")
    x, y = series(N)
    out = ["# made by tests/ref/spectrum_ref.py with scipy %s, numpy %s"
           % (__import__("scipy").__version__, np.__version__),
           "# inputs: see the script; dx = %g m" % DX]
    emit(out, "input n=%d (x_0, x_1, x_last, y_last, sum x, sum y)" % N,
         [x[0], x[1], x[-1], y[-1], float(np.sum(x)), float(np.sum(y))])
    cases = [(5000, "hann", 512, 256), (5000, "hamming", 300, 100),
             (4999, "boxcar", 257, 0), (3001, "hann", 1000, 999)]
    for n, win, L, ov in cases:
        head = "n=%d window=%s segment=%d overlap=%d" % (n, win, L, ov)
        f, p = sig.welch(x[:n], FS, window=win, nperseg=L, noverlap=ov)
        emit(out, "welch " + head, p)
        f, p = sig.csd(x[:n], y[:n], FS, window=win, nperseg=L,
                       noverlap=ov)
        emit(out, "csd " + head, p)
        f, p = sig.coherence(x[:n], y[:n], FS, window=win, nperseg=L,
                             noverlap=ov)
        emit(out, "coherence " + head, p)
    for n in (1000, 999):
        f, p = sig.periodogram(x[:n], FS)
        emit(out, "periodogram n=%d" % n, p)
    for n, m in ((2000, 100), (777, 64)):
        ja, jc = bt_reference(x[:n], y[:n], m, DX)
        emit(out, "bt n=%d lags=%d" % (n, m), ja)
        emit(out, "btcross n=%d lags=%d" % (n, m), jc)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="ascii", newline="\n") as fh:
        fh.write("\n".join(out) + "\n")
    os.replace(tmp, path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
