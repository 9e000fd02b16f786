#!/usr/bin/env python3
"""spectral_ref.py - spectral moments and fatigue damage rates of a few
one-sided PSDs by an independent implementation of the narrow-band
(Rice/Miles), Wirsching-Light (1980), Dirlik (1985), Tovo-Benasciutti
(2005) and Zhao-Baker (1992) closed forms, for tests/unit/test_spectral.c.

Run once (Debian python3-numpy):
    /usr/bin/python3 tests/ref/spectral_ref.py > tests/ref/spectral_ref.txt
Moments integrate f^j times G linear between rows by the antiderivative
of f^j (g0 + s f) on each interval; every rate is per second on N S^k = C
with S the amplitude and C = 1.  Format: "@ NAME rows" then "f G" a line,
"@ NAME moments" then m0 m0.75 m1 m1.5 m2 m4, then "@ NAME k" with one
line "k nb wl dirlik tb zb" a k.
"""
from math import gamma, sqrt, exp, pi
import numpy as np


def moment(f, G, j):
    total = 0.0
    for a, b, ga, gb in zip(f[:-1], f[1:], G[:-1], G[1:]):
        s = (gb - ga) / (b - a)
        g0 = ga - s * a          # G = g0 + s f on [a, b]
        F = lambda x: g0 * x ** (j + 1) / (j + 1) + s * x ** (j + 2) / (j + 2)
        total += F(b) - F(a)
    return total


def rates(m, k):
    m0, m075, m1, m15, m2, m4 = m
    nu0, nup = sqrt(m2 / m0), sqrt(m4 / m2)
    a1, a2 = m1 / sqrt(m0 * m2), m2 / sqrt(m0 * m4)
    nb = nu0 * (2 * m0) ** (k / 2) * gamma(1 + k / 2)
    eps = sqrt(1 - a2 * a2)
    aw, cw = 0.926 - 0.033 * k, 1.587 * k - 2.323
    wl = (aw + (1 - aw) * (1 - eps) ** cw) * nb
    xm = m1 / m0 * sqrt(m2 / m4)
    D1 = 2 * (xm - a2 ** 2) / (1 + a2 ** 2)
    R = (a2 - xm - D1 ** 2) / (1 - a2 - D1 + D1 ** 2)
    D2 = (1 - a2 - D1 + D1 ** 2) / (1 - R)
    D3 = 1 - D1 - D2
    Q = 1.25 * (a2 - D3 - D2 * R) / D1
    dk = nup * m0 ** (k / 2) * (D1 * Q ** k * gamma(1 + k)
                                + 2 ** (k / 2) * gamma(1 + k / 2)
                                * (D2 * abs(R) ** k + D3))
    b = ((a1 - a2) * (1.112 * (1 + a1 * a2 - (a1 + a2)) * exp(2.11 * a2)
                      + (a1 - a2)) / (a2 - 1) ** 2)
    b = min(max(b, 0.0), 1.0)
    tb = (b + (1 - b) * a2 ** (k - 1)) * nb
    al = 8 - 7 * a2
    be = 1.1 if a2 < 0.9 else 1.1 + 9 * (a2 - 0.9)
    w = (1 - a2) / (1 - sqrt(2 / pi) * gamma(1 + 1 / be) * al ** (-1 / be))
    zb = nup * m0 ** (k / 2) * (w * al ** (-k / be) * gamma(1 + k / be)
                                + (1 - w) * 2 ** (k / 2) * gamma(1 + k / 2))
    return nb, wl, dk, tb, zb


def spectra():
    # the response of a single mode, 8 Hz, 5% damping, to white input
    f = np.geomspace(0.1, 100, 400)
    r = f / 8.0
    yield "sdof", f, 1e4 / ((1 - r * r) ** 2 + (0.1 * r) ** 2)
    # two modes, 3 Hz and 22 Hz, on a sloping floor
    f = np.linspace(0.5, 40, 300)
    G = (1.0 / ((1 - (f / 3) ** 2) ** 2 + (0.2 * f / 3) ** 2)
         + 0.3 / ((1 - (f / 22) ** 2) ** 2 + (0.08 * f / 22) ** 2)
         + 0.01 / f)
    yield "twomode", f, G
    # a triangle from 0 Hz
    yield "triangle", np.array([0.0, 10.0, 20.0]), np.array([0.0, 5.0, 0.0])


def main():
    print("# spectral fatigue references -- numpy, tests/ref/spectral_ref.py")
    for name, f, G in spectra():
        print("@", name, "rows")
        for a, g in zip(f, G):
            print(repr(float(a)), repr(float(g)))
        m = [moment(f, G, j) for j in (0, 0.75, 1, 1.5, 2, 4)]
        print("@", name, "moments")
        for v in m:
            print(repr(v))
        print("@", name, "k")
        for k in (3, 5, 8):
            print(k, " ".join(repr(v) for v in rates(m, k)))


if __name__ == "__main__":
    main()
