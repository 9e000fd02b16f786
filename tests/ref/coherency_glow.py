#!/usr/bin/python3
"""g at the first row of `coherency P method=welch` for the demo survey,
independently of pave: Dodds' g = Re J_RL / ((J_R + J_L)/2) (eq 2.5.24)
from scipy.signal.csd/welch with pave's welch defaults (periodic Hann
segments of 2048 samples, overlap 1024, each less its mean), x = right,
y = left.  The value is checked in tests/sessions/spectrum_psd.pave
(check G0.g_low).  Run from the source tree:
    /usr/bin/python3 tests/ref/coherency_glow.py
"""
import numpy as np
import scipy.signal as ss

d = np.loadtxt("data/surveys/demo_two_track.csv", delimiter=",",
               comments="#", skiprows=25)
left, right = d[:, 1] / 1000, d[:, 2] / 1000
kw = dict(fs=10.0, window="hann", nperseg=2048, noverlap=1024)
f, pxy = ss.csd(right, left, **kw)
_, pxx = ss.welch(right, **kw)
_, pyy = ss.welch(left, **kw)
print("n = %.10g c/m, g_low = %.10f" % (f[1], pxy[1].real / (0.5 * (pxx[1] + pyy[1]))))
# g_low is g at the first row at or above n_resolved = 2/(L dx) since
# issue 9 (check G0.g_low, method=welch prewhiten=no): index 2
print("n = %.10g c/m, g = %.10f" % (f[2], pxy[2].real / (0.5 * (pxx[2] + pyy[2]))))
# Since issue 9 coherency prewhitens by default (the first differences,
# recoloured; the recolouring cancels in g) and g_low is g at the first
# row at or above n_resolved = 2/(L dx), the first null of the Hann
# window: index 2.  Checked as check G1.g_low.
du_l, du_r = np.diff(left), np.diff(right)
f, pxy = ss.csd(du_r, du_l, **kw)
_, pxx = ss.welch(du_r, **kw)
_, pyy = ss.welch(du_l, **kw)
print("prewhitened: n = %.10g c/m, g_low = %.10f" % (f[2], pxy[2].real / (0.5 * (pxx[2] + pyy[2]))))
