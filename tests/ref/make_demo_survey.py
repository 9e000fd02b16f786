#!/usr/bin/python3
"""Make data/surveys/demo_two_track.csv, pave's synthetic two-track survey.

Usage:  /usr/bin/python3 tests/ref/make_demo_survey.py [OUTPUT] [--check]

Two parallel tracks a track width 2b = 1.2 m apart, 2000 m long at 0.1 m,
whose spectrum is the thesis' two-slope form (Dodds 1972, eq 4.2.3) with the
parameters of route B (table 6) and whose coherency is that of a homogeneous
isotropic surface (thesis section 2.7), approximated by the w = 2 closed form
g = x K1(x), x = 2 pi n 2b.  Built by the mean/slope construction of thesis
eqs 5.3.1-5.3.3 (pave technical references, section 7d):

    z_mean has spectrum (1 + g) J / 2,  psi has spectrum (1 - g) J / (2 b^2),
    independent;  right = z_mean + b psi,  left = z_mean - b psi,

so that S_R = S_L = J and S_RL = g J.  Each signal is an FFT random-phase sum
(technical references 7c): X_k = sqrt(S(n_k) M / (2 dx)) exp(i phi_k) for
the bins inside the band, 0 elsewhere, z = inverse DFT with the 1/M
normalisation (numpy.fft.irfft), of which the first N samples are kept.

Only numpy is needed (apt-get install -y python3-numpy).  The random phases
come from numpy.random.RandomState, whose stream numpy keeps frozen, so a
re-run writes the same bytes.  With --check the script also prints, on
stderr, band-averaged spectra and coherency of what it wrote.
"""

import math
import os
import sys

import numpy as np

# --- parameters (all SI) -------------------------------------------------
SEED = 1972
DX = 0.1                      # m, sample spacing
N_OUT = 20001                 # samples written: x = 0 .. 2000 m
M = 32768                     # FFT length (period M*DX = 3276.8 m)
B = 0.6                       # m, half the track width (2b = 1.2 m)
J0 = 28.4e-6                  # m^3/cycle, route B, table 6 (28.4 cm^3/c)
W1 = 3.30                     # slope for n <= n0, route B
W2 = 1.48                     # slope for n >= n0, route B
N0 = 1.0 / (2.0 * math.pi)    # c/m, thesis reference spatial frequency
N_LO = 0.01                   # c/m, lower band edge
N_HI = 1.0 / (4.0 * DX)       # c/m, Nyquist/2 = 2.5 c/m

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEFAULT_OUT = os.path.join(ROOT, "data", "surveys", "demo_two_track.csv")


def two_slope(n):
    """Thesis eq 4.2.3: J(n0) (n/n0)^-w1 for n <= n0, (n/n0)^-w2 above."""
    r = n / N0
    return np.where(n <= N0, J0 * r ** (-W1), J0 * r ** (-W2))


def bessel_k1(x):
    """K1(x) for x > 0 from K1(x) = int_0^inf exp(-x cosh t) cosh t dt.

    Trapezoidal rule, step 1/64 on [0, 12]; the integrand is even in t and
    decays double-exponentially, so the rule is accurate to ~1e-12 relative
    for the x used here (0.075 .. 19)."""
    t = np.arange(0, 12 * 64 + 1) / 64.0
    ch = np.cosh(t)
    f = np.exp(-np.outer(x, ch)) * ch
    w = np.full(t.size, 1.0 / 64.0)
    w[0] = w[-1] = 0.5 / 64.0
    return f @ w


def coherency(n):
    """Homogeneous isotropic surface, w = 2 power law: g = x K1(x)."""
    x = 2.0 * math.pi * n * (2.0 * B)
    return x * bessel_k1(x)


def synthesise():
    length = M * DX
    k = np.arange(M // 2 + 1)
    kmin = int(math.ceil(N_LO * length - 1e-9))
    kmax = int(math.floor(N_HI * length + 1e-9))
    band = np.arange(kmin, kmax + 1)
    n = band / length
    jd = two_slope(n)
    g = coherency(n)
    s_mean = 0.5 * (1.0 + g) * jd
    s_psi = (1.0 - g) * jd / (2.0 * B * B)

    rng = np.random.RandomState(SEED)
    phi_mean = rng.uniform(0.0, 2.0 * math.pi, band.size)
    phi_psi = rng.uniform(0.0, 2.0 * math.pi, band.size)

    def realise(s, phi):
        X = np.zeros(k.size, dtype=complex)
        X[band] = np.sqrt(s * M / (2.0 * DX)) * np.exp(1j * phi)
        return np.fft.irfft(X, n=M)[:N_OUT]

    zm = realise(s_mean, phi_mean)
    psi = realise(s_psi, phi_psi)
    right = zm + B * psi
    left = zm - B * psi
    dn = 1.0 / length
    info = {
        "kmin": kmin, "kmax": kmax, "nbins": band.size,
        "ms": float(np.sum(jd) * dn),          # expected mean square, m^2
        "n": n, "jd": jd, "g": g,
    }
    return left, right, info


def fmt(v):
    s = "%.4f" % v
    return "0.0000" if s == "-0.0000" else s


def write(path, left, right, info):
    rms = math.sqrt(info["ms"]) * 1e3
    lrms = math.sqrt(float(np.mean(left ** 2))) * 1e3
    rrms = math.sqrt(float(np.mean(right ** 2))) * 1e3
    head = [
        "# pave demo survey: SYNTHETIC two-track road profile, not measured data.",
        "# made by tests/ref/make_demo_survey.py (numpy only), seed %d; re-run" % SEED,
        "#   /usr/bin/python3 tests/ref/make_demo_survey.py",
        "# to reproduce this file byte for byte.",
        "# target spectrum of each track (one-sided): Dodds (1972) thesis two-slope",
        "#   eq 4.2.3 with route B of table 6: J(n0) = 28.4 cm^3/cycle = 28.4e-6",
        "#   m^3/cycle, w1 = 3.30 for n <= n0, w2 = 1.48 for n >= n0, n0 = 1/(2 pi) c/m;",
        "#   band-limited to %.2f <= n <= %.1f c/m (Nyquist/2), zero outside." % (N_LO, N_HI),
        "# tracks: left and right, track width 2b = %.1f m (b = %.1f m); thesis" % (2 * B, B),
        "#   fig 7 wheels 1, 2 run on the right track and 3, 4 on the left.",
        "# coherency g = J_RL/J_D: homogeneous isotropic surface (thesis 2.7); for a",
        "#   w = 2 power law g(n) = x K1(x), x = 2 pi n 2b; used here as an",
        "#   APPROXIMATION for the two-slope spectrum (w1, w2 != 2).",
        "# method: mean/slope construction of thesis eqs 5.3.1-5.3.3: z_mean with",
        "#   spectrum (1+g)J/2 and slope psi with (1-g)J/(2 b^2), independent;",
        "#   right = z_mean + b psi, left = z_mean - b psi (so S_R = S_L = J,",
        "#   S_RL = g J). Each by FFT random phase: M = %d points at dx = %.1f m" % (M, DX),
        "#   (period %.1f m), X_k = sqrt(S(n_k) M/(2 dx)) exp(i phi_k) for the" % (M * DX),
        "#   band bins k = %d..%d, inverse DFT with 1/M, first %d samples kept;" % (info["kmin"], info["kmax"], N_OUT),
        "#   phases numpy.random.RandomState(%d).uniform(0, 2 pi): the %d of" % (SEED, info["nbins"]),
        "#   z_mean first, then the %d of psi." % info["nbins"],
        "# expected rms of each track (sqrt of sum J dn over the band): %.4f mm;" % rms,
        "#   sample rms of this file: left %.4f mm, right %.4f mm." % (lrms, rrms),
        "# columns: x distance (m), left and right elevations (mm); %d rows." % N_OUT,
        "x[m],left[mm],right[mm]",
    ]
    lines = [s + "\n" for s in head]
    for i in range(N_OUT):
        lines.append("%.1f,%s,%s\n" % (i * DX, fmt(left[i] * 1e3), fmt(right[i] * 1e3)))
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="ascii", newline="\n") as f:
        f.writelines(lines)
    os.replace(tmp, path)


def check(left, right, info):
    """Welch estimates (Hann, 4096-point segments, 50 % overlap) against the
    target, in octave-wide bands; printed on stderr."""
    seg = 4096
    win = np.hanning(seg)
    step = seg // 2
    u = np.sum(win ** 2)
    sl = sr = 0.0
    cx = 0.0
    nseg = 0
    for s in range(0, left.size - seg + 1, step):
        a = np.fft.rfft(win * (left[s:s + seg] - left[s:s + seg].mean()))
        b = np.fft.rfft(win * (right[s:s + seg] - right[s:s + seg].mean()))
        sl = sl + np.abs(a) ** 2
        sr = sr + np.abs(b) ** 2
        cx = cx + (np.conj(a) * b).real
        nseg += 1
    scale = 2.0 * DX / (u * nseg)
    sl, sr, cx = sl * scale, sr * scale, cx * scale
    f = np.arange(sl.size) / (seg * DX)
    sys.stderr.write("segments %d; band  J_L/J  J_R/J  g_est  g_target\n" % nseg)
    lo = 0.02
    while lo * 2 <= N_HI:
        m = (f >= lo) & (f < 2 * lo)
        jt = two_slope(f[m])
        gt = coherency(f[m])
        sys.stderr.write("%6.3f-%6.3f c/m  %.3f  %.3f  %.3f  %.3f\n" % (
            lo, 2 * lo, np.mean(sl[m] / jt), np.mean(sr[m] / jt),
            np.sum(cx[m]) / np.sum(0.5 * (sl[m] + sr[m])),
            np.sum(gt * jt) / np.sum(jt)))
        lo *= 2


def main(argv):
    args = [a for a in argv if a != "--check"]
    out = args[0] if args else DEFAULT_OUT
    left, right, info = synthesise()
    write(out, left, right, info)
    if "--check" in argv:
        check(left, right, info)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
