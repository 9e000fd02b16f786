#!/usr/bin/python3
"""Closed forms of the isotropic coherency (tech-refs section 9) checked by
tests/sessions/road_isotropic.pave: for J ~ n^-w,
    g = 2/Gamma(w/2) (x/2)^(w/2) K_(w/2)(x),  x = 2 pi n d,
route B above n0 (w2 = 1.48, d = 1.22 m) and w = 2 (x K1(x), d = 1.2 m).
Run from the source tree: /usr/bin/python3 tests/ref/isotropic_closed.py
"""
import numpy as np
from scipy.special import kv, gamma

def g(w, n, d):
    x = 2 * np.pi * n * d
    return 2 / gamma(w / 2) * (x / 2) ** (w / 2) * kv(w / 2, x)

for n in (0.2, 0.5, 1.0):
    print("route B, d 1.22 m, n %g: %.10g" % (n, g(1.48, n, 1.22)))
for n in (0.01, 0.05, 0.2, 1.0):
    print("w 2, d 1.2 m, n %g: %.10g (x K1(x) %.10g)" % (
        n, g(2, n, 1.2), 2 * np.pi * n * 1.2 * kv(1, 2 * np.pi * n * 1.2)))
