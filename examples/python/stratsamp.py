"""stratsamp for numpy users: the samplers and the analysis of stratsamp.h, shaped like
scipy.stats.qmc, over build/libstratsamp.so (ctypes; `make` builds the library, nothing is
compiled at import time and nothing needs installing).

    import stratsamp                                   # instead of: from scipy.stats import qmc
    x = stratsamp.Sampler("pmj02", seed=1).random(1024)  # qmc.Sobol(d=2, seed=1).random(1024)
    stratsamp.discrepancy(x, method="CD")              # = qmc.discrepancy(x, method="CD")
    stratsamp.rho(x), stratsamp.radial_power(x)

Sampler(kind, seed=0).random(n) returns an (n, 2) float64 array holding exactly the doubles of
ss_generate_d (u / 2^32 of the 32-bit fixed-point words); `stratsamp.kinds()` names the kinds of
the library. The library is found at $STRATSAMP_LIB, else beside this file, else at
../../build/libstratsamp.so from it (the repository's build directory). Errors of the library
raise StratsampError (a ValueError) carrying its ss_strerror message and code; out of memory
raises MemoryError.
"""
import ctypes
import math
import os

import numpy as np

__all__ = ["Sampler", "StratsampError", "kinds", "generate", "discrepancy", "min_distance",
           "rho", "periodogram", "radial_power", "spectral_stats", "integrands",
           "integrand_reference", "integrate"]

_ERR_TOO_LARGE, _ERR_NOMEM = -3, -6  # ss_result's SS_ERR_TOO_LARGE, SS_ERR_NOMEM
_MAX_R = 2048  # SS_PERIODOGRAM_MAX_R


def _load():
    here = os.path.dirname(os.path.abspath(__file__))
    tried = [os.environ["STRATSAMP_LIB"]] if os.environ.get("STRATSAMP_LIB") else []
    tried += [os.path.join(here, "libstratsamp.so"),
              os.path.join(here, "..", "..", "build", "libstratsamp.so")]
    for path in tried:
        if os.path.exists(path):
            return ctypes.CDLL(os.path.abspath(path))
    raise ImportError("stratsamp: libstratsamp.so not found (tried %s): run `make` in the "
                      "repository, or set STRATSAMP_LIB to the library's path" % ", ".join(tried))


_lib = _load()
_u32, _int, _dbl, _ptr = ctypes.c_uint32, ctypes.c_int, ctypes.c_double, ctypes.c_void_p
_pdbl = ctypes.POINTER(ctypes.c_double)
for _name, _res, _args in (
        ("ss_strerror", ctypes.c_char_p, [_int]),
        ("ss_kind_name", ctypes.c_char_p, [_int]),
        ("ss_kind_from_name", _int, [ctypes.c_char_p, ctypes.POINTER(_int)]),
        ("ss_kind_available", _int, [_int]),
        ("ss_kind_progressive", _int, [_int]),
        ("ss_generate_d", _int, [_int, _u32, _u32, _ptr]),
        ("ss_generate_u32", _int, [_int, _u32, _u32, _ptr]),
        ("ssp_range_d", _int, [_int, _u32, _u32, _u32, _ptr]),
        ("ss_discrepancy", _int, [_int, _ptr, _u32, _pdbl]),
        ("ss_min_distance", _int, [_ptr, _u32, _int, _pdbl]),
        ("ss_rho", _dbl, [_dbl, _u32]),
        ("ss_periodogram_add", _int, [_ptr, _u32, _int, _ptr]),
        ("ss_radial_power", _int, [_ptr, _int, _ptr, _ptr]),
        ("ss_spectral_stats", _int, [_ptr, _int, _u32, _pdbl, _pdbl]),
        ("ss_integrand_name", ctypes.c_char_p, [_int]),
        ("ss_integrand_reference", _int, [_int, _pdbl]),
        ("ss_integrate", _int, [_int, _ptr, _u32, _pdbl])):
    _f = getattr(_lib, _name)
    _f.restype, _f.argtypes = _res, _args


class StratsampError(ValueError):
    """An error code of the library: .code is the ss_result, the message ss_strerror's."""

    def __init__(self, code, what):
        self.code = code
        ValueError.__init__(self, "%s: %s" % (what, _lib.ss_strerror(code).decode()))


def _check(r, what):
    if r < 0:
        if r == _ERR_NOMEM:
            raise MemoryError("%s: %s" % (what, _lib.ss_strerror(r).decode()))
        raise StratsampError(r, what)
    return r


def kinds():
    """The names of the kinds compiled into the library, in ss_kind order."""
    out, k = [], 0
    while True:
        name = _lib.ss_kind_name(k)
        if name is None:
            return out
        if _lib.ss_kind_available(k):
            out.append(name.decode())
        k += 1


def _kind(name):
    k = _int()
    if not isinstance(name, str):
        raise TypeError("the kind is a name (str), one of stratsamp.kinds(), not %r" % (name,))
    _check(_lib.ss_kind_from_name(name.encode(), ctypes.byref(k)), "kind %r (one of %s)"
           % (name, ", ".join(kinds())))
    return k.value


def _count(n, what):
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise TypeError("%s: n must be an integer, not %r" % (what, n))
    n = int(n)
    if n < 0 or n > 0xffffffff:
        raise ValueError("%s: n must be 0 .. 2^32 - 1, not %d" % (what, n))
    return n


def _seed(seed):
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= int(seed) <= 0xffffffff:
        raise ValueError("seed must be an integer 0 .. 2^32 - 1, not %r" % (seed,))
    return int(seed)


def _generate(kind, seed, first, n, what):
    if n > 0x7fffffff or first > 0xffffffff:  # the library's limits, before numpy allocates
        raise StratsampError(_ERR_TOO_LARGE, what)
    out = np.empty((n, 2), dtype=np.float64)
    if n == 0:
        return out
    if first == 0:
        r = _lib.ss_generate_d(kind, seed, n, out.ctypes.data)
    else:
        r = _lib.ssp_range_d(kind, seed, first, n, out.ctypes.data)
    r = _check(r, what)
    return out if r == n else out[:r]  # poisson and bridson: at most n


def generate(kind, n, seed=0):
    """ss_generate_d(kind, seed, n) as an (m, 2) float64 array: m = n, except poisson and
    bridson (at most n)."""
    return _generate(_kind(kind), _seed(seed), 0, _count(n, "generate"), "generate(%r, %d)" % (kind, n))


class Sampler:
    """A stratsamp kind as a scipy.stats.qmc engine in two dimensions.

    Sampler(kind, seed=0) -- kind: a name of stratsamp.kinds() ("pmj02", "sobol", "jittered",
    "dartstrat-jittered", ...); seed: 0 .. 2^32 - 1; d: accepted for scipy's signature, 2 only.

    random(n) returns an (n, 2) float64 array of exactly ss_generate_d's values. For the
    progressive kinds (the sequences: `progressive` is True) each call continues the
    sequence: random(m) then random(n) give points 0..m-1 and m..m+n-1 of ss_generate_d(kind,
    seed, m + n), as scipy's Sobol and Halton continue theirs; fast_forward(n) skips n points.
    For the set kinds (jittered, poisson, dartstrat, ...: an n-point set is not a prefix of a
    larger one) each call is a new independent set, of the next seed: the k-th call (from 0)
    gives ss_generate_d(kind, seed + k mod 2^32, n), as scipy's LatinHypercube draws a new set
    each call; fast_forward(n) skips one set, as scipy's engines without a sequence do
    (random(n) drawn and dropped). poisson and bridson give at most n points (the radius is
    chosen from n), as scipy's PoissonDisk does. reset() goes back to the first point (or
    set); num_generated counts the points returned since.
    """

    def __init__(self, kind, seed=0, *, d=2):
        if d != 2:
            raise ValueError("stratsamp's samplers are two-dimensional: d must be 2, not %r" % (d,))
        self.kind = kind
        self._k = _kind(kind)
        self.seed = _seed(seed)
        self.d = 2
        self.progressive = bool(_lib.ss_kind_progressive(self._k))
        self.reset()

    def __repr__(self):
        return "stratsamp.Sampler(%r, seed=%d)" % (self.kind, self.seed)

    def reset(self):
        """Back to the first point of the sequence (or the first set); returns self."""
        self._next = 0  # the next index (sequences) or set (sets)
        self.num_generated = 0
        return self

    def random(self, n=1):
        """The next n points as an (n, 2) float64 array (see the class)."""
        n = _count(n, "%r.random" % self)
        if self.progressive:
            x = _generate(self._k, self.seed, self._next, n, "%r.random(%d) after %d points"
                          % (self, n, self._next))
            self._next += n
        else:
            x = _generate(self._k, (self.seed + self._next) & 0xffffffff, 0, n,
                          "%r.random(%d)" % (self, n))
            self._next += 1 if n else 0
        self.num_generated += len(x)
        return x

    def random_base2(self, m):
        """random(2**m), as scipy's Sobol.random_base2."""
        return self.random(1 << _count(m, "random_base2"))

    def fast_forward(self, n):
        """Skips n points of a sequence, or one set of a set kind (see the class); returns self."""
        n = _count(n, "%r.fast_forward" % self)
        if self.progressive:
            self._next += n
        elif n:
            self._next += 1
        self.num_generated += n
        return self


# ---- analysis ---------------------------------------------------------------------------------

def _points(sample, what):
    x = np.ascontiguousarray(sample, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] != 2:
        raise ValueError("%s: the sample must be an (n, 2) array, not of shape %s" % (what, x.shape))
    if len(x) == 0 or len(x) > 0x7fffffff:
        raise ValueError("%s: the sample must hold 1 .. 2^31 - 1 points, not %d" % (what, len(x)))
    return x


def _sets(samples, what):
    """One (n, 2) array, or several sets: a sequence of them, or a (k, n, 2) array."""
    if isinstance(samples, np.ndarray) and samples.ndim == 3:
        samples = list(samples)
    elif not (isinstance(samples, (list, tuple)) and samples and np.ndim(samples[0]) == 2):
        samples = [samples]
    return [_points(s, what) for s in samples]


_METHODS = {"L2-star": 0, "CD": 1, "WD": 2}


def discrepancy(sample, *, iterative=False, method="CD", workers=1):
    """scipy.stats.qmc.discrepancy of a 2D sample (methods "CD", "WD": squared, "L2-star": its
    square root, as scipy gives them), by ss_discrepancy: the exact O(n^2) sum up to 256 points,
    O(n log n) above (both agree with scipy to rounding). Coordinates in [0, 1]. iterative is
    not supported; workers is accepted and ignored (one thread)."""
    if method not in _METHODS:
        raise ValueError("discrepancy: method %r is not one of %s (scipy's 'MD' is not in "
                         "stratsamp)" % (method, ", ".join(_METHODS)))
    if iterative:
        raise ValueError("discrepancy: iterative=True is not supported")
    x = _points(sample, "discrepancy")
    out = _dbl()
    _check(_lib.ss_discrepancy(_METHODS[method], x.ctypes.data, len(x), ctypes.byref(out)),
           "discrepancy (every coordinate in [0, 1])")
    return out.value


def min_distance(sample, torus=False):
    """The smallest distance between two of the points (in the unit square, or on the unit
    torus): ss_min_distance, O(n) expected."""
    x = _points(sample, "min_distance")
    out = _dbl()
    _check(_lib.ss_min_distance(x.ctypes.data, len(x), 1 if torus else 0, ctypes.byref(out)),
           "min_distance (at least 2 points, coordinates in [0, 1])")
    return out.value


def rho(sample):
    """Lagae and Dutre's relative radius: min_distance / sqrt(2 / (sqrt(3) n)) (ss_rho), as
    `ssgen --stats` prints it."""
    x = _points(sample, "rho")
    return _lib.ss_rho(min_distance(x), len(x))


def _default_r(n):
    """ssgen's default half-width: 4 sqrt(n), 8 .. 2048, less where n (r+1)(2r+1) > 2^30."""
    r = min(max(int(math.floor(4.0 * math.sqrt(n) + 0.5)), 8), _MAX_R)
    while r > 8 and n * (r + 1.0) * (2.0 * r + 1.0) > 1073741824.0:
        r -= 1
    return r


def _mean_periodogram(samples, r, what):
    sets = _sets(samples, what)
    n = sum(len(s) for s in sets) / len(sets)
    if r is None:
        r = _default_r(n)
    if isinstance(r, bool) or not isinstance(r, (int, np.integer)) or not 1 <= r <= _MAX_R:
        raise ValueError("%s: r must be an integer 1 .. %d, not %r" % (what, _MAX_R, r))
    r = int(r)
    p = np.zeros((2 * r + 1, 2 * r + 1), dtype=np.float64)
    for s in sets:
        _check(_lib.ss_periodogram_add(s.ctypes.data, len(s), r, p.ctypes.data), what)
    return p / len(sets), n, r


def periodogram(samples, r=None):
    """The periodogram |sum_j exp(-2 pi i f.x_j)|^2 / n on the frequencies -r <= fx, fy <= r,
    averaged over the sets given (one (n, 2) array, a list of them, or a (k, n, 2) array):
    a (2r+1, 2r+1) array, p[fy + r, fx + r]. Cost n (r+1)(2r+1) a set (ss_periodogram_add).
    r default: 4 sqrt(n) (as ssgen --spectrum)."""
    return _mean_periodogram(samples, r, "periodogram")[0]


def radial_power(samples, r=None):
    """The radially averaged power and anisotropy (Lagae and Dutre 2008) of the mean
    periodogram of the sets: (mean, anisotropy), arrays of r + 1 (bin b: b - 1/2 <= |f| <
    b + 1/2; frequency b / sqrt(n) in ssgen's table), as ssgen --spectrum prints them."""
    p, n, r = _mean_periodogram(samples, r, "radial_power")
    mean, an = np.empty(r + 1), np.empty(r + 1)
    _check(_lib.ss_radial_power(p.ctypes.data, r, mean.ctypes.data, an.ctypes.data), "radial_power")
    return mean, an


def spectral_stats(samples, r=None):
    """Heck, Schlomer and Deussen's effective Nyquist frequency and oscillation of the sets'
    mean periodogram: (nu_eff, oscillation), ssgen --spectrum's nu_eff and oscillation."""
    p, n, r = _mean_periodogram(samples, r, "spectral_stats")
    nu, osc = _dbl(), _dbl()
    _check(_lib.ss_spectral_stats(p.ctypes.data, r, int(math.floor(n + 0.5)), ctypes.byref(nu),
                                  ctypes.byref(osc)), "spectral_stats")
    return nu.value, osc.value


def integrands():
    """The test integrands of the library (ss_integrand_name): "disc", "gaussian", ..."""
    out, k = [], 0
    while True:
        name = _lib.ss_integrand_name(k)
        if name is None:
            return out
        out.append(name.decode())
        k += 1


def _integrand(name):
    names = integrands()
    if name not in names:
        raise ValueError("integrand %r is not one of %s" % (name, ", ".join(names)))
    return names.index(name)


def integrand_reference(name):
    """The exact integral of a test integrand over the unit square."""
    out = _dbl()
    _check(_lib.ss_integrand_reference(_integrand(name), ctypes.byref(out)), "integrand_reference")
    return out.value


def integrate(sample, integrand="disc"):
    """The Monte Carlo estimate (1/n) sum f(x_i, y_i) of a test integrand (ss_integrate)."""
    x = _points(sample, "integrate")
    out = _dbl()
    _check(_lib.ss_integrate(_integrand(integrand), x.ctypes.data, len(x), ctypes.byref(out)),
           "integrate (coordinates in [0, 1])")
    return out.value
