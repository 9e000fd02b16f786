#!/usr/bin/env python3
"""vehicle_ref.py - independent receptances of the quarter, half and full car
for tests/unit/test_vehicle_ref.c.

Run once:  python3 tests/ref/vehicle_ref.py > tests/ref/vehicle_ref.txt

Independent of pave's code: the matrices are written out entry by entry from
the thesis (quarter car eq 3.3.1; half car eqs 3.4.3-3.4.6, order
[zu1, z, theta, zu2]) and from tech-refs section 8 (full car, order
[z, theta, phi, zu1..zu4], wheels 1 FR, 2 RR, 3 FL, 4 RL, y to the right),
turned into a first-order state-space model x' = A x + B0 w + B1 w'
(x = [q, q']), and solved per frequency with scipy.linalg.solve:
(i w I - A) X = (B0 + i w B1) W.  Outputs follow pave's documented signs:
travel = body point above the wheel minus the wheel, spring force = k travel,
damper force = c travel', tyre force = kt (w - zu) + ct (w' - zu').

Vehicle B (appendix 3, table A2); the full car doubles m and ip (note 2),
assumes ir = 260 kg m^2, and adds a front-left spring of 21 kN/m and a
front anti-roll bar of 5 kN/m so that those paths are exercised.
Output lines: model output input f_Hz re im
"""
import numpy as np
import scipy.linalg

B = dict(m=475.0, ip=440.0, l1=1.3, l2=0.785, track=1.22, ms1=180.0,
         mu1=24.3, mu2=25.2, k1=17.8e3, k2=26.0e3, c1=1.24e3, c2=1.39e3,
         kt1=110e3, kt2=172e3, ct1=131.0, ct2=161.0)
FREQS = [0.3, 1.0, 1.5, 3.0, 10.7, 25.0]


def state_space(M, C, K, Bk, Bc):
    n = M.shape[0]
    Mi = np.linalg.inv(M)  # diagonal here; fine for a reference
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ C]])
    B0 = np.vstack([np.zeros((n, Bk.shape[1])), Mi @ Bk])
    B1 = np.vstack([np.zeros((n, Bc.shape[1])), Mi @ Bc])
    return A, B0, B1


def freq_resp(M, C, K, Bk, Bc, f, r):
    """X = [Q, V] for a unit harmonic displacement at input r."""
    A, B0, B1 = state_space(M, C, K, Bk, Bc)
    w = 2 * np.pi * f
    rhs = B0[:, r] + 1j * w * B1[:, r]
    X = scipy.linalg.solve(1j * w * np.eye(A.shape[0]) - A, rhs)
    n = M.shape[0]
    return X[:n], X[n:], w


def quarter():
    p = B
    M = np.diag([p['mu1'], p['ms1']])
    C = np.array([[p['ct1'] + p['c1'], -p['c1']], [-p['c1'], p['c1']]])
    K = np.array([[p['kt1'] + p['k1'], -p['k1']], [-p['k1'], p['k1']]])
    Bk = np.array([[p['kt1']], [0.0]])
    Bc = np.array([[p['ct1']], [0.0]])

    def outs(Q, V, w, r):
        trav = Q[1] - Q[0]
        return {
            'body.acc': 1j * w * V[1],
            'wheel.disp': Q[0],
            'travel': trav,
            'spring.force': p['k1'] * trav,
            'damper.force': p['c1'] * (V[1] - V[0]),
            'tyre.force': p['kt1'] * (1 - Q[0]) + p['ct1'] * (1j * w - V[0]),
        }
    return M, C, K, Bk, Bc, outs, ['front']


def sym(U):
    return U + U.T - np.diag(np.diag(U))


def half():
    p = B
    l1, l2 = p['l1'], p['l2']

    def mat(a1, a2, aT1, aT2):  # eq 3.4.4, upper triangle
        return sym(np.array([
            [aT1 + a1, -a1, -l1 * a1, 0],
            [0, a1 + a2, a1 * l1 - a2 * l2, -a2],
            [0, 0, a1 * l1 ** 2 + a2 * l2 ** 2, a2 * l2],
            [0, 0, 0, aT2 + a2]]))
    M = np.diag([p['mu1'], p['m'], p['ip'], p['mu2']])
    C = mat(p['c1'], p['c2'], p['ct1'], p['ct2'])
    K = mat(p['k1'], p['k2'], p['kt1'], p['kt2'])
    Bk = np.array([[p['kt1'], 0], [0, 0], [0, 0], [0, p['kt2']]])
    Bc = np.array([[p['ct1'], 0], [0, 0], [0, 0], [0, p['ct2']]])

    def outs(Q, V, w, r):
        tf = Q[1] + l1 * Q[2] - Q[0]
        tr = Q[1] - l2 * Q[2] - Q[3]
        vr = V[1] - l2 * V[2] - V[3]
        wr = 1.0 if r == 1 else 0.0
        return {
            'body.acc': 1j * w * V[1],
            'point(x=0.4).acc': 1j * w * (V[1] + 0.4 * V[2]),
            'pitch.acc': 1j * w * V[2],
            'travel(front)': tf,
            'spring(front).force': p['k1'] * tf,
            'spring(rear).force': p['k2'] * tr,
            'damper(rear).force': p['c2'] * vr,
            'tyre(rear).force': p['kt2'] * (wr - Q[3]) +
            p['ct2'] * (1j * w * wr - V[3]),
            'wheel(rear).vel': V[3],
        }
    return M, C, K, Bk, Bc, outs, ['front', 'rear']


def full():
    p = B
    b = p['track'] / 2
    xs = [p['l1'], -p['l2'], p['l1'], -p['l2']]
    ys = [b, b, -b, -b]
    ks = [p['k1'], p['k2'], 21e3, p['k2']]
    cs = [p['c1'], p['c2'], p['c1'], p['c2']]
    kts = [p['kt1'], p['kt2'], p['kt1'], p['kt2']]
    cts = [p['ct1'], p['ct2'], p['ct1'], p['ct2']]
    mus = [p['mu1'], p['mu2'], p['mu1'], p['mu2']]
    karb = 5e3
    n = 7
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    # explicit entries, tech-refs section 8
    for i in range(4):
        zu = 3 + i
        for A, a in ((K, ks[i]), (C, cs[i])):
            A[0, 0] += a
            A[0, 1] += a * xs[i]
            A[0, 2] += a * ys[i]
            A[1, 1] += a * xs[i] ** 2
            A[1, 2] += a * xs[i] * ys[i]
            A[2, 2] += a * ys[i] ** 2
            A[0, zu] -= a
            A[1, zu] -= a * xs[i]
            A[2, zu] -= a * ys[i]
            A[zu, zu] += a
        K[zu, zu] += kts[i]
        C[zu, zu] += cts[i]
    K = np.triu(K) + np.triu(K, 1).T
    C = np.triu(C) + np.triu(C, 1).T
    # front anti-roll bar: energy karb/2 (Delta_1 - Delta_3)^2
    d = np.zeros(n)
    d[2] = ys[0] - ys[2]
    d[3] = -1
    d[5] = 1
    K += karb * np.outer(d, d)
    M = np.diag([2 * p['m'], 2 * p['ip'], 260.0] + mus)
    Bk = np.zeros((n, 4))
    Bc = np.zeros((n, 4))
    for i in range(4):
        Bk[3 + i, i] = kts[i]
        Bc[3 + i, i] = cts[i]

    def outs(Q, V, w, r):
        t1 = Q[0] + xs[0] * Q[1] + ys[0] * Q[2] - Q[3]
        w3 = 1.0 if r == 2 else 0.0
        return {
            'body.acc': 1j * w * V[0],
            'sill(x=0,y=0.61).acc': 1j * w * (V[0] + 0.61 * V[2]),
            'point(x=-0.5,y=-0.3).disp': Q[0] - 0.5 * Q[1] - 0.3 * Q[2],
            'roll.acc': 1j * w * V[2],
            'spring(1).force': ks[0] * t1,
            'tyre(fl).force': kts[2] * (w3 - Q[5]) +
            cts[2] * (1j * w * w3 - V[5]),
        }
    return M, C, K, Bk, Bc, outs, ['1', '2', '3', '4']


def main():
    print('# independent receptances: tests/ref/vehicle_ref.py (scipy %s)'
          % scipy.__version__)
    print('# model output input f_Hz re im')
    for name, build in (('quarter', quarter), ('half', half),
                        ('full', full)):
        M, C, K, Bk, Bc, outs, inputs = build()
        for r, inp in enumerate(inputs):
            for f in FREQS:
                Q, V, w = freq_resp(M, C, K, Bk, Bc, f, r)
                for o, val in outs(Q, V, w, r).items():
                    print('%s %s %s %.17g %.17g %.17g' %
                          (name, o, inp, f, val.real, val.imag))


if __name__ == '__main__':
    main()
