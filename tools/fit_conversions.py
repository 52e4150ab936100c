#!/usr/bin/env python3
"""Fit the cheap conversions of include/schlickbrdf/conversion.hpp (and their GLSL twin).

    python3 tools/fit_conversions.py build/bin/schlickbrdf     # writes the two generated files
    python3 tools/fit_conversions.py --glsl-only               # the GLSL file again from the .inc

Pure Python (no packages): the exact values come from the program itself, `schlickbrdf convert`
(the least-squares relation of conversion.hpp, solved in double to ~1e-12), for every model that
`schlickbrdf models` lists, so a new row of model_list.inc gets its fits by running this again.

Form, per model and direction (x the given parameter, y the converted one):
    ln y = slope ln x + sum_{k<16} c_k T_k(t),   t = 2 (ln x - lo) / (hi - lo) - 1 in [-1, 1],
slope the asymptote's power (1 for n <-> Phong exponent, -1/2 for n -> alpha, -2 for alpha -> n),
[lo, hi] ln of the range that the model's n in [2, 1e4] maps to.  Why: every equivalent is a smooth,
slowly varying factor times that power of x on a log scale, and a Chebyshev series in ln x is
near-minimax there without any optimizer.  The c_k are the discrete Chebyshev transform on 48
Chebyshev nodes (least squares on those nodes, the interpolant's leading terms), rounded to 17
digits; the maximum relative error of y is then measured on 121 points (the nodes, the range
ends and 79 points evenly spaced in t) and written beside each fit.  Deterministic.
Why degree 15 and n >= 2: the half-vector models' Phong equivalents and every model's n for a
given alpha vanish at a finite parameter just below the range (n ~ 0.6, alpha ~ 0.6), so ln y has
a logarithmic singularity near the lower end of n and the series converges slowly; degree 7 on
[1, 1e4] left errors up to 2e-2.
"""

import math
import struct
import subprocess
import sys

N_NODES = 48  # Chebyshev nodes of the transform
N_CHECK = 79  # extra check points, evenly spaced in t
TERMS = 16  # degree 15: the errors printed (the lower range end lies near where an equivalent vanishes)
N_LO, N_HI = 2.0, 1e4  # the fitted range of the model's n (half-vector equivalents vanish below ~0.6)
# The inverse fits (n from a Phong exponent or an alpha) stop where n no longer moves the
# highlight: where the inverse's log-slope exceeds its asymptote's power by 1 / MIN_RESPONSE, it is
# ill-conditioned (a 1% error of x is more than 4% of n for Phong) and, for the three-quadratic
# lobe, whose shape tends to a fixed one as n grows, its equivalent saturates, so n(x) has a
# singularity no series fits (17% error on n in [2, 1e4]). Checked on RESPONSE_GRID points of n.
MIN_RESPONSE = 0.25
RESPONSE_GRID = 25

# Directions: (kind, from, to, slope); "model" stands for the model's own name.
KINDS = [
    ("phong_exponent", "model", "phong", 1.0),
    ("specularity_from_phong_exponent", "phong", "model", 1.0),
    ("ggx_alpha", "model", "ggx", -0.5),
    ("specularity_from_ggx_alpha", "ggx", "model", -2.0),
]

INC = "include/schlickbrdf/conversion_fits.inc"
GLSL = "shaders/schlickbrdf/conversion_fits.glsl"
KIND_IDS = {k[0]: i for i, k in enumerate(KINDS)}


def convert(program, src, x, dst):
    out = subprocess.run([program, "convert", "--from", src, "--param", repr(x), "--to", dst],
                         check=True, capture_output=True, text=True).stdout
    return float(out)


def models(program):
    out = subprocess.run([program, "models"], check=True, capture_output=True, text=True).stdout
    return [line.split()[0] for line in out.splitlines() if line.strip()]


def chebyshev_values(t):
    v = [1.0, t]
    while len(v) < TERMS:
        v.append(2 * t * v[-1] - v[-2])
    return v[:TERMS]


def evaluate(fit, x):
    slope, lo, hi, c = fit
    lx = math.log(x)
    t = min(1.0, max(-1.0, 2 * (lx - lo) / (hi - lo) - 1))
    b1 = b2 = 0.0
    for k in range(TERMS - 1, 0, -1):
        b1, b2 = c[k] + 2 * t * b1 - b2, b1
    return math.exp(slope * lx + (c[0] + t * b1 - b2))


def x_of(t, lo, hi):
    return math.exp(lo + (t + 1) * (hi - lo) / 2)


def fit_direction(program, model, kind, src, dst, slope, lo, hi):
    src = model if src == "model" else src
    dst = model if dst == "model" else dst
    nodes = [math.cos(math.pi * (j + 0.5) / N_NODES) for j in range(N_NODES)]
    g = []
    for t in nodes:
        x = x_of(t, lo, hi)
        g.append(math.log(convert(program, src, x, dst)) - slope * math.log(x))
    c = []
    for k in range(TERMS):
        s = sum(gj * chebyshev_values(t)[k] for gj, t in zip(g, nodes)) * 2 / N_NODES
        c.append(float("%.17g" % (s / 2 if k == 0 else s)))
    fit = (slope, lo, hi, c)
    checks = nodes + [-1.0, 1.0] + [-1 + 2 * (i + 1) / (N_CHECK + 1) for i in range(N_CHECK)]
    err = 0.0
    for t in checks:
        x = min(math.exp(hi), max(math.exp(lo), x_of(t, lo, hi)))
        exact = convert(program, src, x, dst)
        err = max(err, abs(evaluate(fit, x) / exact - 1))
    return fit, err


def responsive_top(program, model, ref, slope):
    """The largest n of the grid in [N_LO, N_HI] below which the model's equivalent still moves:
    the saturated tail (steps with |d ln x / d ln n| < MIN_RESPONSE / |slope|, slope the asymptote's
    power of the inverse, so 1 / |slope| is the forward map's own asymptotic log-slope) is cut
    off; a slow start at small n is not."""
    ns = [N_LO * (N_HI / N_LO) ** (i / (RESPONSE_GRID - 1)) for i in range(RESPONSE_GRID)]
    lx = [math.log(convert(program, model, n, ref)) for n in ns]
    for i in range(RESPONSE_GRID - 1, 0, -1):
        if abs(lx[i] - lx[i - 1]) >= MIN_RESPONSE * math.log(ns[i] / ns[i - 1]) / abs(slope):
            return ns[i]
    return N_HI


def ranges(program, model):
    """ln ranges of x per kind: n in [N_LO, N_HI] (the inverses: up to responsive_top) and what it
    maps to."""
    ln_n = (math.log(N_LO), math.log(N_HI))
    r = sorted(math.log(convert(program, model, n, "phong"))
               for n in (N_LO, responsive_top(program, model, "phong", 1.0)))
    a = sorted(math.log(convert(program, model, n, "ggx"))
               for n in (N_LO, responsive_top(program, model, "ggx", -2.0)))
    return {"phong_exponent": ln_n, "specularity_from_phong_exponent": tuple(r), "ggx_alpha": ln_n,
            "specularity_from_ggx_alpha": tuple(a)}


def row_text(model, kind, fit, err):
    slope, lo, hi, c = fit
    nums = ", ".join(["%.17g" % v for v in [slope, lo, hi]] + ["%.2g" % err] + ["%.17g" % v for v in c])
    return "  X(%s, %s, %s)" % (model, kind, nums)


def write_inc(rows):
    with open(INC, "w") as f:
        f.write("// Generated by tools/fit_conversions.py (do not edit): the fitted conversions of conversion.hpp,\n"
                "// X(model, kind, slope, lo, hi, max_rel_error, c0, ..., c15), the form in conversion.hpp's comment.\n"
                "#define SBRDF_CONVERSION_FIT_LIST(X) \\\n")
        f.write(" \\\n".join(row_text(*r) for r in rows) + "\n")


def glsl_float(v):
    """A GLSL float literal of v: float(v), the value C++ T(v) gives, in 9 significant digits (float's
    round trip) with a point or exponent; 9 digits of the double itself could round to the float
    on the other side of a rounding boundary."""
    text = "%.9g" % struct.unpack("f", struct.pack("f", v))[0]
    return text if ("." in text or "e" in text) else text + ".0"


def glsl_name(model, kind):
    return "sbrdf_conversion_fit_%s_%d" % (model, KIND_IDS[kind])


def glsl_coefficients(model, kind, fit, err):
    """The fit's 16 Chebyshev coefficients as a global constant array (SBRDF_CONST and
    SBRDF_ARRAY_BEGIN/END, common.glsl: the same text is GLSL and HLSL)."""
    arr = ", ".join(glsl_float(v) for v in fit[3])
    return "SBRDF_CONST SBRDF_HIGHP float %s[16] = SBRDF_ARRAY_BEGIN(float, 16) %s SBRDF_ARRAY_END;\n" % (
        glsl_name(model, kind), arr)


def glsl_row(model, kind, fit, err):
    slope, lo, hi, c = fit
    return ("  if (m == SBRDF_MODEL_%s && kind == %d)  // max relative error %.2g (double)\n"
            "    return sbrdf_conversion_fit(x, %s, %s, %s, %s);\n"
            % (model.upper(), KIND_IDS[kind], err, glsl_float(slope), glsl_float(lo), glsl_float(hi),
               glsl_name(model, kind)))


def write_glsl(rows):
    with open(GLSL, "w") as f:
        f.write("// Generated by tools/fit_conversions.py (do not edit): the fitted conversions of\n"
                "// include/schlickbrdf/conversion_fits.inc, dispatched by model id and kind\n"
                "// (SBRDF_CONVERSION_KIND_*); -1.0 for a model without fits. Included by conversion.glsl.\n\n"
                "#ifndef SBRDF_CONVERSION_FITS_GLSL\n#define SBRDF_CONVERSION_FITS_GLSL\n\n")
        f.write("".join(glsl_coefficients(*r) for r in rows))
        f.write("\nSBRDF_HIGHP float sbrdf_conversion_fast_fit(SBRDF_HIGHP int m, SBRDF_HIGHP int kind, SBRDF_HIGHP float x) {\n")
        f.write("".join(glsl_row(*r) for r in rows))
        f.write("  return -1.0;\n}\n\n#endif  // SBRDF_CONVERSION_FITS_GLSL\n")


def rows_from_inc():
    """The rows of the existing conversion_fits.inc (model, kind, (slope, lo, hi, c), err)."""
    rows = []
    with open(INC) as f:
        for line in f:
            line = line.strip().rstrip("\\").strip()
            if not line.startswith("X("):
                continue
            fields = [t.strip() for t in line[2:line.rindex(")")].split(",")]
            slope, lo, hi, err = (float(v) for v in fields[2:6])
            rows.append((fields[0], fields[1], (slope, lo, hi, [float(v) for v in fields[6:]]), err))
    return rows


def main():
    if sys.argv[1:] == ["--glsl-only"]:  # the GLSL twin again from the .inc, without refitting
        write_glsl(rows_from_inc())
        return
    program = sys.argv[1] if len(sys.argv) > 1 else "build/bin/schlickbrdf"
    rows = []
    for model in models(program):
        rng = ranges(program, model)
        for kind, src, dst, slope in KINDS:
            fit, err = fit_direction(program, model, kind, src, dst, slope, *rng[kind])
            rows.append((model, kind, fit, err))
            print("%-24s %-34s range e^[%.4f, %.4f]  max rel error %.3g" % (model, kind, rng[kind][0], rng[kind][1], err))
    write_inc(rows)
    write_glsl(rows)


if __name__ == "__main__":
    main()
