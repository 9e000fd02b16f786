#!/usr/bin/python3
# road_fit_sorel.py - independent reference for `fit` on a real profile:
# data/surveys/sorel_profile_1.txt, linear detrend (scipy.signal.detrend),
# Welch estimate (scipy.signal.welch: hann, nperseg 512, noverlap 256,
# segment means removed, rows 0 < n < Nyquist), then pave's fitting rule
# written again here with numpy/scipy: base-10 third-octave bands wholly
# inside 0.011:2.83 c/m (clipped to the rows), band means of the log-log
# interpolation of the rows, the model's exact band means, and least
# squares on the logs (scipy.optimize.least_squares).  The least-squares
# standard errors are s^2 (A'A)^-1.
# Output: tests/ref/road_fit_sorel.txt (two-slope and single-slope fits).
import math
import numpy as np
from scipy import signal, optimize

N0 = 1 / (2 * math.pi)
data = np.loadtxt("../../data/surveys/sorel_profile_1.txt")
dx = 0.25
z = signal.detrend(data[:, 1], type="linear")
f, p = signal.welch(z, fs=1 / dx, window="hann", nperseg=512, noverlap=256)
n, J = f[1:-1], p[1:-1]


def seg_integral(x0, y0, x1, y1, a, b):
    w = -math.log(y1 / y0) / math.log(x1 / x0)
    if abs(1 - w) < 1e-12:
        return y0 * x0 * math.log(b / a)
    return y0 * x0 ** w * (b ** (1 - w) - a ** (1 - w)) / (1 - w)


def band_mean(a, b):
    s = 0.0
    for i in range(len(n) - 1):
        lo, hi = max(a, n[i]), min(b, n[i + 1])
        if hi > lo:
            s += seg_integral(n[i], J[i], n[i + 1], J[i + 1], lo, hi)
    return s / (b - a)


def power_int(J0, w, a, b):
    if abs(1 - w) < 1e-12:
        return J0 * N0 * math.log(b / a)
    return J0 * N0 ** w * (b ** (1 - w) - a ** (1 - w)) / (1 - w)


def model_mean(J0, w1, w2, a, b):
    s = 0.0
    if a < N0:
        s += power_int(J0, w1, a, min(b, N0))
    if b > N0:
        s += power_int(J0, w2, max(a, N0), b)
    return s / (b - a)


lo, hi = max(0.011, n[0]), min(2.83, n[-1])
k1 = math.ceil(10 * math.log10(lo) + 0.5 - 1e-9)
k2 = math.floor(10 * math.log10(hi) - 0.5 + 1e-9)
bands = [(max(10 ** (k / 10 - 0.05), lo), min(10 ** (k / 10 + 0.05), hi))
         for k in range(k1, k2 + 1)]
lnd = np.array([math.log(band_mean(a, b)) for a, b in bands])


def fit(single):
    def res(t):
        w2 = t[1] if single else t[2]
        return np.array([lnd[i] - math.log(model_mean(math.exp(t[0]), t[1],
                                                      w2, a, b))
                         for i, (a, b) in enumerate(bands)])
    t0 = [math.log(20e-6), 2.0] + ([] if single else [2.0])
    r = optimize.least_squares(res, t0, method="lm", xtol=1e-15,
                               ftol=1e-15, gtol=1e-15)
    A = r.jac
    s2 = float(r.fun @ r.fun) / (len(bands) - len(t0))
    cov = s2 * np.linalg.inv(A.T @ A)
    return r.x, np.sqrt(np.diag(cov))


with open("road_fit_sorel.txt", "w") as out:
    out.write("# fit of data/surveys/sorel_profile_1.txt (linear detrend, "
              "scipy welch hann 512/256), %d bands %.6g-%.6g c/m\n"
              % (len(bands), bands[0][0], bands[-1][1]))
    t, se = fit(False)
    out.write("two-slope J0[m3] %.12e w1 %.12f w2 %.12f\n"
              % (math.exp(t[0]), t[1], t[2]))
    out.write("two-slope se: lnJ0 %.6e w1 %.6e w2 %.6e\n" % tuple(se))
    out.write("two-slope Gd[m3] %.12e\n"
              % (math.exp(t[0]) * (0.1 / N0) ** -t[1]))
    t, se = fit(True)
    out.write("single J0[m3] %.12e w %.12f\n" % (math.exp(t[0]), t[1]))
    out.write("single se: lnJ0 %.6e w %.6e\n" % tuple(se))
