#!/usr/bin/env python3
"""martin_maxdev.py - the largest deviation of Martin's low-pass from its
ideal response, max |B(f) - H(f)| over 0 <= f <= 1/(2 dx), by a fine scan
(numpy), for tests/unit/test_filter.c (pv_martin_maxdev must agree to
0.1 %).

Run once:  python3 tests/ref/martin_maxdev.py > tests/ref/martin_maxdev.txt
(Debian python3-numpy; about a minute).  Each line: dx (m), fc, ft (c/m),
the half-length asked for (0: the rule k >= 1.5 / (dx (ft - fc))), the
half-length k used, and the deviation.

Independent of pave's code: the weights are b_s = dx h(s dx) with
  h(t) = [sin(2 pi ft t) + sin(2 pi fc t)] / (2 pi t [1 - 4 (ft-fc)^2 t^2])
(tech-refs section 1; its limits at t = 0 and t = 1/(2 (ft - fc))),
normalised so that b_0 + 2 sum b_s = 1; B(f) = b_0 + 2 sum b_s
cos(2 pi f s dx); H is 1 below fc, 0 above ft and the raised cosine
between.  The scan: B(f) at 400 points per ripple period 1/(k dx) up to
the Nyquist frequency, then the worst of those refined by 2001 points at
a thousandth of the step around it.
"""
import math
import numpy as np

CASES = [  # dx, fc, ft, k (0: the rule)
    (0.5, 0.01, 0.02, 0), (0.1, 0.01, 0.02, 0),
    (0.05, 0.1, 0.3, 0), (0.25, 0.005, 0.02, 0),
    (0.1, 0.01, 0.02, 400), (0.2, 0.05, 0.1, 300),
    (0.1, 0.02, 0.025, 0), (0.3048, 0.0164, 0.0328, 0)]


def weights(dx, fc, ft, k):
    t = np.arange(k + 1) * dx
    d = ft - fc
    h = np.empty(k + 1)
    h[0] = ft + fc
    tt = t[1:]
    den = 1 - 4 * d * d * tt * tt
    num = np.sin(2 * np.pi * ft * tt) + np.sin(2 * np.pi * fc * tt)
    with np.errstate(divide='ignore', invalid='ignore'):
        h[1:] = num / (2 * np.pi * tt * den)
    # at t = 1/(2 d) both vanish: sin(2 pi ft t) + sin(2 pi fc t) =
    # 2 sin(pi (ft + fc) t) cos(pi d t), and cos(pi d t) / (1 - 2 d t)
    # tends to pi / 2 there
    v = 1 - 2 * d * tt
    at = np.abs(v) < 1e-12
    h[1:][at] = (np.sin(np.pi * (ft + fc) * tt[at]) * (np.pi / 2)
                 / (np.pi * tt[at] * (1 + 2 * d * tt[at])))
    b = dx * h
    return b / (b[0] + 2 * b[1:].sum())


def ideal(f, fc, ft):
    f = np.abs(f)
    return np.where(f <= fc, 1.0, np.where(
        f >= ft, 0.0, 0.5 * (1 + np.cos(np.pi * (f - fc) / (ft - fc)))))


def dev(b, dx, fc, ft, f):
    s = np.arange(1, len(b)) * dx
    out = np.empty(len(f))
    for i in range(0, len(f), 1000):
        g = f[i:i + 1000]
        B = b[0] + 2 * np.cos(2 * np.pi * np.outer(g, s)) @ b[1:]
        out[i:i + 1000] = np.abs(B - ideal(g, fc, ft))
    return out


def main():
    for dx, fc, ft, kin in CASES:
        k = kin or math.ceil(1.5 / (dx * (ft - fc)) - 1e-9)
        b = weights(dx, fc, ft, k)
        nyq = 0.5 / dx
        step = 1.0 / (k * dx * 400.0)
        f = np.arange(0, int(nyq / step) + 1) * step
        f = f[f <= nyq]
        d = dev(b, dx, fc, ft, f)
        at = f[np.argmax(d)]
        g = at + step * np.arange(-1000, 1001) / 1000.0
        g = g[(g >= 0) & (g <= nyq)]
        worst = max(d.max(), dev(b, dx, fc, ft, g).max())
        print(f"{dx:g} {fc:g} {ft:g} {kin} {k} {worst:.10e}")


if __name__ == "__main__":
    main()
