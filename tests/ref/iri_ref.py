#!/usr/bin/env python3
"""iri_ref.py - the IRI of real and synthetic surveys by an independent
implementation of ASTM E1926 (scipy.linalg.expm for the Golden Car's
transition matrices, numpy for the rest), for tests/unit/test_iri.c.

Run once:  python3 tests/ref/iri_ref.py > tests/ref/iri_ref.txt
(Debian python3-scipy).  Each line: file, track, first x, last x (m), IRI
(m/km).  Conventions as pave's iri.h states them: the slope over the first
11 m starts the filter; the 250 mm moving average is the slope
(y(x + 0.25) - y(x))/0.25 with y(x + 0.25) interpolated linearly (no
smoothing when dx >= 0.25 m); IRI = 1000 mean |z1 - z3| over the steps.
"""
import numpy as np
from scipy.linalg import expm, solve

K1, K2, C, MU, V = 653.0, 63.3, 6.0, 0.15, 80 / 3.6


def matrices(dx):
    A = np.array([[0, 1, 0, 0], [-K2, -C, K2, C], [0, 0, 0, 1],
                  [K2 / MU, C / MU, -(K1 + K2) / MU, -C / MU]])
    B = np.array([0, 0, 0, K1 / MU])
    S = expm(A * dx / V)
    P = solve(A, (S - np.eye(4)) @ B)
    return S, P


def iri(y, dx):
    S, P = matrices(dx)
    n = len(y)
    x = np.arange(n) * dx
    if dx < 0.25 * (1 - 1e-9):
        b = 0.25
        xs = x + b
        keep = xs <= x[-1] + 1e-9 * dx
        yb = np.interp(xs[keep], x, y)
        s = (yb - y[:len(yb)]) / b
    else:
        s = np.diff(y) / dx
    L = min(11.0, x[-1])
    z = np.array([1, 0, 1, 0]) * (np.interp(L, x, y) - y[0]) / L
    acc = 0.0
    for si in s:
        z = S @ z + P * si
        acc += abs(z[0] - z[2])
    return 1000 * acc / len(s)


def main():
    print("# file track x0 x1 iri_m_per_km -- scipy expm + numpy")
    d = np.loadtxt("data/surveys/sorel_profile_1.txt")
    dx = d[1, 0] - d[0, 0]
    print("sorel_profile_1.txt z %.4f %.4f %.12g"
          % (d[0, 0], d[-1, 0], iri(d[:, 1], dx)))
    rows = [l for l in open("data/surveys/demo_two_track.csv")
            if l[0] not in "#x"]
    d = np.array([[float(v) for v in l.split(",")] for l in rows])
    dx = 0.1
    for t, name in ((1, "left"), (2, "right")):
        print("demo_two_track.csv %s %.4f %.4f %.12g"
              % (name, d[0, 0], d[-1, 0], iri(d[:, t] / 1000, dx)))
    hri = iri((d[:, 1] + d[:, 2]) / 2000, dx)
    print("demo_two_track.csv hri %.4f %.4f %.12g" % (d[0, 0], d[-1, 0], hri))


main()
