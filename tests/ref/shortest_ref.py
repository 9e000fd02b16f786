#!/usr/bin/env python3
"""shortest_ref.py - reference for tests/unit/test_numfmt.c: Python's
repr() of doubles (David Gay's shortest correctly rounded decimal), one
line per double: its 64 bits in hex, then repr.

Run once to make tests/ref/shortest_ref.txt (committed):
    python3 tests/ref/shortest_ref.py > tests/ref/shortest_ref.txt
The doubles: 20000 with uniformly random bits (every exponent), 5000
random decimals of 1-17 digits in [1e-8, 1e8] as surveys hold them, and
the edge cases (powers of two and ten, subnormals, the extremes).
"""
import random
import struct

def bits(x):
    return struct.unpack('<Q', struct.pack('<d', x))[0]

def main():
    rnd = random.Random(20261215)
    vals = []
    while len(vals) < 20000:
        b = rnd.getrandbits(64)
        x = struct.unpack('<d', struct.pack('<Q', b))[0]
        if x == x and x not in (float('inf'), float('-inf')) and x != 0:
            vals.append(x)
    for _ in range(5000):
        nd = rnd.randint(1, 17)
        digits = rnd.randint(10 ** (nd - 1), 10 ** nd - 1)
        e = rnd.randint(-8 - nd, 8)
        s = '%se%d' % (digits, e)
        vals.append(float(s) * (1 if rnd.random() < 0.5 else -1))
    edge = [5e-324, 1e-323, 2.2250738585072014e-308, 2.225073858507201e-308,
            1.7976931348623157e308, 0.1, 0.2, 0.3, 1 / 3, 2 / 3, 1e23, 9e15,
            9007199254740993.0, 123456789012345680.0, 1e16, 1e17, 1e-5,
            1e-4, 0.5, 1.5, 100.0, 1e21, 1e22, 5e-5]
    for p in range(-1074, 1024, 7):
        edge.append(2.0 ** p)
    for p in range(-320, 309, 3):
        edge.append(float('1e%d' % p))
    vals.extend(edge)
    for x in vals:
        print('%016x %r' % (bits(x), x))

main()
