#!/usr/bin/env python3
"""Fit the branch-free normalizations of include/schlickbrdf/fast_norm.hpp.

    python3 tools/fit_fast_norm.py             # fit, print coefficients and measured errors
    python3 tools/fit_fast_norm.py --survey    # also compare the alternative forms (docs/fast_norm.md)

Needs mpmath, numpy and scipy (an offline tool, not a build dependency).  Deterministic: fixed
grids, no random numbers, and the same LP (HiGHS through scipy.optimize.linprog) on the same input.

Reference values are the exact normalizations, reimplemented here in mpmath (docs/normalization.md):
  rational lobes: coef = 1 / (F pi I),  I = integral_{s0}^1 P(s) / w(s)^k ds,  w = n (1 - s) + C s,
      integrated in closed form through w (s = (w - n) / (C - n), binomial expansion) at 60 digits,
      which is far more than the cancellation near n = C costs; quadrature where |C - n| < 1e-20.
  gaussians: coef = 1 / E,  E = pi integral_0^{pi/2} exp(-n a^2) sin(2a) da  (reflect),
                            E = 2 pi integral_0^{pi/4} exp(-n b^2) sin(4b) db (half),
      by mpmath quadrature for small n and by the convergent Dawson series (range extended to
      infinity) where the neglected tail exp(-n pi^2/4), exp(-n pi^2/16) is below 1e-40.
A few values are checked against plain quadrature of the definitions before fitting.

Forms (x = 1/m, m = n + K, n clamped to [1e-6, 1e10] like the exact normalizations):
  "log":  coef = m / (P(x) + ln(m) Q(x)),  P, Q polynomials (Horner in x).
          Why: 1/coef is exactly alpha(n) ln(w0) + beta(n) with rational alpha, beta for every
          rational lobe (one logarithm of w(s0) appears in the integral), so one log and two short
          polynomials in a bounded variable reproduce it; the closed form itself cancels near n = C.
          Constraints: P(0), Q(0) equal the exact n -> infinity limits (computed below from
          coef at n = 1e40, 1e50), so the relative error tends to 0 as n -> infinity.
  "poly": coef = m P(x).  Why: the Gaussian normalizations have no logarithm in their asymptotics,
          coef ~ (n + 2/3 + 8/(45 n)) / pi and (n + 8/3) / (4 pi), so m P(x) with P analytic at 0
          suffices. Constraint: P(0) equals the limit coef / n (1/pi, 1/(4 pi)).
The coefficients minimize the maximum relative error of 1/coef (log) or coef (poly) over a dense
log grid of [1, 1e4] (a linear program: the forms are linear in the coefficients), then are
rounded to 17 significant digits; all reported errors are recomputed from the rounded values,
in double and in float (numpy float32, the same operation order as the C++ and GLSL).
"""

import argparse
import math
import sys

import mpmath
import numpy as np
from mpmath import mp, mpf
from scipy.optimize import linprog

MODELS = ["modified_schlick", "modified_schlick_half", "schlick", "schlick_half", "gaussian", "gaussian_half"]

# Chosen forms: (family, K, degree of P, degree of Q).  Picked by --survey as the cheapest form whose
# maximum relative error on [1, 1e4] is below 5e-5 (half the required 1e-4), with K on a 0.5 grid.
FORMS = {
    "modified_schlick": ("log", 1.5, 3, 3),
    "modified_schlick_half": ("log", 8.0, 3, 3),
    "schlick": ("log", 2.5, 3, 2),
    "schlick_half": ("log", 9.5, 3, 2),
    "gaussian": ("poly", 3.0, 4, None),
    "gaussian_half": ("poly", 6.0, 6, None),
}

SPEC_MIN, SPEC_MAX = 1e-6, 1e10  # clamp_specularity in common.hpp
FIT_LO, FIT_HI = 1.0, 1e4
N_FIT = 12001  # grid points on [1, 1e4] (3000 per decade); also the verification grid
N_LO, N_HI = 1501, 2001  # grids of [1e-3, 1) and (1e4, 1e8]

# ---------------------------------------------------------------------------------------------
# Exact normalizations in mpmath


def rational_spec(model):
    """(P coefficients low -> high, C, k, s0, F) with E = F pi I (docs/normalization.md, section 2)."""
    c = mpf(5) / 4
    h = 1 / mpmath.sqrt(2)
    return {
        "modified_schlick": ([0, 0, 2 / c], c, 2, mpf(0), 2),
        "modified_schlick_half": ([0, 0, -2 / c, 0, 4 / c], c, 2, h, 8),
        "schlick": ([0, 0, mpf(1)], mpf(1), 1, mpf(0), 2),
        "schlick_half": ([0, 0, mpf(-1), 0, mpf(2)], mpf(1), 1, h, 8),
    }[model]


def rational_moment(model, n):
    p, C, k, s0, _ = rational_spec(model)
    b = C - n
    w0, w1 = n * (1 - s0) + C * s0, C
    if abs(b) < mpf(10) ** -20:
        return mp.quad(lambda s: sum(pj * s**j for j, pj in enumerate(p)) / (n * (1 - s) + C * s) ** k, [s0, 1])
    # s^j = ((w - n) / b)^j, ds = dw / b:  integral s^j / w^k ds = b^-(j+1) sum_i binom(j,i) (-n)^(j-i) W(i-k)
    total = mpf(0)
    for j, pj in enumerate(p):
        if pj == 0:
            continue
        acc = mpf(0)
        for i in range(j + 1):
            e = i - k
            W = mpmath.log(w1 / w0) if e == -1 else (w1 ** (e + 1) - w0 ** (e + 1)) / (e + 1)
            acc += mpmath.binomial(j, i) * (-n) ** (j - i) * W
        total += pj * acc / b ** (j + 1)
    return total


def gaussian_energy(model, n):
    half = model == "gaussian_half"
    A, freq, F = (mp.pi / 4, 4, 2 * mp.pi) if half else (mp.pi / 2, 2, mp.pi)
    # exp(-n A^2) < 1e-40 from here on, so extending the range to infinity is exact enough.
    if n >= (160 if half else 40):
        r = -mpf(freq) ** 2 / 2  # t_{k+1} = t_k * r / ((2k + 3) n); reflect r = -2, half r = -8
        term, total, k = mpf(1), mpf(1), 0
        while abs(term) > mpf(10) ** (-mp.dps):
            term *= r / ((2 * k + 3) * n)
            total += term
            k += 1
        return F * freq / (2 * n) * total
    f = lambda a: mpmath.exp(-n * a * a) * mpmath.sin(freq * a)
    return F * mp.quad(f, [0, A / 4, A / 2, A])


def exact_norm(model, n):
    n = mpf(n)
    if model.startswith("gaussian"):
        return 1 / gaussian_energy(model, n)
    return 1 / (rational_spec(model)[4] * mp.pi * rational_moment(model, n))


def definition_norm(model, n):
    """Independent check: plain quadrature of the energy integral of the definition."""
    n = mpf(n)
    if model.startswith("gaussian"):
        A, freq, F = (mp.pi / 4, 4, 2 * mp.pi) if model.endswith("half") else (mp.pi / 2, 2, mp.pi)
        inner = [mpf(j) / mpmath.sqrt(n) for j in (1, 2, 4, 8, 16)]  # breakpoints at the lobe's width
        pts = sorted(set([mpf(0), A] + [t for t in inner if t < A]))
        return 1 / (F * mp.quad(lambda a: mpmath.exp(-n * a * a) * mpmath.sin(freq * a), pts))
    p, C, k, s0, F = rational_spec(model)
    f = lambda t: sum(pj * (1 - t) ** j for j, pj in enumerate(p)) / (n * t + C * (1 - t)) ** k  # t = 1 - s
    pts = sorted(set([mpf(0), 1 - s0] + [mpf(10) ** j / n for j in range(-3, 4) if mpf(10) ** j / n < 1 - s0]))
    return 1 / (F * mp.pi * mp.quad(f, pts))


def exact_on(model, ns):
    # 60 digits cover the closed form's cancellation near n = C; the Gaussians need no more than 30.
    mp.dps = 30 if model.startswith("gaussian") else 60
    return np.array([float(exact_norm(model, mpf(float(v)))) for v in ns])


# ---------------------------------------------------------------------------------------------
# Forms


def asymptotes(model, K):
    """Exact P(0), Q(0): 1/coef * m -> P(0) + Q(0) ln(m) (log family), coef / m -> P(0) (poly)."""
    mp.dps = 90
    K = mpf(K)
    n1, n2 = mpf(10) ** 40, mpf(10) ** 50
    if model.startswith("gaussian"):
        return float(exact_norm(model, n2) / (n2 + K)), None
    g1, g2 = (n1 + K) / exact_norm(model, n1), (n2 + K) / exact_norm(model, n2)
    L1, L2 = mpmath.log(n1 + K), mpmath.log(n2 + K)
    q0 = (g2 - g1) / (L2 - L1)  # error O(ln(n)^2 / n) ~ 1e-37
    p0 = g1 - q0 * L1
    if abs(q0) < 1e-30:  # the modified Schlick lobes have no ln(n)/n term: exactly 0
        q0 = mpf(0)
    return float(p0), float(q0)


# The n -> infinity limits in closed form (docs/fast_norm.md derives them); asymptotes() must agree.
S0 = 1 / math.sqrt(2)
KNOWN_ASYMPTOTES = {
    "modified_schlick": (2.56 * math.pi, 0.0),  # 1/coef ~ 2 pi * 1.28 / n = 4 pi / (c^2 n)
    "modified_schlick_half": (10.24 * math.pi, 0.0),  # 16 pi / (c^2 n)
    "schlick": (-3 * math.pi, 2 * math.pi),  # 1/coef ~ 2 pi (ln n - 3/2) / n
    "schlick_half": (8 * math.pi * (math.log(1 - S0) - 55 / 24 + 2 * math.sqrt(2) / 3), 8 * math.pi),
    "gaussian": (1 / math.pi, None),  # coef ~ (n + 2/3) / pi
    "gaussian_half": (1 / (4 * math.pi), None),  # coef ~ (n + 8/3) / (4 pi)
}


def vander(x, deg):
    return np.vander(x, deg + 1, increasing=True)


def design(family, K, a, b, n):
    """Rows: basis functions evaluated at n, such that basis @ coeffs = target."""
    m = n + K
    x = 1 / m
    if family == "log":
        return np.hstack([vander(x, a), np.log(m)[:, None] * vander(x, b)]) * x[:, None]  # = 1/coef
    return vander(x, a) * m[:, None]  # = coef


def minimax(Phi, target, eq_rows, eq_vals):
    """min over c of max_i |Phi c / target - 1| subject to c[eq_rows[j]] = eq_vals[j] (HiGHS LP)."""
    A = Phi / target[:, None]
    rows, k = A.shape
    cost = np.zeros(k + 1)
    cost[-1] = 1
    A_ub = np.vstack([np.hstack([A, -np.ones((rows, 1))]), np.hstack([-A, -np.ones((rows, 1))])])
    b_ub = np.concatenate([np.ones(rows), -np.ones(rows)])
    A_eq = np.zeros((len(eq_rows), k + 1))
    for j, r in enumerate(eq_rows):
        A_eq[j, r] = 1
    res = linprog(cost, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=eq_vals,
                  bounds=[(None, None)] * k + [(0, None)], method="highs")
    if res.status != 0:
        raise RuntimeError(f"LP failed: {res.message}")
    return res.x[:k], res.x[-1]


def fit(model, family, K, a, b, n, exact):
    p0, q0 = asymptotes(model, K)
    kp, kq = KNOWN_ASYMPTOTES[model]
    if abs(p0 - kp) > 1e-14 * abs(kp) or (kq is not None and abs(q0 - kq) > 1e-14 * abs(kq)):
        sys.exit(f"{model}: asymptotes {p0}, {q0} disagree with the closed forms {kp}, {kq}")
    Phi = design(family, K, a, b, n)
    if family == "log":
        c, _ = minimax(Phi, 1 / exact, [0, a + 1], [p0, q0])
        return list(c[: a + 1]), list(c[a + 1:])
    c, _ = minimax(Phi, exact, [0], [p0])
    return list(c), None


def lit17(v):
    """A decimal literal with 17 significant digits (round-trips a double), without exponent."""
    if v == 0:
        return "0.0"
    return np.format_float_positional(v, precision=17, unique=False, fractional=False, trim="k")


def round17(c):
    return [float(lit17(v)) + 0.0 for v in c]  # + 0.0 turns -0.0 into 0.0


def evaluate(family, K, P, Q, n, dtype):
    """The fast form with the C++/GLSL operation order, in float64 or float32 (numpy, IEEE)."""
    t = lambda v: dtype(v)
    with np.errstate(all="raise"):
        nn = n.astype(dtype)
        nn = np.where(nn > t(SPEC_MIN), nn, t(SPEC_MIN))
        nn = np.where(nn < t(SPEC_MAX), nn, t(SPEC_MAX))
        m = nn + t(K)
        x = t(1) / m
        p = np.full_like(x, t(P[-1]))
        for c in reversed(P[:-1]):
            p = p * x + t(c)
        if family == "poly":
            return m * p
        L = np.log(m)
        q = np.full_like(x, t(Q[-1]))
        for c in reversed(Q[:-1]):
            q = q * x + t(c) if c != 0 else q * x
        return m / (p + L * q)


def condition(family, K, P, Q, n):
    """Rounding amplification: sum of |terms| over |result| of the final sum (double)."""
    m = n + K
    x = 1 / m
    absP = sum(abs(c) * x**i for i, c in enumerate(P))
    Pv = sum(c * x**i for i, c in enumerate(P))
    if family == "poly":
        return absP / np.abs(Pv)
    L = np.log(m)
    absQ = sum(abs(c) * x**i for i, c in enumerate(Q))
    Qv = sum(c * x**i for i, c in enumerate(Q))
    return (absP + np.abs(L) * absQ) / np.abs(Pv + L * Qv)


def op_count(family, a, b, Q):
    """(mul, add, div, log) after the clamp's two selects."""
    if family == "poly":
        return a + 1, a + 1, 1, 0
    q_adds = b - (1 if Q[0] == 0 else 0)
    return a + b + 1, 1 + a + q_adds + 1, 2, 1


def bound(measured):
    """The bound the docs state and the test checks: measured maximum + 5%, rounded up to 2 digits."""
    e = math.floor(math.log10(measured * 1.05))
    return f"{math.ceil(measured * 1.05 / 10 ** (e - 1)) / 10:.1f}e{e}"


def rel_err(approx, exact):
    return np.abs(approx / exact - 1)


# ---------------------------------------------------------------------------------------------


def sanity_checks():
    mp.dps = 40
    worst = 0.0
    for model in MODELS:
        for n in ["1e-3", "0.7", "1", "1.25", "3", "39.9", "40.1", "159", "161", "1e3", "1e6"]:
            a, b = exact_norm(model, mpf(n)), definition_norm(model, mpf(n))
            worst = max(worst, float(abs(a / b - 1)))
    print(f"# check: exact forms vs quadrature of the definitions, max rel. difference {worst:.1e}")
    if worst > 1e-25:
        sys.exit("reference check failed")
    # The paper's Fig. 2 (docs/paper.md), to 3 decimals.
    paper = {1: 0.419, 2: 0.600, 3: 0.765, 5: 1.073, 10: 1.793, 30: 4.476, 70: 9.634}
    for n, v in paper.items():
        if abs(float(exact_norm("modified_schlick", n)) - v) > 5.1e-4:
            sys.exit(f"paper value at n = {n} not reproduced")


def rational_minimax(f, x, a):
    """Smallest d such that some (1/x) P_a(x) / Q_{a-1}(x) has relative error <= d on the grid."""
    rows = len(x)
    Phi = vander(x, a) / x[:, None]
    F = f[:, None] * vander(x, a - 1)
    Qpos = vander(np.linspace(0, 1, 201), a - 1)
    lo, hi = 0.0, 0.1
    k = 2 * a + 1
    A_eq = np.zeros((1, k + 1))
    A_eq[0, a + 1] = 1
    cost = np.zeros(k + 1)
    cost[-1] = -1
    for _ in range(60):
        d = 0.5 * (lo + hi)
        # |P - f Q| <= d f Q  <=>  P - (1+d) f Q + t f <= 0  and  -P + (1-d) f Q + t f <= 0, maximize t
        A_ub = np.vstack([np.hstack([Phi, -(1 + d) * F, f[:, None]]), np.hstack([-Phi, (1 - d) * F, f[:, None]]),
                          np.hstack([np.zeros((len(Qpos), a + 1)), -Qpos, np.zeros((len(Qpos), 1))])])
        b_ub = np.concatenate([np.zeros(2 * rows), -1e-3 * np.ones(len(Qpos))])
        r = linprog(cost, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=[1.0],
                    bounds=[(None, None)] * k + [(None, 1.0)], method="highs")
        if r.status == 0 and r.x[-1] > 0:
            hi = d
        else:
            lo = d
        if hi - lo < 1e-3 * hi:
            break
    return hi


def survey(grid, exact):
    """Alternatives, for docs/fast_norm.md: rational in n, polynomial, log forms."""
    print("# survey: max rel. error on [1, 1e4] (minimax on the grid, unrounded coefficients)")
    for model in MODELS:
        f = exact[model]
        n = grid
        x = 1 / (1 + n)
        # rational of type (a, a-1) in n, written (1 + n) P_a(x) / Q_{a-1}(x); minimax by bisection on
        # the error bound with an LP feasibility test, denominator normalized Q(0) = 1, kept >= 1e-3
        # on x in [0, 1] (no pole for any n >= 0)
        for a in ((2, 3) if model.startswith("gaussian") else (3, 4, 5)):
            best = rational_minimax(f, x, a)
            print(f"#   {model:22s} rational ({a},{a - 1}) in n          {best:.1e}"
                  f"   ({2 * a} mul, {2 * a} add, 2 div, 0 log)")
        fam, K, _, _ = FORMS[model]
        cands = [("poly", K, d, None) for d in (4, 5, 6)] if fam == "poly" else \
                [("log", K, a, b) for a, b in ((3, 2), (3, 3), (4, 3))]
        for family, K, a, b in cands:
            P, Q = fit(model, family, K, a, b, n, f)
            e = rel_err(evaluate(family, K, P, Q, n, np.float64), f).max()
            mul, add, div, lg = op_count(family, a, b or 0, Q or [1])
            degs = f"deg P={a} Q={b}" if b is not None else f"deg P={a}    "
            print(f"#   {model:22s} {family} K={K:<4} {degs}      {e:.1e}"
                  f"   ({mul} mul, {add} add, {div} div, {lg} log)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--survey", action="store_true", help="also print the alternative forms")
    args = ap.parse_args()

    sanity_checks()
    grid = np.logspace(0, 4, N_FIT)
    grid_lo = np.logspace(-3, 0, N_LO)[:-1]
    grid_hi = np.logspace(4, 8, N_HI)[1:]
    grid_pos = np.logspace(-6, 10, 1601)
    print(f"# scipy {__import__('scipy').__version__}, numpy {np.__version__}, mpmath {mpmath.__version__}")
    exact = {m: exact_on(m, grid) for m in MODELS}
    if args.survey:
        survey(grid[::4], {m: v[::4] for m, v in exact.items()})  # 3001 points keep it quick

    for model in MODELS:
        family, K, a, b = FORMS[model]
        P, Q = fit(model, family, K, a, b, grid, exact[model])
        P, Q = round17(P), (round17(Q) if Q else None)
        ex_lo, ex_hi = exact_on(model, grid_lo), exact_on(model, grid_hi)
        e64 = rel_err(evaluate(family, K, P, Q, grid, np.float64), exact[model])
        grid_f = grid.astype(np.float32).astype(np.float64)
        e32 = rel_err(evaluate(family, K, P, Q, grid_f, np.float32).astype(np.float64), exact_on(model, grid_f))
        lo64 = rel_err(evaluate(family, K, P, Q, grid_lo, np.float64), ex_lo)
        hi64 = rel_err(evaluate(family, K, P, Q, grid_hi, np.float64), ex_hi)
        # float: at the float-rounded n, against the exact value there (as tests/test_fast_norm.cpp)
        lo_f, hi_f = (g.astype(np.float32).astype(np.float64) for g in (grid_lo, grid_hi))
        lo32 = rel_err(evaluate(family, K, P, Q, lo_f, np.float32).astype(np.float64), exact_on(model, lo_f))
        hi32 = rel_err(evaluate(family, K, P, Q, hi_f, np.float32).astype(np.float64), exact_on(model, hi_f))
        pos = [evaluate(family, K, P, Q, grid_pos, dt) for dt in (np.float64, np.float32)]
        ok_pos = all(np.all(np.isfinite(v)) and np.all(v > 0) for v in pos)
        kappa = condition(family, K, P, Q, grid_pos).max()
        f32 = evaluate(family, K, P, Q, grid_pos.astype(np.float32).astype(np.float64), np.float32).astype(np.float64)
        f64 = evaluate(family, K, P, Q, grid_pos.astype(np.float32).astype(np.float64), np.float64)
        track = (np.abs(f32 / f64 - 1) / (np.finfo(np.float32).eps * kappa)).max()
        mul, add, div, lg = op_count(family, a, b or 0, Q or [1])
        form = "m / (P(x) + log(m) Q(x))" if family == "log" else "m P(x)"
        print(f"\n{model}: {form}, m = n + {K}, x = 1/m; deg P = {a}" + (f", deg Q = {b}" if b else ""))
        print(f"  ops: {mul} mul, {add} add, {div} div, {lg} log (+ 2 selects of the clamp)")
        for name, cs in (("P", P), ("Q", Q)):
            if cs:
                print(f"  {name} (x^0 first): " + ", ".join(lit17(v) for v in cs))
        print(f"  max rel. error on [1, 1e4]: double {e64.max():.3e} at n = {grid[e64.argmax()]:.6g},"
              f" float {e32.max():.3e}; stated bound {bound(max(e64.max(), e32.max()))}")
        print(f"  max rel. error on [1e-3, 1): double {lo64.max():.3e} at n = {grid_lo[lo64.argmax()]:.3g},"
              f" float {lo32.max():.3e}; stated bound {bound(max(lo64.max(), lo32.max()))}")
        print(f"  max rel. error on (1e4, 1e8]: double {hi64.max():.3e} at n = {grid_hi[hi64.argmax()]:.3g},"
              f" float {hi32.max():.3e}; stated bound {bound(max(hi64.max(), hi32.max()))}")
        print(f"  finite and positive on [1e-6, 1e10] in double and float: {'yes' if ok_pos else 'NO'};"
              f" condition (sum |terms| / |sum|) <= {kappa:.3f}; float vs double <= {track:.2f} eps_f * condition")
        if not ok_pos:
            sys.exit(f"{model}: not finite and positive")


if __name__ == "__main__":
    main()
