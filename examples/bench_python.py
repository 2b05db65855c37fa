#!/usr/bin/python3
"""examples/bench_python.py - the Python module (examples/python/stratsamp.py, call overhead
included) against scipy.stats.qmc in the same run: a step of `make bench`.

usage: bench_python.py [--quick] [--lib build/libstratsamp.so] [--out build/bench]

  - scrambled Sobol' at n = 2^20 (2^18 with --quick): Sampler("sobol").random(n) against
    qmc.Sobol(d=2, scramble=True).random(n), each engine made inside the timing (what a user
    writes), and pmj02 against the same Sobol' figure: warm (a fresh interpreter, a first
    call of each, then the tries) and first call (a fresh interpreter for each try, the
    imports outside the timing). The warm interpreter runs with glibc told to keep the memory
    it was given (KEEP), so that a warm call touches no fresh page on either side: on a
    virtual machine a page faulted in can cost more than the points on it, and which side
    pays for it depends on the order of the calls (scipy's temporaries make the allocator
    give memory back). The warm figures are then the computation and the call overhead.
    "alone": each side warm in an interpreter of its own with the default allocator, as a
    loop calling it sees it (faults included: scipy's temporaries cause more). The first
    calls keep everything (faults, scipy's direction numbers, the module's first calls);
  - Poisson disk at n = 5000 (1000 with --quick; scipy takes seconds there): our bridson
    (Bridson's method, the one scipy's PoissonDisk implements) and poisson (dart throwing,
    maximal) against qmc.PoissonDisk(d=2, radius=ss_bridson_radius(n)).random(n); per point
    returned (neither returns exactly n).
Each figure is the best of 3 tries, interleaved, in CPU time (time.process_time: the
machine's other load does not count). Writes OUT/python.csv
(subject,baseline,n,subject_ns_per_point,baseline_ns_per_point,ratio,subject_points,
baseline_points) and prints the table with the issue's targets (>= 3x scipy's Sobol', aim
5x; >= 1000x its PoissonDisk with bridson; poisson, maximal dart throwing, is printed without a target). Skips, saying so, where numpy or scipy is missing."""
import argparse
import ctypes
import csv
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser(description="stratsamp.py against scipy.stats.qmc")
ap.add_argument("--quick", action="store_true")
ap.add_argument("--lib", default=os.path.join(HERE, "..", "build", "libstratsamp.so"))
ap.add_argument("--out", default=os.path.join(HERE, "..", "build", "bench"))
ap.add_argument("--part", choices=["warm", "alone-scipy", "alone-stratsamp", "first-scipy", "first-stratsamp"],
                help=argparse.SUPPRESS)
ap.add_argument("--seed", type=int, default=0, help=argparse.SUPPRESS)
args = ap.parse_args()
try:
    import numpy  # noqa: F401
    from scipy.stats import qmc
except ImportError as e:
    print("python bench skipped: %s (numpy and scipy for %s)" % (e, sys.executable))
    sys.exit(0)
os.environ["STRATSAMP_LIB"] = os.path.abspath(args.lib)
sys.path.insert(0, os.path.join(HERE, "python"))
import stratsamp  # noqa: E402

TRIES = 3
N_SOBOL = 1 << (18 if args.quick else 20)
N_PD = 1000 if args.quick else 5000
# glibc's tunables for "no fresh page": large blocks from the heap, never given back
KEEP = {"MALLOC_MMAP_THRESHOLD_": str(1 << 25), "MALLOC_TRIM_THRESHOLD_": str(1 << 40)}


def cpu(fn):
    t = time.process_time()
    x = fn()
    return time.process_time() - t, len(x)


def best(fns):
    """Each function TRIES times, interleaved: the least time of each, and its point count."""
    res = [(float("inf"), 0)] * len(fns)
    for t in range(TRIES):
        for i, fn in enumerate(fns):
            s, m = cpu(lambda: fn(t))
            if s < res[i][0]:
                res[i] = (s, m)
    return res


SOBOL = [lambda t: qmc.Sobol(d=2, scramble=True, seed=t).random(N_SOBOL),
         lambda t: stratsamp.Sampler("sobol", seed=t).random(N_SOBOL),
         lambda t: stratsamp.Sampler("pmj02", seed=t).random(N_SOBOL)]
if args.part == "warm":  # a first call of each, then the tries
    for fn in SOBOL:
        fn(99)
    print(" ".join("%r %d" % r for r in best(SOBOL)))
    sys.exit(0)
if args.part and args.part.startswith("alone"):  # one side alone: a first call, then the tries
    fn = SOBOL[0 if args.part == "alone-scipy" else 1]
    fn(99)
    print("%r %d" % best([fn])[0])
    sys.exit(0)
if args.part:  # the first call of a fresh interpreter
    print("%r %d" % cpu(lambda: SOBOL[0 if args.part == "first-scipy" else 1](args.seed)))
    sys.exit(0)


def part(name, env, seed=0):
    """This script's --part name in a fresh interpreter; its figures as (seconds, points)."""
    cmd = [sys.executable, os.path.abspath(__file__), "--part", name, "--seed", str(seed),
           "--lib", args.lib] + (["--quick"] if args.quick else [])
    v = subprocess.run(cmd, stdout=subprocess.PIPE, check=True, env=env).stdout.split()
    return [(float(v[i]), int(v[i + 1])) for i in range(0, len(v), 2)]


rows = []


def row(subject, baseline, n, sub, base):
    ns_s, ns_b = sub[0] / sub[1] * 1e9, base[0] / base[1] * 1e9
    rows.append({"subject": subject, "baseline": baseline, "n": n,
                 "subject_ns_per_point": "%.4g" % ns_s, "baseline_ns_per_point": "%.4g" % ns_b,
                 "ratio": "%.4g" % (ns_b / ns_s), "subject_points": sub[1], "baseline_points": base[1]})


default = {k: v for k, v in os.environ.items() if k not in KEEP}
sc, ss, sp = part("warm", dict(default, **KEEP))
row("stratsamp sobol", "scipy Sobol (warm)", N_SOBOL, ss, sc)
row("stratsamp pmj02", "scipy Sobol (warm)", N_SOBOL, sp, sc)
al = [part(who, default)[0] for who in ("alone-scipy", "alone-stratsamp")]
row("stratsamp sobol (alone)", "scipy Sobol (warm, alone)", N_SOBOL, al[1], al[0])
fc = [(float("inf"), 0), (float("inf"), 0)]
for t in range(TRIES):
    for i, who in enumerate(("first-scipy", "first-stratsamp")):
        r = part(who, default, t)[0]
        if r[0] < fc[i][0]:
            fc[i] = r
row("stratsamp sobol (first call)", "scipy Sobol (first call)", N_SOBOL, fc[1], fc[0])
# Poisson disk
lib = stratsamp._lib
lib.ss_bridson_radius.restype = ctypes.c_double
lib.ss_bridson_radius.argtypes = [ctypes.c_uint32]
radius = lib.ss_bridson_radius(N_PD)
pd, br, po = best([lambda t: qmc.PoissonDisk(d=2, radius=radius, seed=t).random(N_PD),
                   lambda t: stratsamp.Sampler("bridson", seed=t).random(N_PD),
                   lambda t: stratsamp.Sampler("poisson", seed=t).random(N_PD)])
row("stratsamp bridson", "scipy PoissonDisk", N_PD, br, pd)
row("stratsamp poisson", "scipy PoissonDisk", N_PD, po, pd)

os.makedirs(args.out, exist_ok=True)
path = os.path.join(args.out, "python.csv")
with open(path, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
print("\nthe Python module against scipy.stats.qmc (scipy %s), same run, best of %d, CPU time, "
      "call overhead included:" % (__import__("scipy").__version__, TRIES))
print("%-30s %-36s %8s %10s %10s %9s" % ("subject", "baseline", "n", "ns/point", "baseline", "ratio"))
for r in rows:
    print("%-30s %-36s %8d %10s %10s %8sx" % (r["subject"], r["baseline"], r["n"], r["subject_ns_per_point"],
                                              r["baseline_ns_per_point"], r["ratio"]))
tg = {(r["subject"], r["baseline"]): float(r["ratio"]) for r in rows}
for key, want in ((("stratsamp sobol", "scipy Sobol (warm)"), 3),
                  (("stratsamp sobol (alone)", "scipy Sobol (warm, alone)"), 3),
                  (("stratsamp sobol (first call)", "scipy Sobol (first call)"), 3),
                  (("stratsamp bridson", "scipy PoissonDisk"), 1000)):
    print("target: %s >= %dx %s: %.4gx, %s" % (key[0], want, key[1], tg[key], "met" if tg[key] >= want else "missed"))
# poisson is maximal dart throwing, not the method PoissonDisk implements (bridson is): no target
print("(stratsamp poisson, maximal dart throwing, against scipy PoissonDisk: %.4gx; no target, "
      "bridson is the comparable pair)" % tg[("stratsamp poisson", "scipy PoissonDisk")])
print("wrote %s" % path)
