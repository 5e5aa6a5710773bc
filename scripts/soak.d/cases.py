#!/usr/bin/python3
"""Prints the soak's N packing cases, one a line: INDEX CATEGORY BOX ARGS...

Case i draws everything from random.Random(i), so a case's command line is the
same on every machine and run; scripts/soak runs `pourpack generate ARGS` and
`pourpack validate` on each. Distributions: mono, uniform, mixture (by number
or area), normal, lognormal, sieve (files made by scripts/soak under
SIEVE_DIR), neck, the stepped method now and then. Boxes: ordinary (lid or
open top with --count), exactly 2R wide, just wider than 2R, a radius ratio of
20, tiny (1e-3 units) and huge (1e6 units).

usage: cases.py N SIEVE_DIR
"""
import math
import random
import sys


def g(x):
    """Shortest text that reads back as the same double."""
    return repr(float(x))


def distribution(rng, rmin_scale=1.0):
    """(category, args, rmin, rmax) of a random size distribution in units of rmin_scale."""
    s = rmin_scale
    kind = rng.choices(["mono", "uniform", "mixture", "normal", "lognormal", "sieve"],
                       [3, 3, 3, 2, 2, 1])[0]
    if kind == "mono":
        r = rng.uniform(1, 6) * s
        return kind, ["--radius", g(r)], r, r
    if kind == "uniform":
        a = rng.uniform(1, 4) * s
        b = a * rng.uniform(1.05, 3)
        return kind, ["--radius", g(a) + ":" + g(b)], a, b
    if kind == "mixture":
        k = rng.choice([2, 2, 3])
        radii = sorted(rng.uniform(1, 7) * s for _ in range(k))
        parts = ",".join(g(r) + ":" + g(rng.uniform(0.1, 1)) for r in radii)
        args = ["--mixture", parts]
        if rng.random() < 0.4:
            args += ["--by", "area"]
        return kind, args, radii[0], radii[-1]
    if kind == "normal":
        m = rng.uniform(2, 5) * s
        sd = m * rng.uniform(0.05, 0.25)
        args = ["--normal", g(m) + ":" + g(sd)]
        lo, hi = max(m - 3 * sd, 1e-3 * m), m + 3 * sd
        if rng.random() < 0.5:
            lo, hi = m - 2 * sd, m + 1.5 * sd
            args += ["--radius", g(lo) + ":" + g(hi)]
        return kind, args, lo, hi
    if kind == "lognormal":
        med = rng.uniform(2, 4) * s
        sig = rng.uniform(0.05, 0.35)
        args = ["--lognormal", g(med) + ":" + g(sig)]
        lo, hi = med * math.exp(-3 * sig), med * math.exp(3 * sig)
        if rng.random() < 0.5:
            lo, hi = med * math.exp(-1.5 * sig), med * math.exp(2 * sig)
            args += ["--radius", g(lo) + ":" + g(hi)]
        return kind, args, lo, hi
    # sieve: the files hold radii 1..6 (scaled ones for tiny and huge boxes are not used)
    k = rng.randrange(4)
    return kind, ["--sieve", "%s/sieve-%d.csv" % (SIEVE_DIR, k)], 1.0, 6.0


def box(rng, rmax, args):
    """Appends an ordinary box: width 8..60 Rmax, a lid or an open top with --count."""
    w = rmax * rng.uniform(8, 60)
    args += ["--width", g(w)]
    if rng.random() < 0.3:
        args += ["--count", str(rng.randint(1, 1500))]
        if rng.random() < 0.3:
            args += ["--height", g(w * rng.uniform(0.3, 1.2))]
    else:
        args += ["--height", g(w * rng.uniform(0.3, 1.2))]


def case(i):
    rng = random.Random(i)
    args = ["--seed", str(rng.randrange(1, 2**64))]
    shape = rng.choices(["ordinary", "exact2R", "justwider", "ratio20", "tiny", "huge", "step"],
                        [70, 5, 6, 5, 4, 4, 6])[0]
    if shape == "ordinary":
        cat, dist, rmin, rmax = distribution(rng)
        args += dist
        box(rng, rmax, args)
        if rng.random() < 0.1:
            cat = "neck-" + cat
            args += ["--neck", g(rmin * rng.uniform(0, 0.9))]
    elif shape in ("exact2R", "justwider"):
        cat = "mono"
        r = rng.choice([1.0, 0.5, 7.0, 0.1, 3.3, rng.uniform(0.01, 100)])
        if shape == "exact2R":
            w = 2 * r
        else:
            w = 2 * r * rng.choice([1 + 2**-52, 1 + 1e-12, 1 + 1e-9, 1 + 1e-6, 1.001, 1.3, 1.5, 1.99, 1.999999, 2.0])
        rmax = r
        args += ["--radius", g(r), "--width", g(w)]
        if rng.random() < 0.5:
            args += ["--count", str(rng.randint(1, 400))]
        else:
            args += ["--height", g(r * rng.uniform(2, 400))]
        if rng.random() < 0.3:
            args += ["--method", "step"]
            cat = "step-mono"
    elif shape == "ratio20":
        r = rng.uniform(0.5, 1.5)
        k = rng.randrange(3)
        if k == 0:
            cat, dist = "uniform", ["--radius", g(r) + ":" + g(20 * r)]
        elif k == 1:
            cat, dist = "mixture", ["--mixture", "%s:%s,%s:%s" % (g(r), g(rng.uniform(0.8, 0.99)), g(20 * r),
                                                                g(rng.uniform(0.01, 0.2)))]
        else:
            cat, dist = "lognormal", ["--lognormal", g(4.5 * r) + ":0.8", "--radius", g(r) + ":" + g(20 * r)]
        rmax = 20 * r
        args += dist + ["--width", g(20 * r * rng.uniform(2.5, 8))]
        if rng.random() < 0.5:
            args += ["--count", str(rng.randint(50, 1500))]
        else:
            args += ["--height", g(20 * r * rng.uniform(1.5, 4))]
    elif shape in ("tiny", "huge"):
        scale = 1e-5 if shape == "tiny" else 1e4
        w = 1e-3 if shape == "tiny" else 1e6
        cat, dist, rmin, rmax = distribution(rng, scale)
        if cat == "sieve":  # the sieve files are in unit radii
            cat, dist, rmin, rmax = "uniform", ["--radius", g(1.5 * scale) + ":" + g(4 * scale)], 1.5 * scale, 4 * scale
        args += dist + ["--width", g(w)]
        if rng.random() < 0.4:
            args += ["--count", str(rng.randint(1, 1500))]
        else:
            args += ["--height", g(w * rng.uniform(0.2, 0.6))]
    else:  # the paper's stepped fall: small boxes, it is slow
        cat, dist, rmin, rmax = distribution(rng)
        cat = "step-" + cat
        w = rmax * rng.uniform(6, 16)
        args += dist + ["--method", "step", "--width", g(w), "--height", g(w * rng.uniform(0.5, 1))]
        if rng.random() < 0.5:
            args += ["--dy", g(rmin * rng.uniform(0.005, 0.05))]
    if rng.random() < 0.08:
        args += ["--eps", g(rng.choice([0.0, 1e-9, 1e-4]) * rmax)]
    if rng.random() < 0.1:
        args += ["--format", rng.choice(["npy", "both"])]
    return "%d %s %s %s" % (i, cat, shape, " ".join(args))


if __name__ == "__main__":
    n = int(sys.argv[1])
    SIEVE_DIR = sys.argv[2]
    for i in range(1, n + 1):
        print(case(i))
