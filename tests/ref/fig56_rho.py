#!/usr/bin/python3
"""fig56_rho.py - the expected correlation coefficient rho_RL(0) of the two
tracks of data/surveys/demo_two_track.csv after `detrend method=martin
wavelength=50m`, from how the survey was made (tests/ref/make_demo_survey.py):
route B's law (table 6, eq 4.2.3) on 0.01-2.5 c/m, coherency g = x K1(x),
x = 2 pi n 2b, 2b = 1.2 m, and the ideal power response (1 - H)^2 of the
Martin high-pass (H the cosine taper from 0.01 to 0.02 c/m, tech-refs 1):
    rho = int (1-H)^2 g J dn / int (1-H)^2 J dn.
Prints 0.93795 (used by scripts/fig56.pave)."""
import numpy as np
from scipy.special import k1

n = np.linspace(0.01, 2.5, 2000001)
n0 = 1 / (2 * np.pi)
J = 28.4e-6 * np.where(n <= n0, (n / n0) ** -3.3, (n / n0) ** -1.48)
H = np.where(n <= 0.01, 1.0,
             np.where(n >= 0.02, 0.0, 0.5 * (1 + np.cos(np.pi * (n - 0.01) / 0.01))))
W = (1 - H) ** 2 * J
x = 2 * np.pi * n * 1.2
print("%.5f" % (np.trapz(W * x * k1(x), n) / np.trapz(W, n)))
