#!/usr/bin/python3
# road_isofit.py - independent reference for `fit S model=iso` on the
# thesis routes (table 6): the ISO 8608 w = 2 fit reduces to
#   Gd(n0) = exp(mean_i ln[Jbar_i / fbar_i]),
# Jbar_i the mean of the route's two-slope spectrum (eq 4.2.3) over
# third-octave band i and fbar_i the mean of (n/0.1)^-2 over the same band,
# for the base-10 bands wholly inside 0.011:2.83 c/m.  Band means by
# scipy.integrate.quad.  Output: tests/ref/road_isofit.txt
from math import pi, log, exp, ceil, floor, log10
from scipy.integrate import quad

n0 = 1 / (2 * pi)
routes = {"A": (13.0e-6, 2.10, 1.42), "B": (28.4e-6, 3.30, 1.48),
          "C": (870.0e-6, 1.80, 0.57)}


def J(n, J0, w1, w2):
    return J0 * (n / n0) ** (-w1 if n <= n0 else -w2)


def mean(f, a, b):
    pts = [n0] if a < n0 < b else None
    return quad(f, a, b, points=pts, epsabs=0, epsrel=1e-13)[0] / (b - a)


k1 = ceil(10 * log10(0.011) + 0.5 - 1e-9)
k2 = floor(10 * log10(2.83) - 0.5 + 1e-9)
bands = [(10 ** (k / 10 - 0.05), 10 ** (k / 10 + 0.05)) for k in range(k1, k2 + 1)]
with open("road_isofit.txt", "w") as out:
    out.write("# route  Gd_isofit[m3]  (w = 2, %d bands %.4g-%.4g c/m)\n"
              % (len(bands), bands[0][0], bands[-1][1]))
    for r, p in routes.items():
        s = 0
        for a, b in bands:
            s += log(mean(lambda n: J(n, *p), a, b) /
                     mean(lambda n: (n / 0.1) ** -2, a, b))
        out.write("%s %.15e\n" % (r, exp(s / len(bands))))
