#!/usr/bin/env python3
"""comfort_ref.py - the ISO 2631-1 weightings Wk, Wd, Wf, We at the
third-octave centres 0.02 .. 400 Hz, evaluated independently with
scipy.signal.freqs from the Table A.2 parameters (tech-refs section 6),
for tests/unit/test_comfort.c.

Run once:  python3 tests/ref/comfort_ref.py > tests/ref/comfort_ref.txt
(Debian python3-scipy).  Each line: weighting, f (Hz), |W|.
"""
import numpy as np
from scipy import signal

P = {  # f1 f2 f3 f4 Q4 f5 Q5 f6 Q6
    "wk": (0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
    "wd": (0.4, 100, 2.0, 2.0, 0.63, None, None, None, None),
    "wf": (0.08, 0.63, None, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80),
    "we": (0.4, 100, 1.0, 1.0, 0.63, None, None, None, None),
}


def weighting(p):
    """numerator and denominator polynomials in s of Hh Hl Ht Hs"""
    f1, f2, f3, f4, q4, f5, q5, f6, q6 = p
    w = lambda f: 2 * np.pi * f
    q1 = 1 / np.sqrt(2)
    num = np.polymul([1, 0, 0], [w(f2) ** 2])
    den = np.polymul([1, w(f1) / q1, w(f1) ** 2], [1, w(f2) / q1, w(f2) ** 2])
    tn = [1] if f3 is None else [1 / w(f3), 1]
    num = np.polymul(num, tn)
    den = np.polymul(den, [1 / w(f4) ** 2, 1 / (q4 * w(f4)), 1])
    if f5 is not None:
        num = np.polymul(num, [1, w(f5) / q5, w(f5) ** 2])
        den = np.polymul(den, [1, w(f6) / q6, w(f6) ** 2])
    return num, den


centres = 10 ** (np.arange(-17, 27) / 10.0)  # 0.02 .. 400 Hz (nominal)
print("# weighting f_Hz |W| -- scipy.signal.freqs of Table A.2")
for name, p in P.items():
    b, a = weighting(p)
    _, h = signal.freqs(b, a, worN=2 * np.pi * centres)
    for f, v in zip(centres, np.abs(h)):
        print("%s %.10g %.12g" % (name, f, v))
