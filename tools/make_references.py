#!/usr/bin/env python3
"""Generate tests/reference_values.hpp: high-precision reference values for schlickbrdf.

    python3 tools/make_references.py > tests/reference_values.hpp
    python3 tools/make_references.py --keep tests/reference_values.hpp > new.hpp && mv new.hpp tests/reference_values.hpp

--keep FILE copies the rows of every model that FILE already holds completely (all its coef and
albedo references, at this script's n and theta values) verbatim and computes only the others: a
model added to model_list.inc then costs its own tasks only (the output is deterministic, so a kept
row is the row a full run would print). The statistics in the header comment then describe the
computed models; the kept models' statistics are those of FILE's generation, which the header names.

Progress and sanity-check reports go to stderr; the header goes to stdout.  The output is
deterministic (it does not depend on timing or on the order in which the workers finish).
It uses 2 worker processes and takes about 10 minutes (about 9 CPU-minutes, mostly the 2-D
albedo integrals; the slowest single integral takes under a minute).  The script exits with an
assertion error, printing the failed checks, if any sanity check fails.

Everything is computed by direct numerical integration of the definitions with mpmath; the
known closed forms (derived independently below, plus the ones of docs/normalization.md) are only
used as sanity checks and never enter the printed values.

Definitions (c = 1.25):
  lobes of a cosine u in [0, 1], specularity n > 0:
    modified_schlick  2u / (c (n(1-u) + c u)^2)
    schlick           u / (n(1-u) + u)
    cosine_power      u^n
    gaussian          exp(-n acos(u)^2)
    lyon              max(0, 1 - n (1-u) / 8)^8   (compact support t = 1 - u < 8 / n: breakpoints there)
    kuijk_blake       with alpha = acos(u), n clamped to KB_N_MIN (the root of a(n) = b(n)),
                      a = (n + 5.6) / (n (0.09 n + 5.2)), b = (n + 65) / (5 n + 31.7):
                      1 - alpha^2 / (a b) for alpha < a, (alpha - b)^2 / (b (b - a)) for
                      a <= alpha < b, 0 beyond (C^1 at a and b: breakpoints there, in every
                      quadrature below)
  parametrizations: "reflect" u = R.V (R = mirror of L about N), "half" u = N.H.
  E(n)  = integral over the upper hemisphere of lobe(u) cos(theta_v) dV with L = N
          reflect: 2 pi Int_0^1 lobe(u) u du
          half:    8 pi Int_{1/sqrt2}^1 lobe(s) s (2 s^2 - 1) ds
  coef(n) = 1 / E(n)
  rho(theta_i) = coef(n) * Int_{upper hemisphere} lobe(u(L, V)) cos(theta_v) dV   (lobe = 0 for u <= 0)

coef: mp.dps = 40, tanh-sinh quadrature in t = 1 - u (t = 1 - s), with geometric breakpoints
towards the peak (t = 0) and towards nearby poles at u = 0 for small n; gaussian with n >= 1e5 in
alpha = acos(u) with breakpoints k / sqrt(n).
albedo: a genuine 2-D integral over V = (theta_v, phi_v) with mp.dps = 20 (outer integral over
theta_v, inner over phi_v in [0, pi] doubled by the phi -> -phi symmetry), Gauss-Legendre on
pieces graded geometrically towards the peak direction, the u = 0 terminator (inner limit
phi_0(theta_v) computed exactly, so the integrand is smooth on every piece) and the near-singular
point V = -L of the half vector; the piece of theta_v that begins where the terminator enters the
hemisphere is integrated in x with theta_v = theta_t + d x^2, which removes its (theta - theta_t)^(1/2)
and ^(3/2) endpoint behaviour.  Each albedo is checked against an independent 1-D reduction
(azimuth integrated analytically around R, respectively around N in half-vector space with the
Jacobian 4 V.H) evaluated at mp.dps = 30.
"""

import math
import multiprocessing
import os
import re
import sys
import time

import mpmath
from mpmath import mp, mpf

WORKERS = 2

MODEL_LIST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "include", "schlickbrdf",
                          "model_list.inc")


def read_models(path=MODEL_LIST):
    """(name, lobe, parametrization) of every row of SBRDF_MODEL_LIST, in row order: the one model
    list of the library (a new model there gets its references here without an edit)."""
    with open(path) as f:
        text = f.read()
    block = text[text.index("#define SBRDF_MODEL_LIST(X)"):]
    rows = []
    for line in block.split("\n")[1:]:
        m = re.match(r"\s*X\(\s*(\w+)\s*,\s*\d+\s*,\s*(\w+)\s*,\s*(\w+)\s*,", line)
        if not m:
            break
        rows.append(m.groups())
    return rows


MODELS = read_models()
MODEL_INFO = {m[0]: (m[1], m[2]) for m in MODELS}


def models_with(param):
    return ", ".join(name for name, _, p in MODELS if p == param)

# n values as decimal strings; the reference is computed at the double nearest to each decimal.
COEF_N = ["0.001", "0.01", "0.1", "0.5", "1", "0.999999", "1.000001", "1.2", "1.25",
          "1.249999999", "1.250000001", "1.2499", "1.2501", "1.3", "2", "3", "5", "7", "9",
          "10", "30", "40", "50", "70", "100", "1000", "1e4", "1e5", "1e6", "1e8"]

ALBEDO_N = ["1", "10", "100"]
ALBEDO_THETA = [0, 30, 60, 80, 89]

PAPER_TABLE = [(1, 0.419), (2, 0.600), (3, 0.765), (5, 1.073), (7, 1.367), (9, 1.653),
               (10, 1.793), (30, 4.476), (40, 5.779), (50, 7.071), (70, 9.634)]

COEF_DPS = 40
ALBEDO_DPS = 20
CHECK_DPS = 30
CLOSED_DPS = 120
CLOSED_TOL = mpf("1e-30")
COEF_REL_TOL = mpf("1e-43")       # per piece, |I_d - I_(d-1)| / |E| (tanh-sinh, dps 40 + 20 bits)
ALBEDO_INNER_TOL = mpf("1e-23")   # per piece, absolute (Gauss-Legendre, dps 20 + 20/40 bits)
ALBEDO_OUTER_TOL = mpf("1e-22")
CHECK_REL_TOL = mpf("1e-29")      # 1-D albedo check, per piece relative to the total (tanh-sinh, dps 30)


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def C():
    return mpf(5) / 4


# ----------------------------------------------------------------------------------------------
# conservative piecewise quadrature
#
# mpmath.quad stops a piece as soon as its extrapolated error estimate is below eps; that
# extrapolation assumes the number of correct digits doubles per degree and can be optimistic
# (e.g. Gauss-Legendre at dps 20 stopped at degree 3 with a 2e-20 error while claiming 1e-22).
# cquad uses mpmath's own rules (nodes, weights, step sums) but raises the degree on each piece
# until two successive degrees agree to the tolerance, returns the higher-degree value and
# reports the difference as that piece's error (which bounds the error of the lower degree).

_RULES = {}


def _rule(method):
    key = (id(mp), method)
    if key not in _RULES:
        cls = mpmath.calculus.quadrature.TanhSinh if method == "tanh-sinh" else \
            mpmath.calculus.quadrature.GaussLegendre
        _RULES[key] = cls(mp)
    return _RULES[key]


class NotConverged(Exception):
    pass


def cquad(f, pts, method, abs_tol=0, rel_tol=0, maxdegree=None):
    """Sum over pieces [pts[i], pts[i+1]] of Int f; returns (value, error, evaluations).
    Per piece: stop at the first degree d >= 2 with |I_d - I_(d-1)| <= abs_tol, where rel_tol
    adds rel_tol * |rough total| (rough total from mpmath.quad at 15 digits) to abs_tol.
    Works (like mpmath.quad) at 20 guard bits above the current precision."""
    rule = _rule(method)
    prec = mp.prec
    if rel_tol:
        with mp.workdps(15):
            rough = abs(mp.quad(f, pts))
        abs_tol = max(abs_tol, rel_tol * rough)
    if maxdegree is None:
        maxdegree = 10 if method == "tanh-sinh" else 8
    total = mpf(0)
    err = mpf(0)
    evals = 0
    with mp.workprec(prec + 20):
        for a, b in zip(pts[:-1], pts[1:]):
            if a == b:
                continue
            results = []
            for d in range(1, maxdegree + 1):
                nodes = rule.get_nodes(a, b, d, prec)
                evals += len(nodes)
                results.append(rule.sum_next(f, nodes, d, prec, results))
                if d >= 2:
                    diff = abs(results[-1] - results[-2])
                    if diff <= abs_tol:
                        break
            else:
                raise NotConverged("piece [%s, %s]: |I_%d - I_%d| = %s" % (
                    mp.nstr(a, 8), mp.nstr(b, 8), maxdegree, maxdegree - 1, mp.nstr(diff, 3)))
            total += results[-1]
            err += diff
    return +total, err, evals


# ----------------------------------------------------------------------------------------------
# lobes, evaluated from u and t = 1 - u (t is always computed without cancellation by the caller)

def lobe(kind, n, u, t):
    if u <= 0:
        return mpf(0)
    if kind == "modified_schlick":
        c = C()
        d = n * t + c * u
        return 2 * u / (c * d * d)
    if kind == "schlick":
        return u / (n * t + u)
    if kind == "cosine_power":
        return mpmath.exp(n * mpmath.log1p(-t))   # u^n; u ** n would amplify the rounding of u by n
    if kind == "gaussian":
        a = 2 * mpmath.asin(mpmath.sqrt(t / 2))  # = acos(u), accurate near u = 1
        return mpmath.exp(-n * a * a)
    if kind == "lyon":
        x = 1 - n * t / LYON_G
        return x ** LYON_G if x > 0 else mpf(0)
    if kind == "kuijk_blake":
        a, b = kb_ab(n)
        al = 2 * mpmath.asin(mpmath.sqrt(t / 2))  # = acos(u), accurate near u = 1
        if al < a:
            return 1 - al * al / (a * b)
        if al < b:
            return (al - b) ** 2 / (b * (b - a))
        return mpf(0)
    raise ValueError(kind)


def kb_n_min():
    """Kuijk-Blake: the n where a(n) = b(n), the positive root of
    (n + 5.6)(5 n + 31.7) = n (0.09 n + 5.2)(n + 65), i.e. 0.09 n^3 + 6.05 n^2 + 278.3 n - 177.52 = 0;
    below it a > b and the middle interval is empty, so the lobe clamps n up to it.
    Cached per working precision (the lobe asks for it at every evaluation)."""
    key = ("n_min", mp.prec)
    if key not in _KB_CACHE:
        _KB_CACHE[key] = _kb_n_min()
    return _KB_CACHE[key]


_KB_CACHE = {}


def _kb_n_min():
    return mpmath.findroot(lambda x: mpf("0.09") * x ** 3 + mpf("6.05") * x ** 2 + mpf("278.3") * x - mpf("177.52"),
                           mpf("0.63"))


def kb_ab(n):
    """Kuijk-Blake breakpoints (a, b) in the lobe angle, n clamped up to kb_n_min() (cached)."""
    key = ("ab", mp.prec, n)
    if key not in _KB_CACHE:
        m = max(mpf(n), kb_n_min())
        a = (m + mpf("5.6")) / (m * (mpf("0.09") * m + mpf("5.2")))
        b = (m + 65) / (5 * m + mpf("31.7"))
        _KB_CACHE[key] = (min(a, b), b)
    return _KB_CACHE[key]


def lobe_kinks_alpha(kind, n):
    """Lobe angles where the lobe is not analytic (breakpoints for every quadrature)."""
    if kind == "kuijk_blake":
        return list(kb_ab(n))
    if kind == "lyon" and LYON_G / n < 2:
        return [mpmath.acos(1 - LYON_G / n)]    # the support edge
    return []


# The Lyon lobe's g (the model's; lyon.hpp) and its support edge in t = 1 - u, where the lobe
# stops with a jump of its g-th derivative: every quadrature gets a breakpoint there
# (lobe_kinks_alpha gives it as a lobe angle).
LYON_G = 8


def lobe_scale_t(kind, n):
    """Width of the peak at u = 1 in t = 1 - u."""
    if kind == "modified_schlick":
        return C() / n
    if kind == "gaussian":
        return 1 / (2 * n)
    return 1 / n


def pole_scale_u(kind, n):
    """Distance of the nearest singularity to u = 0 (None if it is harmless)."""
    if kind == "modified_schlick" and n < C():
        return n / (C() - n)
    if kind == "schlick" and n < 1:
        return n / (1 - n)
    return None


def graded_from(lo, hi, scale, ratio):
    """lo + scale * ratio^k inside (lo, hi), keeping at least scale * ratio^k / 2 away from hi
    (so that no piece ends just short of a singular point at hi)."""
    pts = []
    x = scale
    while lo + x + x / 2 <= hi:
        pts.append(lo + x)
        x *= ratio
    return pts


def clean(points):
    pts = sorted(set(points))
    out = [pts[0]]
    for p in pts[1:]:
        if p - out[-1] > mpf(10) ** (-(mp.dps - 5)) * max(1, abs(p)):
            out.append(p)
    return out


# ----------------------------------------------------------------------------------------------
# normal-incidence energy by quadrature

def energy_t(kind, param, n):
    """E(n) by tanh-sinh quadrature in t = 1 - u (reflect) or t = 1 - s (half)."""
    if param == "reflect":
        T = mpf(1)

        def f(t):
            u = 1 - t
            return lobe(kind, n, u, t) * u
        factor = 2 * mp.pi
    else:
        T = 1 - 1 / mpmath.sqrt(2)

        def f(t):
            s = 1 - t
            return lobe(kind, n, s, t) * s * (1 - 4 * t + 2 * t * t)
        factor = 8 * mp.pi
    pts = [mpf(0), T]
    pts += graded_from(mpf(0), T, lobe_scale_t(kind, n) / 4, 4)
    ps = pole_scale_u(kind, n)
    if param == "reflect" and ps is not None:
        pts += [T - x for x in graded_from(mpf(0), T, ps / 4, 4)]
    for k in lobe_kinks_alpha(kind, n):
        tk = 2 * mpmath.sin(k / 2) ** 2          # 1 - cos(k)
        if tk < T:
            pts.append(tk)
            pts += [tk - x for x in graded_from(mpf(0), tk, tk / 16, 4)]
    pts = clean(pts)
    v, err, _ = cquad(f, pts, "tanh-sinh", rel_tol=COEF_REL_TOL)
    return factor * v, factor * err, len(pts) - 1


def energy_alpha(kind, param, n):
    """Gaussian lobe: E(n) in alpha = acos(u) with breakpoints k / sqrt(n)."""
    assert kind == "gaussian"
    if param == "reflect":
        A = mp.pi / 2

        def f(a):
            return mpmath.exp(-n * a * a) * mpmath.cos(a) * mpmath.sin(a)
        factor = 2 * mp.pi
    else:
        A = mp.pi / 4

        def f(a):
            ca, sa = mpmath.cos_sin(a)
            return mpmath.exp(-n * a * a) * ca * (2 * ca * ca - 1) * sa
        factor = 8 * mp.pi
    sq = mpmath.sqrt(n)
    pts = [mpf(0), A] + [mpf(k) / sq for k in range(1, 13) if mpf(k) / sq < A]
    pts = clean(pts)
    v, err, _ = cquad(f, pts, "tanh-sinh", rel_tol=COEF_REL_TOL)
    return factor * v, factor * err, len(pts) - 1


# ----------------------------------------------------------------------------------------------
# closed forms, for sanity checks only (evaluated at CLOSED_DPS digits)

def rational_integral(q, a, b, p, x0, x1):
    """Int_{x0}^{x1} Q(x) / (a + b x)^p dx, Q(x) = sum q[k] x^k, p in {1, 2}, a + b x > 0."""
    if b == 0:
        return sum(qk * (x1 ** (k + 1) - x0 ** (k + 1)) / (k + 1) for k, qk in enumerate(q)) / a ** p
    deg = len(q) - 1
    # Q((w - a) / b) = sum r[j] w^j
    r = [mpf(0)] * (deg + 1)
    for k, qk in enumerate(q):
        for j in range(k + 1):
            r[j] += qk * mpmath.binomial(k, j) * (-a) ** (k - j) / b ** k
    w0, w1 = a + b * x0, a + b * x1

    def F(w):
        s = mpf(0)
        for j, rj in enumerate(r):
            e = j - p
            if e == -1:
                s += rj * mpmath.log(w)
            else:
                s += rj * w ** (e + 1) / (e + 1)
        return s
    return (F(w1) - F(w0)) / b


def energy_closed(kind, param, n):
    c = C()
    pi = mp.pi
    if kind == "modified_schlick":
        a, b = n, c - n
        if param == "reflect":
            return 2 * pi * rational_integral([0, 0, 2 / c], a, b, 2, mpf(0), mpf(1))
        return 8 * pi * rational_integral([0, 0, -2 / c, 0, 4 / c], a, b, 2, 1 / mpmath.sqrt(2), mpf(1))
    if kind == "schlick":
        a, b = n, 1 - n
        if param == "reflect":
            return 2 * pi * rational_integral([0, 0, 1], a, b, 1, mpf(0), mpf(1))
        return 8 * pi * rational_integral([0, 0, -1, 0, 2], a, b, 1, 1 / mpmath.sqrt(2), mpf(1))
    if kind == "cosine_power":
        if param == "reflect":
            return 2 * pi / (n + 2)
        r = 1 / mpmath.sqrt(2)
        return 8 * pi * (2 * (1 - r ** (n + 4)) / (n + 4) - (1 - r ** (n + 2)) / (n + 2))
    if kind == "gaussian":
        # Int_0^A exp(-n x^2 + i m x) dx = exp(-m^2/(4n)) sqrt(pi)/(2 sqrt n) [erf(sqrt n (A - i m/(2n))) - erf(-i m/(2 sqrt n))]
        if param == "reflect":
            A, m, factor = pi / 2, 2, pi          # E = pi Int exp(-n a^2) sin(2a) da
        else:
            A, m, factor = pi / 4, 4, 2 * pi      # E = 2 pi Int exp(-n b^2) sin(4b) db
        sq = mpmath.sqrt(n)
        j = mpmath.mpc(0, 1)
        z = mpmath.exp(-mpf(m) ** 2 / (4 * n)) * mpmath.sqrt(pi) / (2 * sq) * (
            mpmath.erf(sq * A - j * m / (2 * sq)) - mpmath.erf(-j * m / (2 * sq)))
        return factor * z.imag
    if kind == "lyon":
        # (1 - w t)^g times the moment's weight in t, expanded and integrated over [0, min(T, 1/w)]
        # (at CLOSED_DPS digits the alternating expansion's cancellation is harmless)
        w = n / LYON_G
        if param == "reflect":
            T, weight, factor = mpf(1), [1, -1], 2 * pi                 # u = 1 - t
        else:
            T, weight, factor = 1 - 1 / mpmath.sqrt(2), [1, -5, 6, -2], 8 * pi   # s (2 s^2 - 1), s = 1 - t
        a = min(T, 1 / w)
        total = mpf(0)
        for k in range(LYON_G + 1):
            ck = mpmath.binomial(LYON_G, k) * (-w) ** k
            for j, pj in enumerate(weight):
                total += ck * pj * a ** (k + j + 1) / (k + j + 1)
        return factor * total
    if kind == "kuijk_blake":
        # E = 2 pi Int_0^{pi/2} lobe(alpha) cos(alpha) sin(alpha) d alpha (reflect); the half model,
        # with beta the angle of H: E = 2 pi Int_0^{pi/4} lobe(beta) sin(4 beta) d beta, which is the
        # reflect integral of the lobe with breakpoints 2a, 2b.  Each piece is q(x) sin(2x) with a
        # quadratic q, whose antiderivative is -(q/2 - q''/8) cos(2x) + q' sin(2x) / 4.
        a, b = kb_ab(n)
        if param == "half":
            a, b = 2 * a, 2 * b
        top = pi / 2

        def piece(q0, q1, q2, x0, x1):       # q(x) = q0 + q1 x + q2 x^2
            def F(x):
                q = q0 + q1 * x + q2 * x * x
                return -(q / 2 - q2 / 4) * mpmath.cos(2 * x) + (q1 + 2 * q2 * x) * mpmath.sin(2 * x) / 4
            return F(x1) - F(x0)
        total = piece(mpf(1), mpf(0), -1 / (a * b), mpf(0), min(a, top))
        if a < top:
            k = 1 / (b * (b - a))
            total += piece(b * b * k, -2 * b * k, k, a, min(b, top))
        return pi * total
    raise ValueError(kind)


def extra_closed_coefs(kind, param, n):
    """Closed forms of docs/normalization.md (comparison only)."""
    out = {}
    c = C()
    if kind == "modified_schlick" and param == "reflect" and n != c:
        b = c - n
        I = (2 / c) * (b * (1 + n / c) - 2 * n * mpmath.log(c / n)) / b ** 3
        out["the paper's Int(n)"] = 1 / (2 * mp.pi * I)
    if kind == "schlick" and param == "reflect" and n != 1:
        I = ((1 - n) * (1 - 3 * n) / 2 - n * n * mpmath.log(n)) / (1 - n) ** 3
        out["Schlick's Int_s(n)"] = 1 / (2 * mp.pi * I)
    if kind == "cosine_power" and param == "half":
        out["Giesen 2009"] = (n + 2) * (n + 4) / (8 * mp.pi * (2 ** (-n / 2) + n))
    return out


# ----------------------------------------------------------------------------------------------
# task: coef

def task_coef(model, nstr):
    kind, param = MODEL_INFO[model]
    nf = float(nstr)
    mp.dps = COEF_DPS
    n = mpf(nf)
    if kind == "gaussian" and nf >= 1e5:
        E, err, npieces = energy_alpha(kind, param, n)
        method = "alpha"
        E2 = None
    else:
        E, err, npieces = energy_t(kind, param, n)
        method = "t"
        E2 = energy_alpha(kind, param, n)[0] if kind == "gaussian" else None
    coef = 1 / E
    checks = {}
    if E2 is not None:
        checks["the same quadrature in alpha = acos(u)"] = abs(1 / E2 - coef) / coef
    with mp.workdps(CLOSED_DPS):
        n_hi = mpf(nf)
        cl = 1 / energy_closed(kind, param, n_hi)
        checks["closed form (this script)"] = abs(cl - coef) / coef
        for name, val in extra_closed_coefs(kind, param, n_hi).items():
            checks[name] = abs(val - coef) / coef
    return {
        "model": model, "n": nf, "coef": coef, "E": E, "relerr_est": err / E,
        "checks": {k: mpf(v) for k, v in checks.items()}, "method": method, "pieces": npieces,
    }


# ----------------------------------------------------------------------------------------------
# task: albedo (2-D) and its 1-D cross-check

def albedo_2d(kind, param, n, th_i):
    """Int over the upper hemisphere of lobe(u(L,V)) cos(theta_v) dV (not yet normalized).
    L = (-sin th_i, 0, cos th_i), R = (sin th_i, 0, cos th_i), V = (st cp, st sp, ct)."""
    pi = mp.pi
    half_pi = pi / 2
    ci, si = mpmath.cos_sin(th_i)
    w = min(mpf(1), 1 / mpmath.sqrt(n))          # lobe half-width in the lobe angle
    inner_err = [mpf(0)]
    evals = [0]
    kinks = [k for k in lobe_kinks_alpha(kind, n) if k < half_pi]
    # terminator u = 0 enters the hemisphere at theta_t (reflect only; N.H >= 0 always)
    theta_t = half_pi - th_i if (param == "reflect" and th_i > 0) else None

    def inner(th):
        ct, st = mpmath.cos_sin(th)
        P = st * si
        if param == "reflect":
            sh = mpmath.sin((th - th_i) / 2)
            t0 = 2 * sh * sh                      # 1 - cos(th - th_i)
            if P > 0 and ct * ci < P:
                phi0 = mpmath.acos(-ct * ci / P)
            else:
                phi0 = pi
            if P > 0:
                s = mpmath.asinh(mpmath.sqrt((w * w / 4 + sh * sh) / P))   # 0.5 * singularity distance
            else:
                s = None

            def f(ph):
                sp = mpmath.sin(ph / 2)
                t = t0 + 2 * P * sp * sp
                u = 1 - t
                return lobe(kind, n, u, t)
        else:
            phi0 = pi
            hz = ct + ci
            if P > 0:
                d = th - th_i
                s = ci * mpmath.sqrt(4 * w * w + d * d) / mpmath.sqrt(P) / 2
                # V = -L: |L + V| = 0 at cos(phi) = (1 + ct ci) / P > 1
                s = min(s, mpmath.acosh((1 + ct * ci) / P) / 2)
            else:
                s = None

            def f(ph):
                cp, sp = mpmath.cos_sin(ph)
                hx = st * cp - si
                hy = st * sp
                hor2 = hx * hx + hy * hy
                hn = mpmath.sqrt(hor2 + hz * hz)
                u = hz / hn
                t = hor2 / (hn * (hn + hz))
                return lobe(kind, n, u, t)
        pts = [mpf(0), phi0]
        if s is not None and s < phi0:
            pts += graded_from(mpf(0), phi0, max(s, mpf("1e-5")), 2)
        for k in kinks:
            c = kink_cos_phi(param, k, th, ct, st, ci, si)
            if c is not None and -1 < c < 1:
                pk = mpmath.acos(c)
                if pk < phi0:
                    pts.append(pk)
        pts = clean(pts)

        v, e, k = cquad(f, pts, "gauss-legendre", abs_tol=ALBEDO_INNER_TOL)
        evals[0] += k
        inner_err[0] = max(inner_err[0], e)
        return 2 * v * ct * st

    # outer breakpoints
    pts = [mpf(0), half_pi]
    h0 = w / 2
    if th_i > 0:
        pts.append(th_i)
    pts += graded_from(th_i, half_pi, h0, 2)
    pts += [th_i - x for x in graded_from(mpf(0), th_i, h0, 2)]
    if param == "half" and th_i > 0:
        g = (half_pi - th_i) / 2
        pts += [half_pi - x for x in graded_from(mpf(0), half_pi, g, 2)]
    if theta_t is not None:
        pts.append(theta_t)
    # lobe kinks: theta where the kink's circle in (theta_v, phi_v) touches phi = 0 or pi; the
    # inner integral has half-integer powers of the distance there, which x^2 substitutions on
    # both sides of such a point remove
    tangents = kink_tangencies(param, kinks, ci, si)
    pts += tangents
    if th_i == 0:
        # L = N: the kinks are rings theta_v = k (reflect) and theta_v = 2k (half, H at theta_v / 2)
        pts += [k if param == "reflect" else 2 * k for k in kinks if (k if param == "reflect" else 2 * k) < half_pi]
    pts = clean(pts)
    total = mpf(0)
    outer_err = mpf(0)
    near = lambda x: any(abs(x - y) < mpf(10) ** (-(mp.dps - 5)) for y in tangents)
    for a, b in zip(pts[:-1], pts[1:]):
        if tangents and (near(a) or near(b)):
            v, e = mpf(0), mpf(0)
            m = (a + b) / 2
            for lo, hi, sign in ((a, m, 1), (b, m, -1)):
                d = abs(hi - lo)
                vv, ee, _ = cquad(lambda x, lo=lo, d=d, sign=sign: inner(lo + sign * d * x * x) * 2 * d * x,
                                  [mpf(0), mpf(1)], "gauss-legendre", abs_tol=ALBEDO_OUTER_TOL)
                v += vv
                e += ee
        elif theta_t is not None and a == theta_t:
            d = b - a
            v, e, _ = cquad(lambda x: inner(a + d * x * x) * 2 * d * x, [mpf(0), mpf(1)],
                            "gauss-legendre", abs_tol=ALBEDO_OUTER_TOL)
        else:
            v, e, _ = cquad(inner, [a, b], "gauss-legendre", abs_tol=ALBEDO_OUTER_TOL)
        total += v
        outer_err += e
    err = outer_err + inner_err[0] * 2 * half_pi
    return total, err, evals[0]


def kink_cos_phi(param, k, th, ct, st, ci, si):
    """cos(phi_v) on the circle of V where the lobe angle equals k, at theta_v = th (None if the
    ring theta_v = th is a single point); L = (-sin th_i, 0, cos th_i)."""
    P = st * si
    if P <= 0:
        return None
    if param == "reflect":
        # 1 - u = 1 - cos(th - th_i) + 2 P sin^2(phi/2) = 1 - cos(k)
        sh = mpmath.sin((th - mpmath.atan2(si, ci)) / 2)
        t0 = 2 * sh * sh
        return 1 - (2 * mpmath.sin(k / 2) ** 2 - t0) / P
    # half: the angle of H = V + L from N is k where |H_horizontal|^2 = hz^2 tan^2(k)
    hz = ct + ci
    return (st * st + si * si - hz * hz * mpmath.tan(k) ** 2) / (2 * P)


def kink_tangencies(param, kinks, ci, si):
    """theta_v in (0, pi/2) where kink_cos_phi = +-1 (the kink circle touches phi = 0 or pi)."""
    out = []
    if si == 0:
        return out
    half_pi = mp.pi / 2
    th_i = mpmath.atan2(si, ci)
    grid = [half_pi * i / 400 for i in range(1, 400)]
    for k in kinks:
        for target in (-1, 1):
            def g(th, k=k, tg=target):
                ct, st = mpmath.cos_sin(th)
                return kink_cos_phi(param, k, th, ct, st, ci, si) - tg
            vals = [g(x) for x in grid]
            for x0, x1, g0, g1 in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
                if (g0 > 0) != (g1 > 0):
                    out.append(bisect_root(g, x0, x1))
    return out


def bisect_root(g, lo, hi, iters=200):
    glo = g(lo)
    for _ in range(iters):
        mid = (lo + hi) / 2
        gm = g(mid)
        if (gm > 0) == (glo > 0):
            lo, glo = mid, gm
        else:
            hi = mid
    return (lo + hi) / 2


def albedo_1d(kind, param, n, th_i):
    """Independent 1-D reduction (azimuth integrated analytically)."""
    pi = mp.pi
    half_pi = pi / 2
    ci, si = mpmath.cos_sin(th_i)
    w = min(mpf(1), 1 / mpmath.sqrt(n))
    if param == "reflect":
        # V at angle alpha from R, azimuth psi: cos(theta_v) = a + b cos(psi)
        def f(al):
            ca, sa = mpmath.cos_sin(al)
            a, b = ca * ci, sa * si
            if a >= b:
                A = 2 * pi * a
            elif a <= -b:
                A = mpf(0)
            else:
                pm = mpmath.acos(-a / b)
                A = 2 * (a * pm + b * mpmath.sin(pm))
            sh = mpmath.sin(al / 2)
            return lobe(kind, n, ca, 2 * sh * sh) * sa * A
        pts = [mpf(0), half_pi] + graded_from(mpf(0), half_pi, w / 2, 2)
        pts += [k for k in lobe_kinks_alpha(kind, n) if k < half_pi]
        if th_i > 0:
            pts.append(half_pi - th_i)
    else:
        # H at angle beta from N, azimuth psi: L.H = p = A + B cos(psi);
        # V.N > 0  <=>  p > ci / (2 cos(beta)); dV = 4 (V.H) dH; cos(theta_v) = 2 p cos(beta) - ci
        def kappa(be):
            cb, sb = mpmath.cos_sin(be)
            return (ci / (2 * cb) - ci * cb) / (si * sb)

        def f(be):
            cb, sb = mpmath.cos_sin(be)
            A, B = ci * cb, si * sb
            thr = ci / (2 * cb)
            if B == 0:
                full = A > thr
                empty = not full
            else:
                k = (thr - A) / B
                full, empty = k <= -1, k >= 1
            if empty:
                return mpf(0)
            if full:
                P1 = 2 * pi * A
                P2 = 2 * pi * (A * A + B * B / 2)
            else:
                pm = mpmath.acos(k)
                cpm, spm = mpmath.cos(pm), mpmath.sin(pm)
                P1 = 2 * A * pm + 2 * B * spm
                P2 = 2 * A * A * pm + 4 * A * B * spm + B * B * (pm + spm * cpm)
            sh = mpmath.sin(be / 2)
            return lobe(kind, n, cb, 2 * sh * sh) * sb * (8 * cb * P2 - 4 * ci * P1)
        pts = [mpf(0), half_pi] + graded_from(mpf(0), half_pi, w / 2, 2)
        pts += [k for k in lobe_kinks_alpha(kind, n) if k < half_pi]
        if th_i > 0:
            grid = [half_pi * i / 400 for i in range(1, 400)]
            for target in (-1, 1):
                g = lambda be, tg=target: kappa(be) - tg
                for x0, x1 in zip(grid[:-1], grid[1:]):
                    if (g(x0) > 0) != (g(x1) > 0):
                        pts.append(bisect_root(g, x0, x1))
        else:
            pts.append(pi / 4)
    pts = clean(pts)
    v, e, _ = cquad(f, pts, "tanh-sinh", rel_tol=CHECK_REL_TOL)
    return v, e


def task_albedo(model, nstr, th_deg):
    kind, param = MODEL_INFO[model]
    nf = float(nstr)
    t0 = time.time()
    mp.dps = COEF_DPS
    E, Eerr, _ = energy_t(kind, param, mpf(nf))
    coef40 = 1 / E
    mp.dps = ALBEDO_DPS
    n = mpf(nf)
    th_i = mpf(th_deg) * mp.pi / 180
    v, err, evals = albedo_2d(kind, param, n, th_i)
    rho = +coef40 * v
    rho_err = coef40 * err
    t2d = time.time() - t0
    mp.dps = CHECK_DPS
    n = mpf(nf)
    th_i = mpf(th_deg) * mp.pi / 180
    v1, e1 = albedo_1d(kind, param, n, th_i)
    rho1 = coef40 * v1
    rho1_err = coef40 * e1
    return {
        "model": model, "n": nf, "theta_deg": th_deg, "albedo": rho, "est_err": rho_err,
        "check": rho1, "check_err": rho1_err, "evals": evals, "time": t2d,
        "time_total": time.time() - t0,
    }


def run_task(task):
    t = time.time()
    if task[0] == "coef":
        r = task_coef(*task[1:])
    else:
        r = task_albedo(*task[1:])
    r["task"] = task
    r["wall"] = time.time() - t
    return r


# ----------------------------------------------------------------------------------------------
# output

def ld(x):
    """long double literal, 21 significant digits."""
    return mp.nstr(mpf(x), 21, min_fixed=1, max_fixed=0, strip_zeros=False) + "L"


def dbl(x):
    """double literal that parses back to exactly the double x."""
    s = repr(float(x))
    assert float(s) == x
    if "e" not in s and "." not in s:
        s += ".0"
    return s


def up1(x):
    """round an error bound up to one significant digit."""
    x = mpf(x)
    if x == 0:
        return mpf(0)
    e = int(mpmath.floor(mpmath.log10(x)))
    m = mpmath.ceil(x / mpf(10) ** e)
    return m * mpf(10) ** e


def read_kept(path):
    """model -> (coef row lines, albedo row lines) for every model whose references FILE holds
    completely at this script's n and theta values."""
    with open(path) as f:
        text = f.read()

    def block(name):
        start = text.index("inline constexpr %s %ss[] = {" % (name, name))
        return text[start:text.index("};", start)].split("\n")[1:]
    coef, albedo = {}, {}
    for line in block("coef_ref"):
        m = re.match(r'\s*\{"(\w+)", ([^,]+), [^}]+\},$', line)
        if m:
            coef.setdefault(m.group(1), []).append((float(m.group(2)), line))
    for line in block("albedo_ref"):
        m = re.match(r'\s*\{"(\w+)", ([^,]+), ([^,]+), [^}]+\},$', line)
        if m:
            albedo.setdefault(m.group(1), []).append(((float(m.group(2)), float(m.group(3))), line))
    want_coef = sorted(float(s) for s in COEF_N)
    want_albedo = sorted((float(s), float(th)) for s in ALBEDO_N for th in ALBEDO_THETA)
    kept = {}
    for model, _, _ in MODELS:
        c, a = coef.get(model, []), albedo.get(model, [])
        if sorted(k for k, _ in c) == want_coef and sorted(k for k, _ in a) == want_albedo:
            kept[model] = ([l for _, l in c], [l for _, l in a])
    return kept


def main():
    t_start = time.time()
    kept = {}
    if "--keep" in sys.argv[1:]:
        kept = read_kept(sys.argv[sys.argv.index("--keep") + 1])
        log("--keep: rows of %s kept verbatim" % (", ".join(kept) or "no model"))
    computed = [m for m in MODELS if m[0] not in kept]
    tasks = []
    for model, _, _ in computed:
        for nstr in ALBEDO_N:
            for th in ALBEDO_THETA:
                tasks.append(("albedo", model, nstr, th))
    # biggest first for load balance
    tasks.sort(key=lambda t: (-float(t[2]), -t[3]))
    for model, _, _ in computed:
        for nstr in COEF_N:
            tasks.append(("coef", model, nstr))
    results = {}
    with multiprocessing.Pool(WORKERS) as pool:
        for i, r in enumerate(pool.imap_unordered(run_task, tasks, chunksize=1)):
            results[r["task"]] = r
            t = r["task"]
            if t[0] == "albedo":
                log("[%3d/%d] %6.0fs albedo %-22s n=%-4s th=%2d  rho=%s  est=%s  |2D-1D|=%s  evals=%d  %.1fs"
                    % (i + 1, len(tasks), time.time() - t_start, t[1], t[2], t[3],
                       mp.nstr(r["albedo"], 17), mp.nstr(r["est_err"], 2),
                       mp.nstr(abs(r["albedo"] - r["check"]), 2), r["evals"], r["wall"]))
            else:
                log("[%3d/%d] %6.0fs coef   %-22s n=%-11s coef=%s  relerr_est=%s  checks: %s"
                    % (i + 1, len(tasks), time.time() - t_start, t[1], t[2],
                       mp.nstr(r["coef"], 25), mp.nstr(r["relerr_est"], 2),
                       ", ".join("%s %s" % (k, mp.nstr(v, 2)) for k, v in r["checks"].items())))
    mp.dps = COEF_DPS
    failures = []

    # ---- coef checks
    coef_rows = []
    max_check = {}
    max_est = mpf(0)
    for model, _, _ in computed:
        rows = [results[("coef", model, s)] for s in COEF_N]
        rows.sort(key=lambda r: r["n"])
        for r in rows:
            coef_rows.append(r)
            max_est = max(max_est, r["relerr_est"])
            if r["relerr_est"] > mpf("1e-30"):
                failures.append("coef %s n=%r: quadrature error estimate %s" % (model, r["n"], mp.nstr(r["relerr_est"], 3)))
            for k, v in r["checks"].items():
                max_check[k] = max(max_check.get(k, mpf(0)), v)
                if v > CLOSED_TOL:
                    failures.append("coef %s n=%r: %s differs by %s (relative)" % (model, r["n"], k, mp.nstr(v, 3)))
    log("coef: max quadrature relative error estimate %s" % mp.nstr(max_est, 3))
    for k, v in max_check.items():
        log("coef: max relative difference vs %s: %s" % (k, mp.nstr(v, 3)))

    # ---- paper table
    for nn, val in PAPER_TABLE:
        r = task_coef("modified_schlick", str(nn))
        mp.dps = COEF_DPS
        ok = abs(r["coef"] - mpf(repr(val))) < mpf("0.0005") and round(float(r["coef"]), 3) == val
        log("paper n=%d: table %.3f exact %s %s" % (nn, val, mp.nstr(r["coef"], 10), "ok" if ok else "MISMATCH"))
        if not ok:
            failures.append("paper table n=%d: exact coef %s does not round to %.3f" % (nn, mp.nstr(r["coef"], 10), val))

    # ---- albedo checks and error bounds
    albedo_rows = []
    worst_bound = mpf(0)
    worst_diff = mpf(0)
    worst_est = mpf(0)
    slowest = 0.0
    for model, _, _ in computed:
        for nstr in ALBEDO_N:
            for th in ALBEDO_THETA:
                r = results[("albedo", model, nstr, th)]
                diff = abs(r["albedo"] - r["check"])
                if th == 0:
                    # exact: rho(0) = 1 by the definition of coef
                    diff = max(diff, abs(r["albedo"] - 1))
                bound = up1(2 * max(diff + r["check_err"], r["est_err"], mpf("1e-19")))
                r["bound"] = bound
                worst_bound = max(worst_bound, bound)
                worst_diff = max(worst_diff, diff)
                worst_est = max(worst_est, r["est_err"])
                slowest = max(slowest, r["wall"])
                if bound > mpf("1e-12"):
                    failures.append("albedo %s n=%s theta=%d: error bound %s" % (model, nstr, th, mp.nstr(bound, 2)))
                albedo_rows.append(r)
    log("albedo: max |2D - 1D| %s, worst error bound %s, slowest task %.1fs"
        % (mp.nstr(worst_diff, 3), mp.nstr(worst_bound, 3), slowest))

    elapsed = time.time() - t_start
    log("total %.1fs" % elapsed)
    if failures:
        for f in failures:
            log("SANITY CHECK FAILED: " + f)
    assert not failures, "sanity checks failed"

    # ---- header
    o = []
    w = o.append
    w("// Generated by tools/make_references.py -- do not edit by hand.")
    w("// Regenerate with:  python3 tools/make_references.py > tests/reference_values.hpp")
    w("//")
    w("// Tool: Python %d.%d with mpmath %s; pure numerical integration of the definitions"
      % (sys.version_info[0], sys.version_info[1], mpmath.__version__))
    w("// (no closed forms enter these numbers; closed forms were only compared in the script).")
    w("// Values are rounded to 21 significant digits (long double literals).")
    w("//")
    w("// Definitions (c = 1.25):")
    w("//   modified_schlick: 2u / (c (n(1-u) + c u)^2)   schlick: u / (n(1-u) + u)")
    w("//   cosine_power: u^n                            gaussian: exp(-n acos(u)^2)")
    w("//   lyon: max(0, 1 - n (1-u) / 8)^8")
    w("//   kuijk_blake: alpha = acos(u), n clamped up to %s (a = b), a = (n + 5.6) / (n (0.09 n + 5.2)),"
      % mp.nstr(kb_n_min(), 21))
    w("//     b = (n + 65) / (5 n + 31.7): 1 - alpha^2/(a b) below a, (alpha - b)^2/(b (b - a)) below b, 0 beyond")
    w("//   reflect models (%s): u = R.V, R = mirror of L about N" % models_with("reflect"))
    w("//   half models (%s): u = N.H" % models_with("half"))
    w("//   E(n) = Int_{upper hemisphere} lobe(u) cos(theta_v) dV with L = N;  coef(n) = 1 / E(n)")
    w("//   albedo(theta_i) = coef(n) * Int_{upper hemisphere} lobe(u(L,V)) cos(theta_v) dV, lobe = 0 for u <= 0")
    w("//")
    w("// n is written as the shortest decimal that parses to the double the reference was computed at")
    w("// (mpmath.mpf(float('0.999999')) etc.), so `double n` is exact.  theta_i = theta_deg * pi / 180 exactly.")
    w("//")
    w("// coef_refs: mp.dps = %d, tanh-sinh quadrature in t = 1 - u with geometric breakpoints at the peak scale;" % COEF_DPS)
    w("//   lobes evaluated from t without cancellation (u^n as exp(n log1p(-t))); gaussian with")
    w("//   n >= 1e5 integrated in alpha = acos(u) with breakpoints k/sqrt(n).  Max relative quadrature error")
    w("//   estimate %s (sum over pieces of |I_d - I_(d-1)|).  Checked (|difference| / coef < %s asserted)"
      % (mp.nstr(max_est, 2), mp.nstr(CLOSED_TOL, 1)))
    w("//   against closed forms evaluated at %d digits, max relative differences:" % CLOSED_DPS)
    for k, v in max_check.items():
        w("//     %s: %s%s" % (k, mp.nstr(v, 2), "  (identical to 40 digits)" if v == 0 else ""))
    w("// albedo_refs: genuine 2-D integral over V = (theta_v, phi_v) at mp.dps = %d (Gauss-Legendre on graded" % ALBEDO_DPS)
    w("//   pieces, terminator phi_0(theta_v) as exact inner limit), checked against an independent 1-D reduction")
    w("//   (azimuth integrated analytically; around R for reflect, in half-vector space for half) at mp.dps = %d." % CHECK_DPS)
    w("//   error_bound = 2 * max(|2D - 1D| + err(1D), err(2D), 1e-19), rounded up to one digit, where err() is")
    w("//   the sum over pieces of |I_d - I_(d-1)| of the accepted degree d (inner errors integrated over theta_v)")
    w("//   and 1e-19 allows for the 20-digit working precision; for theta = 0 also |albedo - 1| (exact value 1).")
    w("//   Max |2D - 1D| %s, max err(2D) %s, largest error_bound %s (target was 1e-12)."
      % (mp.nstr(worst_diff, 2), mp.nstr(worst_est, 2), mp.nstr(worst_bound, 2)))
    w("//   All %d (model, n, theta) combinations of n in {1, 10, 100}, theta in {0, 30, 60, 80, 89} are present."
      % (len(albedo_rows) + sum(len(a) for _, a in kept.values())))
    if kept:
        w("// The statistics above are those of the models computed in this run (%s). The rows of %s"
          % (", ".join(m for m, _, _ in computed), ", ".join(kept)))
        w("// were kept verbatim (--keep) from the previous file, which stated for the models it computed:")
        with open(sys.argv[sys.argv.index("--keep") + 1]) as f:
            old = f.read().split("\n")
        first = next(i for i, l in enumerate(old) if l.startswith("// coef_refs:"))
        last = next(i for i, l in enumerate(old) if l.startswith("// paper_refs:"))
        for line in old[first:last]:
            w("//   > " + line[3:])
    w("// paper_refs: the coef values of modified_schlick printed (rounded to 3 decimals) in the paper's Fig. 2;")
    w("//   the script asserts that its exact coef rounds to each of them.")
    w("")
    w("#pragma once")
    w("")
    w("namespace schlickbrdf_ref {")
    w("")
    w("struct coef_ref { const char* model; double n; long double coef; };")
    w("struct albedo_ref { const char* model; double n; double theta_deg; long double albedo; long double error_bound; };")
    w("struct paper_ref { double n; double coef_paper_table; };")
    w("")
    w("inline constexpr coef_ref coef_refs[] = {")
    for model, _, _ in MODELS:
        if model in kept:
            o.extend(kept[model][0])
            continue
        for r in coef_rows:
            if r["model"] == model:
                w('    {"%s", %s, %s},' % (r["model"], dbl(r["n"]), ld(r["coef"])))
    w("};")
    w("")
    w("inline constexpr albedo_ref albedo_refs[] = {")
    for model, _, _ in MODELS:
        if model in kept:
            o.extend(kept[model][1])
            continue
        for r in albedo_rows:
            if r["model"] == model:
                w('    {"%s", %s, %s, %s, %s},' % (r["model"], dbl(r["n"]), dbl(float(r["theta_deg"])),
                                                  ld(r["albedo"]), mp.nstr(r["bound"], 3) + "L"))
    w("};")
    w("")
    w("inline constexpr paper_ref paper_refs[] = {")
    for nn, val in PAPER_TABLE:
        w("    {%s, %.3f}," % (dbl(float(nn)), val))
    w("};")
    w("")
    w("}  // namespace schlickbrdf_ref")
    sys.stdout.write("\n".join(o) + "\n")


if __name__ == "__main__":
    main()
