#!/usr/bin/env python3
"""rainflow_ref.py - rainflow counts of seeded random histories by an
independent implementation of ASTM E1049-85 section 5.4.4 (the three-point
method) and of the four-point method (Amzallag et al. 1994), for
tests/unit/test_rainflow.c.

Run once (Debian python3-numpy):
    /usr/bin/python3 tests/ref/rainflow_ref.py > tests/ref/rainflow_ref.txt
The history is written with repr(), so the C test reads the same doubles;
each cycle is written as its two extremes and its count, so no arithmetic
of this script's can differ from pave's.

Format: "@ hist NAME" then one sample a line; "@ three NAME" and
"@ four NAME" then "from to count" a line, in the order counted.
"""
import numpy as np


def turning_points(x):
    """Peaks and valleys, with the first and last samples, plateaus as one
    point (numpy: drop repeats, keep where the slope changes sign)."""
    x = np.asarray(x, dtype=float)
    keep = np.concatenate(([True], np.diff(x) != 0))
    x = x[keep]
    if len(x) < 3:
        return list(x)
    d = np.sign(np.diff(x))
    rev = np.nonzero(d[1:] != d[:-1])[0] + 1
    idx = np.concatenate(([0], rev, [len(x) - 1]))
    return list(x[idx])


def three_point(tp):
    """E1049 5.4.4, steps 1-6, read literally: the points not discarded
    are a list, `start` is the index of S in it."""
    pts, out, start = [], [], 0
    for p in tp:                        # step 1
        pts.append(p)
        while len(pts) - start >= 3:    # step 2
            X = abs(pts[-1] - pts[-2])
            Y = abs(pts[-2] - pts[-3])
            if X < Y:                   # step 3a
                break
            if len(pts) - 3 == start:   # step 5: Y contains S
                out.append((pts[-3], pts[-2], 0.5))
                start += 1
            else:                       # step 4
                out.append((pts[-3], pts[-2], 1.0))
                del pts[-3:-1]
    rest = pts[start:]                  # step 6
    for a, b in zip(rest[:-1], rest[1:]):
        out.append((a, b, 0.5))
    return out


def four_point(tp):
    pts, out = [], []
    for p in tp:
        pts.append(p)
        while len(pts) >= 4:
            s1, s2, s3, s4 = pts[-4:]
            inner = abs(s2 - s3)
            if inner <= abs(s1 - s2) and inner <= abs(s3 - s4):
                out.append((s2, s3, 1.0))
                del pts[-3:-1]
            else:
                break
    for a, b in zip(pts[:-1], pts[1:]):
        out.append((a, b, 0.5))
    return out


def histories():
    rng = np.random.default_rng(20261221)
    yield "gauss", rng.standard_normal(2000)
    # small integers: ties of X and Y, plateaus, repeated levels
    yield "integers", rng.integers(-4, 5, 1500).astype(float)
    yield "walk", np.cumsum(rng.standard_normal(1500))
    # a swept sine with noise: long residues, growing then shrinking
    t = np.arange(1000) / 70.0
    yield "swept", (np.sin(2 * np.pi * t * (1 + t / 5)) * (1 + t)
                    + 0.3 * rng.standard_normal(t.size))
    yield "short", np.array([0.0, 2.0])
    yield "astm", np.array([-2.0, 1, -3, 5, -1, 3, -4, 4, -2])


def main():
    print("# rainflow of seeded histories -- numpy, tests/ref/rainflow_ref.py")
    for name, x in histories():
        print("@ hist", name)
        for v in x:
            print(repr(float(v)))
        tp = turning_points(x)
        for method, f in (("three", three_point), ("four", four_point)):
            print("@", method, name)
            for a, b, c in f(tp):
                print(repr(float(a)), repr(float(b)), c)


if __name__ == "__main__":
    main()
