#!/usr/bin/env python3
# rig549_ms.py - reference mean squares for scripts/rig549.pave: the
# integral over 0.5..50 Hz of (2 pi f)^(2p) S_h(f), S_h(f) = J(f/v)/v
# (thesis 5.4.8) for route B (table 6: J(n0) = 28.4e-6 m^3, n0 = 1/(2 pi),
# w1 = 3.30, w2 = 1.48) at v = 20 m/s, by composite Simpson's rule in
# ln f on each side of the break f_m = n0 v (plain Python, independent
# of pave's closed form).  Prints p and the integral for p = 0, 1, 2.
import math

J0, n0, w1, w2, v = 28.4e-6, 1 / (2 * math.pi), 3.30, 1.48, 20.0


def integrand(f, p):
    n = f / v
    w = w1 if n <= n0 else w2
    return (2 * math.pi * f) ** (2 * p) * J0 * (n / n0) ** (-w) / v


def simpson_log(a, b, p, m=200000):
    # int_a^b g(f) df = int_{ln a}^{ln b} g(e^u) e^u du
    ua, ub = math.log(a), math.log(b)
    h = (ub - ua) / m
    s = 0.0
    for i in range(m + 1):
        u = ua + i * h
        c = 1 if i in (0, m) else (4 if i % 2 else 2)
        s += c * integrand(math.exp(u), p) * math.exp(u)
    return s * h / 3


fm = n0 * v
for p in range(3):
    print(p, repr(simpson_log(0.5, fm, p) + simpson_log(fm, 50.0, p)))
