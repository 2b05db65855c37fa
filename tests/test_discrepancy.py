#!/usr/bin/python3
"""ssgen --stats against scipy: the discrepancies must equal scipy.stats.qmc.discrepancy
(methods 'L2-star', 'CD', 'WD') on the same float points to 1e-4 relative (and with --format
f64 on the exact doubles), and min_distance
and rho must equal a k-d tree's nearest pair and the Lagae-Dutre normalisation. Covers both
paths of ss_discrepancy (exact for n <= 256, O(n log n) above) and every sampler built in.
Prints '#result P F'."""
import math
import os
import subprocess
import sys

import numpy as np
from scipy.spatial import cKDTree
from scipy.stats import qmc

BUILD = os.environ.get("BUILD", "build")
SSGEN = os.path.join(BUILD, "ssgen")
SIZES = [1, 2, 7, 256, 257, 1500]  # both sides of SS_DISCREPANCY_EXACT_MAX = 256
REL = 1e-4

passed = failed = 0


def check(ok, msg):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAIL " + msg)


def run(args):
    return subprocess.run([SSGEN] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def close(a, b, rel=REL):
    return abs(a - b) <= rel * max(abs(a), abs(b)) + 1e-300


def compare(name, n, seed):
    p = run([name, str(n), "--seed", str(seed), "--format", "bin"])
    check(p.returncode == 0, "%s %d: ssgen exit %d %s" % (name, n, p.returncode,
                                                         p.stderr.decode()))
    if p.returncode != 0:
        return
    x = np.frombuffer(p.stdout, dtype="<f4").astype(np.float64).reshape(-1, 2)
    s = run([name, str(n), "--seed", str(seed), "--stats"])
    check(s.returncode == 0, "%s %d --stats: exit %d" % (name, n, s.returncode))
    if s.returncode != 0:
        return
    lines = s.stdout.decode().split()
    kv = dict(l.split("=", 1) for l in lines)
    keys = [l.split("=", 1)[0] for l in lines]
    check(keys[:6] == ["n", "l2star", "centered", "wraparound", "min_distance", "rho"],
          "%s %d: keys %s" % (name, n, keys))
    m = len(x)
    check(int(kv["n"]) == m, "%s %d: n=%s, %d points" % (name, n, kv["n"], m))
    for key, method in (("l2star", "L2-star"), ("centered", "CD"), ("wraparound", "WD")):
        ref = qmc.discrepancy(x, method=method)
        got = float(kv[key])
        check(close(got, ref), "%s n=%d seed=%d %s: ssgen %.12g scipy %.12g"
              % (name, n, seed, key, got, ref))
    if m >= 2:
        d, _ = cKDTree(x).query(x, k=2)
        dmin = float(d[:, 1].min())
        got = float(kv["min_distance"])
        check(close(got, dmin, 1e-9), "%s %d: min_distance %.12g, kd-tree %.12g"
              % (name, n, got, dmin))
        rho = dmin / math.sqrt(2.0 / (math.sqrt(3.0) * m))
        check(close(float(kv["rho"]), rho, 1e-9), "%s %d: rho %s, expected %.12g"
              % (name, n, kv["rho"], rho))
    else:
        check(kv["min_distance"] == "inf", "%s 1: min_distance of one point" % name)


def main():
    if not os.access(SSGEN, os.X_OK):
        print("FAIL %s is not built" % SSGEN)
        print("#result 0 1")
        return 1
    tested = []
    listed = run(["--list"])  # every sampler of this build
    check(listed.returncode == 0, "ssgen --list: exit %d" % listed.returncode)
    for name in listed.stdout.decode().split():
        tested.append(name)
        for n in SIZES:
            compare(name, n, 12345)
        if name == "random":
            compare(name, 4096, 1)
    check("random" in tested, "random was not tested")
    # --stats --format f64 (or u32): the figures of the exact doubles u / 2^32, scipy's on them
    for name in ("sobol", "pmj02"):
        p = run([name, "1000", "--seed", "3", "--format", "f64"])
        x = np.frombuffer(p.stdout, dtype="<f8").astype(np.float64).reshape(-1, 2)
        s = run([name, "1000", "--seed", "3", "--format", "f64", "--stats"])
        kv = dict(l.split("=", 1) for l in s.stdout.decode().split())
        for key, method in (("l2star", "L2-star"), ("centered", "CD"), ("wraparound", "WD")):
            ref = qmc.discrepancy(x, method=method)
            check(len(x) == 1000 and close(float(kv[key]), ref),
                  "%s 1000 --format f64 --stats %s: %s, scipy on the doubles %.17g"
                  % (name, key, kv.get(key), ref))
    print("[discrepancy] samplers compared with scipy: %s" % " ".join(tested))
    print("#result %d %d" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
