#!/usr/bin/env python3
"""The quadrature test battery: the integrals, their exact values, and tests/quadrature_battery.hpp.

    python3 tools/quadrature_battery.py            # writes tests/quadrature_battery.hpp (needs mpmath)

One list (BATTERY) serves three readers: this script, which computes every exact value with mpmath
at 40 digits (a closed form where one exists, else mpmath.quad split at every singularity, kink
and oscillation period) and writes the C++ table (at most one breakpoint per case); the battery test (tests/test_quadrature_battery.cpp),
which integrates each case with the library; and tools/compare_quadrature_scipy.py, which runs
scipy's quad (QUADPACK's QAGS / QAGP) on the same cases.

Sources: Kahaner's 21 test integrals as listed by Gander and Gautschi 2000 ("Adaptive
Quadrature -- Revisited", BIT 40), the test families of Piessens et al. 1983 (QUADPACK, chapter
"testing"), and endpoint / interior singularities, a jump and a kink of our own.

Each case: name, C++ expression in x (double), Python expression in x (mpmath functions as `m.`,
also valid with `math` as `m` for scipy), a, b, the exact value (a function of mpmath returning
an mpf), its provenance, and the breakpoints a user would give (used only by the "with
breakpoints" cases; none otherwise).
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HEADER = os.path.join(ROOT, "tests", "quadrature_battery.hpp")


def case(name, cpp, py, a, b, exact, provenance, points=(), feature=None):
    """feature: (centre, width) of the integrand's narrowest feature (a peak), for the test's
    check whether the sampling resolved it: some node within `width` of `centre`."""
    return dict(name=name, cpp=cpp, py=py, a=a, b=b, exact=exact, provenance=provenance, points=list(points),
                feature=feature)


def split(m, f, a, b, pieces):
    """mpmath.quad over `pieces` equal subintervals of [a, b] (oscillations, narrow features)."""
    nodes = [m.mpf(a) + (m.mpf(b) - m.mpf(a)) * k / pieces for k in range(pieces + 1)]
    return m.quad(f, nodes, maxdegree=10)


def kahaner():
    """Kahaner's 21 integrals (Gander and Gautschi 2000, table 1)."""
    return [
        case("kahaner_01 exp(x)", "std::exp(x)", "m.exp(x)", 0, 1, lambda m: m.e - 1, "closed form e - 1"),
        case("kahaner_02 step at 0.3", "x > 0.3 ? 1.0 : 0.0", "(1.0 if x > 0.3 else 0.0)", 0, 1,
             lambda m: m.mpf(7) / 10, "closed form 0.7"),
        case("kahaner_03 sqrt(x)", "std::sqrt(x)", "m.sqrt(x)", 0, 1, lambda m: m.mpf(2) / 3, "closed form 2/3"),
        case("kahaner_04 23/25 cosh(x) - cos(x)", "23.0 / 25.0 * std::cosh(x) - std::cos(x)",
             "23.0 / 25.0 * m.cosh(x) - m.cos(x)", -1, 1,
             lambda m: m.mpf(46) / 25 * m.sinh(1) - 2 * m.sin(1), "closed form 46/25 sinh 1 - 2 sin 1"),
        case("kahaner_05 1/(x^4 + x^2 + 0.9)", "1.0 / (x * x * x * x + x * x + 0.9)", "1.0 / (x**4 + x**2 + 0.9)", -1, 1,
             lambda m: m.quad(lambda x: 1 / (x**4 + x**2 + m.mpf(9) / 10), [-1, 0, 1]), "mpmath.quad (smooth)"),
        case("kahaner_06 x^1.5", "x * std::sqrt(x)", "x * m.sqrt(x)", 0, 1, lambda m: m.mpf(2) / 5, "closed form 0.4"),
        case("kahaner_07 x^-0.5", "1.0 / std::sqrt(x)", "1.0 / m.sqrt(x)", 0, 1, lambda m: m.mpf(2), "closed form 2"),
        case("kahaner_08 1/(1 + x^4)", "1.0 / (1.0 + x * x * x * x)", "1.0 / (1.0 + x**4)", 0, 1,
             lambda m: m.quad(lambda x: 1 / (1 + x**4), [0, 1]), "mpmath.quad (smooth)"),
        case("kahaner_09 2/(2 + sin(10 pi x))", "2.0 / (2.0 + std::sin(10.0 * kPi * x))",
             "2.0 / (2.0 + m.sin(10.0 * m.pi * x))", 0, 1, lambda m: 2 / m.sqrt(3), "closed form 2/sqrt(3)"),
        case("kahaner_10 1/(1 + x)", "1.0 / (1.0 + x)", "1.0 / (1.0 + x)", 0, 1, lambda m: m.log(2), "closed form ln 2"),
        case("kahaner_11 1/(1 + e^x)", "1.0 / (1.0 + std::exp(x))", "1.0 / (1.0 + m.exp(x))", 0, 1,
             lambda m: 1 + m.log(2 / (1 + m.e)), "closed form 1 + ln(2/(1 + e))"),
        case("kahaner_12 x/(e^x - 1)", "x / std::expm1(x)", "x / m.expm1(x)", 0, 1,
             lambda m: m.quad(lambda x: x / m.expm1(x) if x else m.mpf(1), [0, 1]), "mpmath.quad (smooth)"),
        case("kahaner_13 sin(100 pi x)/(pi x)", "std::sin(100.0 * kPi * x) / (kPi * x)",
             "m.sin(100.0 * m.pi * x) / (m.pi * x)", 0.1, 1,
             lambda m: (m.si(100 * m.pi) - m.si(10 * m.pi)) / m.pi, "closed form (Si(100 pi) - Si(10 pi)) / pi"),
        case("kahaner_14 sqrt(50) e^(-50 pi x^2)", "std::sqrt(50.0) * std::exp(-50.0 * kPi * x * x)",
             "m.sqrt(50.0) * m.exp(-50.0 * m.pi * x * x)", 0, 10,
             lambda m: m.erf(m.sqrt(50 * m.pi) * 10) / 2, "closed form erf(10 sqrt(50 pi)) / 2"),
        case("kahaner_15 25 e^(-25 x)", "25.0 * std::exp(-25.0 * x)", "25.0 * m.exp(-25.0 * x)", 0, 10,
             lambda m: 1 - m.exp(-250), "closed form 1 - e^-250"),
        case("kahaner_16 50/(pi (2500 x^2 + 1))", "50.0 / (kPi * (2500.0 * x * x + 1.0))",
             "50.0 / (m.pi * (2500.0 * x * x + 1.0))", 0, 10, lambda m: m.atan(500) / m.pi, "closed form atan(500) / pi"),
        case("kahaner_17 50 (sin(50 pi x)/(50 pi x))^2", "sinc_squared(x)",
             "50.0 * (m.sin(50.0 * m.pi * x) / (50.0 * m.pi * x))**2", 0.01, 1,
             lambda m: split(m, lambda x: 50 * (m.sin(50 * m.pi * x) / (50 * m.pi * x))**2, m.mpf(1) / 100, 1, 99),
             "mpmath.quad over 99 pieces (one per half period)"),
        case("kahaner_18 cos(cos x + 3 sin x + 2 cos 2x + 3 sin 2x + 3 cos 3x)", "kahaner18(x)",
             "m.cos(m.cos(x) + 3 * m.sin(x) + 2 * m.cos(2 * x) + 3 * m.sin(2 * x) + 3 * m.cos(3 * x))", 0, "pi",
             lambda m: split(m, lambda x: m.cos(m.cos(x) + 3 * m.sin(x) + 2 * m.cos(2 * x) + 3 * m.sin(2 * x)
                                                + 3 * m.cos(3 * x)), 0, m.pi, 64),
             "mpmath.quad over 64 pieces"),
        case("kahaner_19 log(x)", "std::log(x)", "m.log(x)", 0, 1, lambda m: m.mpf(-1), "closed form -1"),
        case("kahaner_20 1/(1.005 + x^2)", "1.0 / (1.005 + x * x)", "1.0 / (1.005 + x * x)", -1, 1,
             lambda m: 2 * m.atan(1 / m.sqrt(m.mpf(1005) / 1000)) / m.sqrt(m.mpf(1005) / 1000),
             "closed form 2 atan(1/sqrt(1.005)) / sqrt(1.005)"),
        case("kahaner_21 sum of three sech peaks", "kahaner21(x)",
             "sum(1.0 / m.cosh(20.0**i * (x - 2.0 * i / 10.0)) for i in (1, 2, 3))", 0, 1,
             lambda m: sum((m.atan(m.sinh(m.mpf(20)**i * (1 - m.mpf(2 * i) / 10)))
                            - m.atan(m.sinh(-m.mpf(20)**i * m.mpf(2 * i) / 10))) / m.mpf(20)**i for i in (1, 2, 3)),
             "closed form: sech(k t) integrates to atan(sinh(k t)) / k", feature=(0.6, 1.0 / 8000.0)),
    ]


def quadpack_families():
    """The test families of QUADPACK's book (Piessens et al. 1983), a few members each."""
    out = []
    for alpha in (-0.9, -0.5, 0.5):
        out.append(case("x^a log(1/x), a = %g" % alpha, "std::pow(x, %r) * std::log(1.0 / x)" % alpha,
                        "x**%r * m.log(1.0 / x)" % alpha, 0, 1,
                        lambda m, al=alpha: 1 / (m.mpf(al) + 1)**2, "closed form 1/(a + 1)^2"))
    for a in (5, 10, 15, 20):
        w = 4.0**-a
        out.append(case("4^-a / ((x - pi/4)^2 + 16^-a), a = %d" % a,
                        "%r / ((x - kPi / 4.0) * (x - kPi / 4.0) + %r)" % (w, w * w),
                        "%r / ((x - m.pi / 4.0)**2 + %r)" % (w, w * w), 0, 1,
                        lambda m, w=w: m.atan((1 - m.pi / 4) / m.mpf(w)) + m.atan((m.pi / 4) / m.mpf(w)),
                        "closed form atan((1 - pi/4) 4^a) + atan(pi/4 4^a) (the C++ peak width is the double 4^-a)",
                        feature=(0.7853981633974483, w)))
    for a in (3, 6, 9):
        out.append(case("cos(2^a sin x), a = %d" % a, "std::cos(%r * std::sin(x))" % (2.0**a),
                        "m.cos(%r * m.sin(x))" % (2.0**a), 0, "pi",
                        lambda m, a=a: m.pi * m.besselj(0, m.mpf(2)**a), "closed form pi J0(2^a)"))
    return out


def singularities():
    """Endpoint and interior singularities, a jump and a kink."""
    out = []
    for alpha in (-0.8, -0.9, -0.95, -0.99):
        out.append(case("x^%g" % alpha, "std::pow(x, %r)" % alpha, "x**%r" % alpha, 0, 1,
                        lambda m, al=alpha: 1 / (m.mpf(al) + 1), "closed form 1/(a + 1)"))
    third = "1.0 / 3.0"
    for with_point in (False, True):
        out.append(case("|x - 1/3|^-0.5%s" % (", breakpoint" if with_point else ""),
                        "1.0 / std::sqrt(std::fabs(x - %s))" % third, "1.0 / m.sqrt(abs(x - 1.0 / 3.0))", 0, 1,
                        lambda m: 2 * (m.sqrt(m.mpf(1) / 3) + m.sqrt(m.mpf(2) / 3)),
                        "closed form 2 (sqrt(1/3) + sqrt(2/3)) (the C++ 1/3 is the double nearest)",
                        points=[1.0 / 3.0] if with_point else []))
        out.append(case("log|x - 0.7|%s" % (", breakpoint" if with_point else ""), "std::log(std::fabs(x - 0.7))",
                        "m.log(abs(x - 0.7))", 0, 1,
                        lambda m: m.mpf(7) / 10 * m.log(m.mpf(7) / 10) + m.mpf(3) / 10 * m.log(m.mpf(3) / 10) - 1,
                        "closed form c ln c + (1 - c) ln(1 - c) - 1, c = 0.7", points=[0.7] if with_point else []))
    out.append(case("|x - 0.4| (kink)", "std::fabs(x - 0.4)", "abs(x - 0.4)", 0, 1,
                    lambda m: (m.mpf(4) / 10)**2 / 2 + (m.mpf(6) / 10)**2 / 2, "closed form (0.4^2 + 0.6^2) / 2"))
    return out


BATTERY = kahaner() + quadpack_families() + singularities()


def limit(v, m):
    return m.pi if v == "pi" else m.mpf(v)


def cpp_limit(v):
    return "kPi" if v == "pi" else repr(float(v))


def main():
    import mpmath as m
    m.mp.dps = 40
    rows = []
    for c in BATTERY:
        exact = c["exact"](m)
        rows.append((c, m.nstr(exact, 30, min_fixed=-1, max_fixed=-1)))
        print("%-60s %s" % (c["name"], m.nstr(exact, 20)))
    with open(HEADER, "w") as f:
        f.write("// Generated by tools/quadrature_battery.py (do not edit): the quadrature battery, %d integrals.\n"
                "// Exact values from mpmath at 40 digits (provenance per case), carried to 30 digits. The\n"
                "// integrands are written for double; kPi, sinc_squared, kahaner18 and kahaner21 come from\n"
                "// tests/test_quadrature_battery.cpp, which includes this file.\n"
                "inline const battery_case kBattery[] = {\n" % len(rows))
        for c, exact in rows:
            point = c["points"][0] if c["points"] else 0.0
            centre, width = c["feature"] if c["feature"] else (0.0, 0.0)
            f.write('    {"%s", [](double x) { return %s; }, %s, %s, %sL, "%s", %r, %s, %r, %r},\n' % (
                c["name"], c["cpp"], cpp_limit(c["a"]), cpp_limit(c["b"]), exact, c["provenance"], point,
                "true" if c["points"] else "false", centre, width))
        f.write("};\n")
    print("wrote", HEADER)


if __name__ == "__main__":
    sys.exit(main())
