#!/usr/bin/python3
"""examples/python/stratsamp.py over $BUILD/libstratsamp.so, as a numpy user calls it:
  - kinds() is `ssgen --list`; Sampler(k, seed).random(n) is byte for byte `ssgen k n --seed
    S --format f64` (ss_generate_d) for every kind, float64, (n, 2), C-contiguous;
  - the progressive kinds continue their sequence across calls (both ways the library
    computes a continuation: the tail of a longer run, and points computed alone far into
    the sequence), fast_forward skips points, reset starts again; ss_kind_progressive's kinds
    are prefix-consistent; the set kinds give the next seed's set each call (mod 2^32);
  - errors are exceptions with the library's message and code (unknown kind, too many
    points before any allocation, points outside [0, 1], one point for min_distance) and
    ValueError/TypeError for bad Python arguments;
  - discrepancy equals scipy.stats.qmc.discrepancy (to scipy's rounding; within 1e-14 of an
    exactly summed reference), and the figures equal ssgen's: --stats (discrepancies,
    min_distance, rho: the same doubles, the same bits) and --spectrum (nu_eff, oscillation,
    the radial table) on the same sets.
Skipped, with a line saying so, where numpy is missing; the scipy comparisons where scipy is.
Prints '#result P F'."""
import math
import os
import subprocess
import sys

passed = failed = 0


def check(ok, msg):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAIL python: " + msg)


try:
    import numpy as np
except ImportError:
    print("SKIP python: numpy is not installed for %s (apt-get install python3-numpy): "
          "examples/python/stratsamp.py not tested" % sys.executable)
    print("#result 0 0")
    sys.exit(0)

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
BUILD = os.environ.get("BUILD", "build")
SSGEN = os.path.join(BUILD, "ssgen")
LIB = os.path.join(BUILD, "libstratsamp.so")
if not os.path.exists(LIB) or not os.access(SSGEN, os.X_OK):
    print("FAIL python: %s or %s is not built (make builds both)" % (LIB, SSGEN))
    print("#result 0 1")
    sys.exit(1)
os.environ["STRATSAMP_LIB"] = LIB
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
import stratsamp  # noqa: E402

try:
    from scipy.stats import qmc
except ImportError:
    qmc = None
    print("SKIP python: scipy is not installed: the comparisons with scipy.stats.qmc skipped")


def ssgen(*args):
    p = subprocess.run([SSGEN] + [str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    check(p.returncode == 0, "ssgen %s: exit %d %s" % (" ".join(map(str, args)), p.returncode,
                                                        p.stderr.decode().strip()))
    return p.stdout


def f64(*args):
    return np.frombuffer(ssgen(*args), dtype="<f8").reshape(-1, 2)


def raises(exc, fn, *args, **kw):
    try:
        fn(*args, **kw)
    except exc as e:
        return e
    return None


lib = stratsamp._lib
kinds = stratsamp.kinds()
check(kinds == ssgen("--list").decode().split(), "kinds() %s is not ssgen --list" % kinds)
progressive = [k for k in kinds if stratsamp.Sampler(k).progressive]
check("sobol" in progressive and "jittered" not in progressive and "pmj02bn" in progressive,
      "progressive kinds: %s" % progressive)

# ---- every kind: exactly ss_generate_d ---------------------------------------------------------
for k in kinds:
    for n in (1, 1000):
        x = stratsamp.Sampler(k, seed=7).random(n)
        ref = ssgen(k, n, "--seed", 7, "--format", "f64")
        check(x.dtype == np.float64 and x.ndim == 2 and x.shape[1] == 2 and x.flags.c_contiguous,
              "%s %d: dtype %s shape %s" % (k, n, x.dtype, x.shape))
        check(x.astype("<f8").tobytes() == ref and len(x) > 0,
              "%s %d --seed 7: not the bytes of ssgen --format f64" % (k, n))
    w = np.frombuffer(ssgen(k, 100, "--seed", 7, "--format", "u32"), dtype="<u4").reshape(-1, 2)
    check(np.array_equal(stratsamp.generate(k, 100, seed=7), w / 4294967296.0),
          "%s: generate() is not the words / 2^32" % k)

# ---- sequences continue, sets take the next seed ----------------------------------------------
for k in kinds:
    whole = stratsamp.generate(k, 3200, seed=11)
    s = stratsamp.Sampler(k, seed=11)
    if k in progressive:
        check(np.array_equal(stratsamp.generate(k, 200, seed=11), whole[:200]),
              "%s: ss_kind_progressive, but 200 points are not the prefix of 3200" % k)
        parts = [s.random(m) for m in (10, 90, 3000, 20, 1, 0)]
        check(np.array_equal(np.vstack(parts), whole[:3121]),
              "%s: random(10, 90, 3000, 20, 1, 0) is not the sequence's first 3121 points" % k)
        check(s.num_generated == 3121, "%s: num_generated %d" % (k, s.num_generated))
        check(np.array_equal(s.reset().fast_forward(3100).random(100), whole[3100:3200]),
              "%s: fast_forward(3100) then random(100) is not points 3100..3199" % k)
        check(np.array_equal(s.reset().random(50), whole[:50]), "%s: reset() does not restart" % k)
        check(np.array_equal(s.reset().random_base2(5), whole[:32]), "%s: random_base2(5)" % k)
    else:
        a, b = s.random(300), s.random(300)
        check(np.array_equal(a, stratsamp.generate(k, 300, seed=11)) and
              np.array_equal(b, stratsamp.generate(k, 300, seed=12)),
              "%s: two random(300) are not the sets of seeds 11 and 12" % k)
        check(np.array_equal(s.fast_forward(300).random(300), stratsamp.generate(k, 300, seed=14)),
              "%s: fast_forward skips not one set" % k)
        check(np.array_equal(s.reset().random(300), a), "%s: reset() does not restart" % k)
        t = stratsamp.Sampler(k, seed=0xffffffff)
        t.random(5)
        check(np.array_equal(t.random(5), stratsamp.generate(k, 5, seed=0)), "%s: the seed does not wrap" % k)
    check(stratsamp.Sampler(k).random(0).shape == (0, 2), "%s: random(0)" % k)
if "poisson" in kinds:
    p = stratsamp.Sampler("poisson", seed=1).random(1000)
    check(0 < len(p) <= 1000, "poisson random(1000): %d points" % len(p))

# ---- errors: the library's message and code ----------------------------------------------------
def strerror(code):
    return lib.ss_strerror(code).decode()


e = raises(stratsamp.StratsampError, stratsamp.Sampler, "nosuch")
check(e is not None and str(e).endswith(strerror(e.code)) and e.code == -4 and "nosuch" in str(e),
      "Sampler('nosuch'): %r" % e)
e = raises(stratsamp.StratsampError, stratsamp.Sampler("sobol").random, 1 << 31)
check(e is not None and e.code == -3 and str(e).endswith(strerror(-3)), "random(2^31): %r" % e)
e = raises(stratsamp.StratsampError, stratsamp.Sampler("sobol").fast_forward((1 << 32) - 1).random, 2)
check(e is not None and e.code == -3, "random(2) after 2^32 - 1 points: %r" % e)
e = raises(stratsamp.StratsampError, stratsamp.discrepancy, np.array([[0.5, 1.5]]))
check(e is not None and e.code == -7 and str(e).endswith(strerror(-7)), "discrepancy outside [0,1]: %r" % e)
e = raises(stratsamp.StratsampError, stratsamp.discrepancy, np.array([[0.5, np.nan]]))
check(e is not None and e.code == -7, "discrepancy of NaN: %r" % e)
e = raises(stratsamp.StratsampError, stratsamp.min_distance, np.array([[0.5, 0.5]]))
check(e is not None and e.code == -2, "min_distance of one point: %r" % e)
for fn, args in ((stratsamp.Sampler, ("sobol", -1)), (stratsamp.Sampler, ("sobol", 1 << 32)),
                 (stratsamp.discrepancy, (np.zeros((4, 3)),)), (stratsamp.discrepancy, (np.zeros((0, 2)),)),
                 (stratsamp.radial_power, (np.zeros((4, 2)), 0)), (stratsamp.radial_power, (np.zeros((4, 2)), 2049)),
                 (stratsamp.integrate, (np.zeros((4, 2)), "nosuch")), (stratsamp.Sampler("sobol").random, (-1,))):
    check(raises(ValueError, fn, *args) is not None, "%s%r does not raise ValueError" % (fn.__name__, args))
check(raises(ValueError, stratsamp.Sampler, "sobol", d=3) is not None, "Sampler(d=3)")
check(raises(ValueError, stratsamp.discrepancy, np.zeros((4, 2)), method="MD") is not None, "method MD")
check(raises(TypeError, stratsamp.Sampler("sobol").random, 1.5) is not None, "random(1.5)")
check(raises(TypeError, stratsamp.Sampler, 3) is not None, "Sampler(3)")

# ---- the analysis: scipy's and ssgen's figures ------------------------------------------------
for k in kinds:
    for n in (1, 7, 256, 257, 1500):
        x = stratsamp.Sampler(k, seed=3).random(n)
        st = dict(l.split("=", 1) for l in ssgen(k, n, "--seed", 3, "--format", "f64", "--stats").decode().split())
        for key, method in (("l2star", "L2-star"), ("centered", "CD"), ("wraparound", "WD")):
            got = stratsamp.discrepancy(x, method=method)
            check(got == float(st[key]), "%s %d %s: %r, ssgen --stats %s" % (k, n, method, got, st[key]))
            if qmc is not None:
                ref = qmc.discrepancy(x, method=method)
                check(abs(got - ref) <= 1e-12 + 1e-9 * abs(ref),
                      "%s %d %s: %.17g, scipy %.17g" % (k, n, method, got, ref))
        if len(x) > 1:
            check(stratsamp.min_distance(x) == float(st["min_distance"]) and stratsamp.rho(x) == float(st["rho"]),
                  "%s %d: min_distance/rho %r %r, ssgen %s %s" % (k, n, stratsamp.min_distance(x),
                                                                 stratsamp.rho(x), st["min_distance"], st["rho"]))
# CD^2 against an exactly summed reference (scipy's plain sums are off by about 1e-13 here)
x = stratsamp.Sampler("pmj02", seed=1).random(1024)
a = np.abs(x - 0.5)
t1 = math.fsum(np.prod(1 + a / 2 - a * a / 2, axis=1).tolist())
t2 = math.fsum(math.fsum(np.prod(1 + a[i] / 2 + a / 2 - np.abs(x[i] - x) / 2, axis=1).tolist())
               for i in range(len(x)))
exact = (13.0 / 12) ** 2 - 2.0 / 1024 * t1 + t2 / 1024 ** 2
got = stratsamp.discrepancy(x, method="CD")
check(abs(got - exact) < 1e-14, "pmj02 1024 CD: %.17g, exactly summed %.17g" % (got, exact))

# the spectrum: ssgen --spectrum's figures on the same sets
for k in ("random", "jittered", "dartstrat-jittered"):
    if k not in kinds:
        continue
    sets = [stratsamp.Sampler(k, seed=5 + i).random(256) for i in range(4)]  # --sets: seeds 5..8
    out = ssgen(k, 256, "--seed", 5, "--sets", 4, "--format", "f64", "--spectrum").decode().splitlines()
    kv = dict(l.split("=", 1) for l in out if "=" in l)
    table = np.array([[float(v) for v in l.split()] for l in out if l and l[0] != "#" and "=" not in l])
    nu, osc = stratsamp.spectral_stats(sets)
    check(nu == float(kv["nu_eff"]) and osc == float(kv["oscillation"]),
          "%s: spectral_stats %r %r, ssgen %s %s" % (k, nu, osc, kv["nu_eff"], kv["oscillation"]))
    mean, an = stratsamp.radial_power(np.array(sets))
    check(len(mean) == 65 and len(table) == 64 and np.allclose(mean[1:], table[:, 2], rtol=1e-8, atol=0)
          and np.allclose(an[1:], table[:, 3], rtol=1e-8, atol=1e-300),
          "%s: radial_power differs from ssgen --spectrum's table" % k)
    p = stratsamp.periodogram(sets[0], 16)
    check(p.shape == (33, 33) and abs(p[16, 16] - 256) < 1e-9 and np.allclose(p, p[::-1, ::-1]),
          "%s: periodogram: shape %s, DC %r, not symmetric" % (k, p.shape, p[16, 16]))

# integrands
check(stratsamp.integrands()[0] == "disc" and stratsamp.integrand_reference("disc") == 0.5,
      "integrands %s" % stratsamp.integrands())
x = stratsamp.Sampler("sobol", seed=2).random(4096)
est = stratsamp.integrate(x, "gaussian")
ref = math.fsum(np.exp(-(x[:, 0] ** 2 + x[:, 1] ** 2)).tolist()) / len(x)
check(abs(est - ref) < 1e-15 and abs(est - stratsamp.integrand_reference("gaussian")) < 1e-5,
      "integrate gaussian %r, here %r, exact %r" % (est, ref, stratsamp.integrand_reference("gaussian")))

print("[python] kinds: %s; progressive: %s" % (" ".join(kinds), " ".join(progressive)))
print("#result %d %d" % (passed, failed))
sys.exit(1 if failed else 0)
