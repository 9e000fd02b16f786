#!/usr/bin/env python3
"""iri_scipy.py FILE N DX K T_C IRI_L IRI_R S(16) P(4) - the fastest
Python route to the IRI that bench_iri.c computes: the same discrete
system (S, P; output z1 - z3) as a transfer function run by
scipy.signal.lfilter over the 250 mm slopes of both tracks (raw doubles in
FILE), started from the same 11 m slope state (whose free decay is
added).  Prints its best time, the ratio to the C time T_C and the IRIs
it got."""
import sys
import time

import numpy as np
from scipy import signal


def main():
    path, n, dx, k = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), \
        int(sys.argv[4])
    t_c, iri_c = float(sys.argv[5]), [float(sys.argv[6]), float(sys.argv[7])]
    v = [float(a) for a in sys.argv[8:28]]
    S = np.array(v[:16]).reshape(4, 4)
    P = np.array(v[16:20]).reshape(4, 1)
    C = np.array([[1.0, 0.0, -1.0, 0.0]])
    # output after the update: r_i = C (S z + P s_i) -> D = C P
    b, a = signal.ss2tf(S, P, C @ S, C @ P)
    b = b[0]
    y = np.fromfile(path, dtype=np.float64, count=2 * n).reshape(2, n)
    base = k * dx
    j = int(round(11.0 / dx))
    best, iri = None, [0.0, 0.0]
    for _ in range(3):
        t0 = time.perf_counter()
        for t in range(2):
            s = (y[t, k:] - y[t, :-k]) / base
            z0 = (y[t, j] - y[t, 0]) / 11.0
            zfree = z0 * np.array([1.0, 0.0, 1.0, 0.0])
            # the forced response by lfilter, plus the initial state's
            # free decay
            r = signal.lfilter(b, a, s)
            free = free_response(S, C, zfree, len(s))
            iri[t] = 1000 * np.mean(np.abs(r + free))
        dt = time.perf_counter() - t0
        best = dt if best is None or dt < best else best
    print("scipy.signal.lfilter: %7.1f ms, IRI %.6f, %.6f m/km "
          "(pave %.2fx faster)" % (1e3 * best, iri[0], iri[1], best / t_c))


def free_response(S, C, z0, m):
    """C S^(i+1) z0 for i < m: the decay of the initial state (zero past
    the first few seconds, so only the first 4096 steps are computed)."""
    out = np.zeros(m)
    z = z0.copy()
    for i in range(min(m, 4096)):
        z = S @ z
        out[i] = (C @ z)[0]
    return out


main()
