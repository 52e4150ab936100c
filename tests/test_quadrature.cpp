// Properties of the adaptive Gauss-Kronrod integrator (include/schlickbrdf/quadrature.hpp):
// exactness of the G7/K15 panel, convergence on smooth and peaked integrands, honest error
// estimates (the reported error bounds the true error), reversed and empty intervals,
// breakpoints, endpoint singularities, interval limits and non-finite integrands.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include "schlickbrdf/quadrature.hpp"

#ifdef SCHLICKBRDF_HAVE_BOOST_MATH
#include <boost/math/quadrature/gauss_kronrod.hpp>
#endif

namespace sb = schlickbrdf;

namespace {

// Rounding allowance, in ulps of |exact|, when checking |value - exact| <= error: the final sum,
// the reference (computed in long double) and the cast back to T each round once or twice.
constexpr long double kBoundUlps = 4;

// A K15 panel on an exactly integrated polynomial sums 15 rounded products of rounded values:
// its error is a few ulps of resabs, 32 leaves room for pow() and the float tables.
constexpr long double kExactUlps = 32;

// The floor of the panel estimate is 50 eps resabs; 2x that says "the estimate is at the
// rounding floor", i.e. G7 and K15 agreed to rounding.
constexpr long double kFloorFactor = 100;

// Smooth integrands: tolerances a factor 10^3 above each type's epsilon, reachable in every
// type without hitting the 50 eps floor.
constexpr long double kSmoothTolUlps = 1000;

// Interval budget for the smooth and peaked cases; quadrature_capacity is the hard ceiling.
constexpr int kIntervals = 200;

// Peaked lobes x^n and 1/(1+n(1-x))^2 for n up to 1e6: largest evaluation count accepted.
// Observed at most 855 (1/(1+n(1-x))^2 without breakpoints, n = 1e6, double); 1000 catches a
// regression towards blind bisection, which needs thousands.
constexpr int kMaxPeakedEvaluations = 1000;

// A node x is rounded by up to eps/2, which an integrand of conditioning kappa = |x f'/f|
// amplifies to kappa eps/2 relative; the x-variable lobes have kappa <= 2n, so 2n eps bounds the
// integral's share (the node errors partly cancel: observed at most 0.21 n eps).
constexpr long double kConditioningFactor = 2;

// Endpoint singularities: a tolerance far below what a few intervals can reach, and the
// interval limits tried; the integrator must then say it failed or report a large error.
constexpr double kSingularTol = 1e-14;
constexpr int kSingularLimits[] = {1, 2, 5, 10, 20, 50};

// Seed of the random polynomial coefficients (fixed, so failures reproduce).
constexpr std::uint32_t kSeed = 20240613u;

// Accuracy of the rule tables: they are written as T(decimal literal), which rounds through
// double, so a long double rule is only double-accurate (documented in quadrature.hpp).
template <class T>
long double rule_epsilon() {
  const long double e = std::numeric_limits<T>::epsilon();
  const long double ed = std::numeric_limits<double>::epsilon();
  return e > ed ? e : ed;
}

// Catch2 v2 prints doubles in fixed notation (1e-17 shows as 0.0); CAPTURE(sci(x)) instead.
template <class T>
std::string sci(T x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6Le", static_cast<long double>(x));
  return buf;
}

template <class T>
long double ulp_slack(long double exact) {
  return kBoundUlps * static_cast<long double>(std::numeric_limits<T>::epsilon()) *
         std::fabs(exact);
}

// The core property: the reported error bounds the true error (up to a few ulps of |exact|).
// extra: an allowance the integrator cannot know about (the conditioning of f, see the x^n test).
template <class T>
void require_error_bounds(const sb::integration_result<T>& r, long double exact,
                          long double extra = 0) {
  const long double value = r.value;
  const long double true_error = std::fabs(value - exact);
  CAPTURE(sci(value), sci(exact), sci(true_error), sci(r.error), r.evaluations, r.intervals,
          r.converged);
  REQUIRE(true_error <= static_cast<long double>(r.error) + ulp_slack<T>(exact) + extra);
}

template <class T>
void require_panel_error_bounds(const sb::gk15_result<T>& r, long double exact) {
  const long double value = r.value;
  const long double true_error = std::fabs(value - exact);
  CAPTURE(sci(value), sci(exact), sci(true_error), sci(r.error), sci(r.resabs), sci(r.resasc));
  REQUIRE(true_error <= static_cast<long double>(r.error) + ulp_slack<T>(exact));
}

// The embedded 7-point Gauss rule, computed from the shared tables (gauss_kronrod15 returns only
// the Kronrod value).
template <class T, class F>
T gauss7(F f, T a, T b) {
  constexpr sb::detail::gk15_table<T> table{};
  const T c = T(0.5) * (a + b);
  const T h = T(0.5) * (b - a);
  T s = table.wg[3] * f(c);
  for (int j = 0; j < 3; ++j) {
    const T x = h * table.xgk[2 * j + 1];
    s += table.wg[j] * (f(c - x) + f(c + x));
  }
  return s * h;
}

// Integral of x^k over [a, b], in long double.
long double monomial_integral(int k, long double a, long double b) {
  return (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1);
}

// The lobe of the paper (docs/paper.md) times u, f(u) u = 2u^2 / (c (n(1-u) + cu)^2) with
// c = 1.25, written in t = 1 - u so the peak sits where points are dense (see the t-lobe test).
constexpr double kLobeC = 1.25;

double paper_lobe_in_t(double t, double n) {
  const double u = 1 - t;
  const double d = n * t + kLobeC * u;
  return 2 * u * u / (kLobeC * d * d);
}

// Closed form of integral_0^1 of the above (docs/normalization.md, section 2), valid away from n = c.
long double paper_lobe_integral(long double n) {
  const long double c = 1.25L;
  const long double b = c - n;
  return (2 / c) * (b * (1 + n / c) - 2 * n * std::log(c / n)) / (b * b * b);
}

// Breakpoints where a lobe of exponent n lives: 10^-k for k = 1 .. log10(n) + 1 (at most 7),
// i.e. down to a tenth of the lobe width 1/n. Returned as distances from the peak.
int peak_breakpoints(double n, double* dist) {
  int np = 0;
  for (int k = 1; k <= 7 && std::pow(10.0, k - 1) <= 10 * n; ++k) {
    dist[np++] = std::pow(10.0, -k);
  }
  return np;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The panel: exactness and the estimate of one G7/K15 application.

TEMPLATE_TEST_CASE("K15 panel integrates every monomial through degree 23 to rounding level",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  const T intervals[][2] = {{T(0), T(1)}, {T(-1), T(1)}, {T(0.5), T(2)}};
  for (const auto& ab : intervals) {
    for (int k = 0; k <= 23; ++k) {
      const T a = ab[0];
      const T b = ab[1];
      const auto f = [k](T x) { return static_cast<T>(std::pow(x, k)); };
      const sb::gk15_result<T> r = sb::gauss_kronrod15(f, a, b);
      const long double exact = monomial_integral(k, a, b);
      const long double err = std::fabs(static_cast<long double>(r.value) - exact);
      CAPTURE(k, sci(a), sci(b), sci(r.value), sci(exact), sci(err), sci(r.resabs));
      REQUIRE(err <= kExactUlps * rule_epsilon<T>() * static_cast<long double>(r.resabs));
      require_panel_error_bounds(r, exact);
    }
  }
}

TEMPLATE_TEST_CASE("K15 panel integrates a random degree-23 polynomial to rounding level",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> coef(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    long double c[24];
    for (long double& ci : c) {
      ci = static_cast<T>(coef(rng));  // exactly representable in T
    }
    const auto p = [&c](T x) {
      T s = T(0);
      for (int k = 23; k >= 0; --k) {
        s = s * x + static_cast<T>(c[k]);
      }
      return s;
    };
    const T a = T(-0.25);
    const T b = T(1.5);
    long double exact = 0;
    for (int k = 0; k <= 23; ++k) {
      exact += c[k] * monomial_integral(k, a, b);
    }
    const sb::gk15_result<T> r = sb::gauss_kronrod15(p, a, b);
    const long double err = std::fabs(static_cast<long double>(r.value) - exact);
    CAPTURE(trial, sci(r.value), sci(exact), sci(err), sci(r.resabs));
    REQUIRE(err <= kExactUlps * rule_epsilon<T>() * static_cast<long double>(r.resabs));
  }
}

TEMPLATE_TEST_CASE("G7 embedded rule is exact through degree 13 and not at degree 14",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  for (int k = 0; k <= 14; ++k) {
    const auto f = [k](T x) { return static_cast<T>(std::pow(x, k)); };
    const long double g = gauss7(f, T(-1), T(1));
    const long double exact = monomial_integral(k, -1, 1);
    const long double err = std::fabs(g - exact);
    CAPTURE(k, sci(g), sci(exact), sci(err));
    if (k <= 13) {
      REQUIRE(err <= kExactUlps * rule_epsilon<T>() * 2);  // resabs <= 2 on [-1, 1]
    } else {
      REQUIRE(err > 1e-5L);  // 1.85e-4 by mpmath
    }
  }
}

TEMPLATE_TEST_CASE("K15 panel is not exact at degree 24", "[quadrature]", double, long double) {
  // float is left out: the degree-24 error (5.7e-9 absolute on [-1, 1], by mpmath) is below
  // float's rounding level.
  using T = TestType;
  const auto f = [](T x) { return static_cast<T>(std::pow(x, 24)); };
  const sb::gk15_result<T> r = sb::gauss_kronrod15(f, T(-1), T(1));
  const long double exact = monomial_integral(24, -1, 1);
  const long double err = std::fabs(static_cast<long double>(r.value) - exact);
  CAPTURE(sci(r.value), sci(exact), sci(err), sci(r.error));
  REQUIRE(err > 1e-9L);
  require_panel_error_bounds(r, exact);
}

TEMPLATE_TEST_CASE("panel estimate is at the rounding floor through degree 13 and above it at 14",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  for (int k = 0; k <= 14; ++k) {
    const auto f = [k](T x) { return static_cast<T>(std::pow(x, k)); };
    const sb::gk15_result<T> r = sb::gauss_kronrod15(f, T(-1), T(1));
    const long double floor_level = kFloorFactor * rule_epsilon<T>() * r.resabs;
    CAPTURE(k, sci(r.value), sci(r.error), sci(r.resabs), sci(r.resasc), sci(floor_level));
    if (k <= 13) {
      REQUIRE(r.error <= floor_level);
    } else {
      REQUIRE(r.error > floor_level);
    }
  }
}

TEMPLATE_TEST_CASE("panel estimate bounds the true error of monomials up to degree 40",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  for (int k = 0; k <= 40; ++k) {
    const auto f = [k](T x) { return static_cast<T>(std::pow(x, k)); };
    CAPTURE(k);
    require_panel_error_bounds(sb::gauss_kronrod15(f, T(0), T(1)), monomial_integral(k, 0, 1));
    require_panel_error_bounds(sb::gauss_kronrod15(f, T(-1), T(1)), monomial_integral(k, -1, 1));
  }
}

TEST_CASE("panel error estimate follows the QUADPACK formula", "[quadrature]") {
  // Recompute err from value, resasc and an independent G7:
  // resasc * min(1, (200 |K - G| / resasc)^1.5), floored at 50 eps resabs.
  const auto f = [](double x) { return std::exp(3 * x) * std::cos(5 * x); };
  const double a = 0.0;
  const double b = 2.0;
  const sb::gk15_result<double> r = sb::gauss_kronrod15(f, a, b);
  const double g = gauss7(f, a, b);
  const double eps = std::numeric_limits<double>::epsilon();
  double expected = std::fabs(r.value - g);
  expected = r.resasc * std::fmin(1.0, std::pow(200 * expected / r.resasc, 1.5));
  expected = std::fmax(50 * eps * r.resabs, expected);
  CAPTURE(sci(r.value), sci(g), sci(r.error), sci(expected), sci(r.resabs), sci(r.resasc));
  REQUIRE(r.error == Approx(expected).epsilon(1e-12));
  REQUIRE(r.resabs >= std::fabs(r.value));
}

// ---------------------------------------------------------------------------------------------
// The adaptive integrator.

TEMPLATE_TEST_CASE("smooth integrands converge and the error bounds the true error",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  const T tol = T(kSmoothTolUlps) * std::numeric_limits<T>::epsilon();
  // rel_tol must stay above the rule's own floor (50 eps of double for long double).
  const T rtol = T(kSmoothTolUlps * rule_epsilon<T>());

  SECTION("exp on [-1, 2]") {
    const auto r =
        sb::integrate([](T x) { return std::exp(x); }, T(-1), T(2), tol, rtol, kIntervals);
    CHECK(r.converged);
    require_error_bounds(r, std::exp(2.0L) - std::exp(-1.0L));
  }
  SECTION("exp on [0, 30], a wide range of magnitudes") {
    const auto r =
        sb::integrate([](T x) { return std::exp(x); }, T(0), T(30), T(0), rtol, kIntervals);
    CHECK(r.converged);
    require_error_bounds(r, std::exp(30.0L) - 1);
  }
  SECTION("exp on the narrow interval [1, 1 + 2^-20] takes one panel") {
    // Boost 1.74's gauss_kronrod bisects this to max depth (it compares an unscaled interval error
    // with a scaled tolerance, docs/quadrature.md); a scaled estimate must not.
    const T b = T(1) + std::ldexp(T(1), -20);
    const auto r =
        sb::integrate([](T x) { return std::exp(x); }, T(1), b, T(0), rtol, kIntervals);
    CHECK(r.converged);
    CHECK(r.evaluations == 15);
    // e^b - e = e expm1(b - 1): the difference of exponentials would cancel 6 digits away.
    require_error_bounds(r, std::exp(1.0L) * std::expm1(static_cast<long double>(b) - 1));
  }
  SECTION("sin on [0, 3]") {
    const auto r =
        sb::integrate([](T x) { return std::sin(x); }, T(0), T(3), tol, rtol, kIntervals);
    CHECK(r.converged);
    require_error_bounds(r, 1 - std::cos(3.0L));
  }
  SECTION("sin over 20 periods, whose integral is nearly 0") {
    // The absolute tolerance is scaled by the integral of |sin|, 80, since the rounding floor of
    // the estimate is 50 eps resabs.
    const T b = T(40) * sb::pi_v<T>;
    const auto r = sb::integrate([](T x) { return std::sin(x); }, T(0), b, T(80) * rtol, T(0),
                                 kIntervals);
    CHECK(r.converged);
    const long double half = static_cast<long double>(b) / 2;
    require_error_bounds(r, 2 * std::sin(half) * std::sin(half));  // 1 - cos b, no cancellation
  }
  SECTION("Runge's function 1/(1+25x^2) on [-1, 1]") {
    const auto r = sb::integrate([](T x) { return T(1) / (T(1) + T(25) * x * x); }, T(-1), T(1),
                                 tol, rtol, kIntervals);
    CHECK(r.converged);
    require_error_bounds(r, 0.4L * std::atan(5.0L));
  }
}

TEMPLATE_TEST_CASE("peaked lobes in t = 1-x converge with breakpoints 10^-k, few evaluations",
                   "[quadrature]", float, double, long double) {
  // x^n = exp(n log1p(-t)) and 1/(1+n(1-x))^2 = 1/(1+nt)^2, both with integral 1/(n+1) on [0,1].
  // In t the peak sits at 0, where floating-point points are dense, so f is well conditioned
  // (|t f'/f| <= 2 where f matters) and the tight bound applies. The plain mode, as energy.hpp
  // integrates its lobes: at 1000 eps the extrapolating mode's roundoff test (QUADPACK's iroff)
  // stops first on these peaks, with a flag.
  using T = TestType;
  constexpr sb::quadrature_mode plain = sb::quadrature_mode::adaptive;
  const T rtol = T(kSmoothTolUlps * rule_epsilon<T>());
  for (double n = 10; n <= 1e6; n *= 10) {
    double dist[8];
    const int np = peak_breakpoints(n, dist);
    T points[8];
    for (int i = 0; i < np; ++i) {
      points[i] = static_cast<T>(dist[i]);
    }
    const T tn = static_cast<T>(n);
    const long double exact = 1 / (static_cast<long double>(tn) + 1);
    int calls = 0;
    const auto power = [tn, &calls](T t) {
      ++calls;
      return std::exp(tn * std::log1p(-t));
    };
    const auto rational = [tn](T t) {
      const T d = T(1) + tn * t;
      return T(1) / (d * d);
    };
    CAPTURE(n, np);
    const auto rp = sb::integrate(power, T(0), T(1), points, np, T(0), rtol, kIntervals, plain);
    CAPTURE(rp.evaluations, rp.intervals);
    CHECK(rp.converged);
    CHECK(rp.evaluations == calls);
    CHECK(rp.evaluations <= kMaxPeakedEvaluations);
    require_error_bounds(rp, exact);
    const auto rr = sb::integrate(rational, T(0), T(1), points, np, T(0), rtol, kIntervals, plain);
    CAPTURE(rr.evaluations, rr.intervals);
    CHECK(rr.converged);
    CHECK(rr.evaluations <= kMaxPeakedEvaluations);
    require_error_bounds(rr, exact);
    // 1/(1+nt)^2 has a heavy tail that every node sees, so plain bisection finds it too.
    const auto rb = sb::integrate(rational, T(0), T(1), T(0), rtol, kIntervals, plain);
    CAPTURE(rb.evaluations, rb.intervals);
    CHECK(rb.converged);
    CHECK(rb.evaluations <= kMaxPeakedEvaluations);
    require_error_bounds(rb, exact);
  }
}

TEMPLATE_TEST_CASE("peaked lobes in x converge with breakpoints 1-10^-k up to argument rounding",
                   "[quadrature]", float, double, long double) {
  // The same lobes written in x, peak at x = 1. A node x carries a rounding error of eps/2, and
  // f(x(1+d)) = f(x)(1 + kappa d) with kappa = |x f'/f| = n for x^n and up to 2n for the
  // rational lobe, so the integrand itself is uncertain by kappa eps: no estimate can see that
  // (quadrature.hpp, Limits), and the bound is checked with that allowance on top.
  // float stops at n = 1e3: near 1 its points are 6e-8 apart, so from n = 1e4 on the panels
  // near 1 become too narrow to bisect and the integrator (honestly) reports converged == false.
  // The plain mode, as in the test above.
  using T = TestType;
  constexpr sb::quadrature_mode plain = sb::quadrature_mode::adaptive;
  const T rtol = T(kSmoothTolUlps * rule_epsilon<T>());
  const double max_n = std::is_same<T, float>::value ? 1e3 : 1e6;
  for (double n = 10; n <= max_n; n *= 10) {
    double dist[8];
    const int np = peak_breakpoints(n, dist);
    T points[8];
    for (int i = 0; i < np; ++i) {
      points[i] = T(1) - static_cast<T>(dist[i]);
    }
    const T tn = static_cast<T>(n);
    const long double exact = 1 / (static_cast<long double>(tn) + 1);
    const long double conditioning =
        kConditioningFactor * n * std::numeric_limits<T>::epsilon() * exact;
    const auto power = [tn](T x) { return std::pow(x, tn); };
    const auto rational = [tn](T x) {
      const T d = T(1) + tn * (T(1) - x);
      return T(1) / (d * d);
    };
    CAPTURE(n, np, sci(conditioning));
    const auto rp = sb::integrate(power, T(0), T(1), points, np, T(0), rtol, kIntervals, plain);
    CAPTURE(rp.evaluations, rp.intervals);
    CHECK(rp.converged);
    CHECK(rp.evaluations <= kMaxPeakedEvaluations);
    require_error_bounds(rp, exact, conditioning);
    const auto rr = sb::integrate(rational, T(0), T(1), points, np, T(0), rtol, kIntervals, plain);
    CAPTURE(rr.evaluations, rr.intervals);
    CHECK(rr.converged);
    CHECK(rr.evaluations <= kMaxPeakedEvaluations);
    require_error_bounds(rr, exact, conditioning);
  }
}

TEST_CASE("the paper's lobe integral matches its closed form for n from 10 to 1e6",
          "[quadrature]") {
  // integral_0^1 of u f(u), integrated in t = 1-u.
  const double rtol = 1e-12;
  for (double n = 10; n <= 1e6; n *= 10) {
    double points[8];
    const int np = peak_breakpoints(n, points);
    const auto f = [n](double t) { return paper_lobe_in_t(t, n); };
    const auto r = sb::integrate(f, 0.0, 1.0, points, np, 0.0, rtol, kIntervals);
    CAPTURE(n, r.evaluations, r.intervals);
    CHECK(r.converged);
    CHECK(r.evaluations <= kMaxPeakedEvaluations);
    require_error_bounds(r, paper_lobe_integral(n));
  }
}

TEST_CASE("a peak narrower than every node spacing is invisible without breakpoints",
          "[quadrature]") {
  // The documented limit of quadrature.hpp: x^(10^6) underflows at every node of [0, 1], so
  // the integrator sees f = 0 and reports value 0, error 0, converged. Breakpoints fix it
  // (test above); this test keeps the documentation honest.
  const auto r = sb::integrate([](double x) { return std::pow(x, 1e6); }, 0.0, 1.0, 0.0, 1e-10,
                               kIntervals);
  CAPTURE(sci(r.value), sci(r.error), r.evaluations);
  CHECK(r.value == 0.0);
  CHECK(r.error == 0.0);
  CHECK(r.converged);
}

TEMPLATE_TEST_CASE("reversed limits give exactly the negated integral", "[quadrature]", float,
                   double, long double) {
  using T = TestType;
  const T rtol = T(kSmoothTolUlps * rule_epsilon<T>());
  const auto f = [](T x) { return std::exp(x) * std::sin(T(3) * x); };
  const T points[] = {T(0.5), T(1.5)};
  const auto fwd = sb::integrate(f, T(0), T(2), points, 2, T(0), rtol, kIntervals);
  const auto rev = sb::integrate(f, T(2), T(0), points, 2, T(0), rtol, kIntervals);
  CAPTURE(sci(fwd.value), sci(rev.value), sci(fwd.error), sci(rev.error));
  CHECK(rev.value == -fwd.value);
  CHECK(rev.error == fwd.error);
  CHECK(rev.evaluations == fwd.evaluations);
  CHECK(rev.intervals == fwd.intervals);
  CHECK(rev.converged == fwd.converged);
  // integral of e^x sin 3x = e^x (sin 3x - 3 cos 3x) / 10
  const auto F = [](long double x) {
    return std::exp(x) * (std::sin(3 * x) - 3 * std::cos(3 * x)) / 10;
  };
  require_error_bounds(rev, F(0) - F(2));
  // The single panel too: its sign follows b - a.
  const auto p = sb::gauss_kronrod15(f, T(2), T(0));
  const auto q = sb::gauss_kronrod15(f, T(0), T(2));
  CHECK(p.value == -q.value);
  CHECK(p.error == q.error);
}

TEMPLATE_TEST_CASE("an empty interval a == b gives 0, converged, without evaluating f",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  int calls = 0;
  const auto f = [&calls](T x) {
    ++calls;
    return x;
  };
  const T p[] = {T(0.5)};
  const auto r = sb::integrate(f, T(0.5), T(0.5), p, 1, T(0), T(0), kIntervals);
  CHECK(r.value == T(0));
  CHECK(r.error == T(0));
  CHECK(r.converged);
  CHECK(r.evaluations == 0);
  CHECK(calls == 0);
  const auto g = sb::gauss_kronrod15(f, T(2), T(2));
  CHECK(g.value == T(0));
  CHECK(g.error == T(0));
}

TEST_CASE("breakpoints are sorted, deduplicated and filtered to the open interval",
          "[quadrature]") {
  const auto f = [](double x) { return x < 0.3 ? 1.0 : std::exp(x); };  // a jump at 0.3
  const double clean[] = {0.3, 0.7};
  const double messy[] = {0.7, -5.0, 0.3, 1.0, 0.7, std::numeric_limits<double>::quiet_NaN(),
                          0.0, 0.3, 42.0};
  const auto r1 = sb::integrate(f, 0.0, 1.0, clean, 2, 0.0, 1e-13, kIntervals);
  const auto r2 = sb::integrate(f, 0.0, 1.0, messy, 9, 0.0, 1e-13, kIntervals);
  CAPTURE(sci(r1.value), sci(r2.value), r1.evaluations, r2.evaluations);
  CHECK(r1.value == r2.value);
  CHECK(r1.error == r2.error);
  CHECK(r1.intervals == r2.intervals);
  CHECK(r1.evaluations == 45);  // three smooth panels, no bisection
  CHECK(r1.converged);
  const long double exact = 0.3L + std::exp(1.0L) - std::exp(0.3L);
  require_error_bounds(r1, exact);
  // Without the breakpoint the jump forces bisection, but the estimate stays honest.
  const auto r3 = sb::integrate(f, 0.0, 1.0, 0.0, 1e-13, kIntervals);
  CAPTURE(r3.evaluations, r3.intervals);
  CHECK(r3.evaluations > r1.evaluations);
  require_error_bounds(r3, exact);
  // nullptr with npoints = 0 is the no-breakpoint overload.
  const auto r4 = sb::integrate(f, 0.0, 1.0, nullptr, 0, 0.0, 1e-13, kIntervals);
  CHECK(r4.value == r3.value);
  CHECK(r4.evaluations == r3.evaluations);
}

TEMPLATE_TEST_CASE("endpoint singularities never pass silently with a wrong value",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  const T tol = T(kSingularTol);
  struct Case {
    const char* name;
    T (*f)(T);
    long double exact;
  };
  const Case cases[] = {
      {"x^-1/2", [](T x) { return T(1) / std::sqrt(x); }, 2.0L},
      {"log x", [](T x) { return std::log(x); }, -1.0L},
  };
  for (const Case& c : cases) {
    for (int limit : kSingularLimits) {
      // Plain bisection: a tight tolerance is out of reach of a few intervals, no silent pass.
      const auto r = sb::integrate(c.f, T(0), T(1), tol, tol, limit, sb::quadrature_mode::adaptive);
      const long double true_error = std::fabs(static_cast<long double>(r.value) - c.exact);
      CAPTURE(c.name, limit, sci(r.value), sci(r.error), sci(true_error), r.intervals,
              r.converged);
      CHECK(r.intervals <= limit);
      CHECK_FALSE(r.converged);
      require_error_bounds(r, c.exact);
      // Extrapolation reaches it within 10 intervals (x^-1/2: 1.3e-15 true, 5.8e-15 estimated);
      // converged only when it is met, and honest either way.
      const auto e = sb::integrate(c.f, T(0), T(1), tol, tol, limit);
      const long double e_true = std::fabs(static_cast<long double>(e.value) - c.exact);
      CAPTURE(sci(e.value), sci(e.error), sci(e_true), e.intervals, e.converged, e.roundoff);
      CHECK(e.intervals <= limit);
      if (e.converged) CHECK(e_true <= static_cast<long double>(tol) * (1 + std::fabs(c.exact)) + ulp_slack<T>(c.exact));
      if (!e.roundoff) require_error_bounds(e, c.exact);
    }
    // With the full capacity and a reachable tolerance it converges, still honestly.
    const T reachable = T(1e3) * T(rule_epsilon<T>());
    const auto r = sb::integrate(c.f, T(0), T(1), T(0), reachable, sb::quadrature_capacity);
    CAPTURE(c.name, sci(r.value), sci(r.error), r.evaluations, r.intervals);
    CHECK(r.converged);
    require_error_bounds(r, c.exact);
  }
}

TEST_CASE("the interval count never exceeds max_intervals or quadrature_capacity",
          "[quadrature]") {
  // 1/x on (0, 1] is not integrable: plain bisection can only run out of intervals; the
  // extrapolating mode may stop earlier, with a flag (roundoff or divergence), never converged.
  const auto f = [](double x) { return 1.0 / x; };
  for (sb::quadrature_mode mode : {sb::quadrature_mode::adaptive, sb::quadrature_mode::extrapolate}) {
    const bool plain = mode == sb::quadrature_mode::adaptive;
    for (int limit : {1, 7, 100}) {
      const auto r = sb::integrate(f, 0.0, 1.0, 1e-8, 1e-8, limit, mode);
      CAPTURE(plain, limit, r.intervals, r.evaluations);
      CHECK_FALSE(r.converged);
      CHECK(r.intervals <= limit);
      if (plain) CHECK(r.intervals == limit);
      CHECK(r.evaluations == 15 + 30 * (r.intervals - 1));
    }
    const auto r = sb::integrate(f, 0.0, 1.0, 1e-8, 1e-8, 1000000, mode);
    CAPTURE(plain, r.intervals);
    CHECK_FALSE(r.converged);
    CHECK(r.intervals <= sb::quadrature_capacity);
    if (plain) CHECK(r.intervals == sb::quadrature_capacity);
  }
  // max_intervals <= 0 still evaluates the initial panel.
  const auto z = sb::integrate([](double x) { return x; }, 0.0, 1.0, 1e-8, 1e-8, 0);
  CHECK(z.evaluations == 15);
  CHECK(z.converged);
  require_error_bounds(z, 0.5L);
}

TEMPLATE_TEST_CASE("a tolerance below the rounding floor is reported as not converged",
                   "[quadrature]", float, double, long double) {
  using T = TestType;
  // Plain bisection runs into the interval limit; the extrapolating mode sees at once that the
  // first panel's estimate is at the rounding floor (QUADPACK's ier = 2) and says so.
  const auto plain = sb::integrate([](T x) { return std::exp(x); }, T(0), T(1), T(0), T(0), 20,
                                   sb::quadrature_mode::adaptive);
  CAPTURE(sci(plain.value), sci(plain.error), plain.intervals);
  CHECK_FALSE(plain.converged);
  CHECK(plain.intervals == 20);
  require_error_bounds(plain, std::exp(1.0L) - 1);
  const auto r = sb::integrate([](T x) { return std::exp(x); }, T(0), T(1), T(0), T(0), 20);
  CAPTURE(sci(r.value), sci(r.error), r.intervals, r.roundoff);
  CHECK_FALSE(r.converged);
  CHECK(r.roundoff);
  CHECK(r.intervals == 1);
  require_error_bounds(r, std::exp(1.0L) - 1);
}

TEST_CASE("non-finite integrand values give converged == false without crashing",
          "[quadrature]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  SECTION("NaN on part of the interval") {
    const auto r = sb::integrate([nan](double x) { return x < 0.25 ? nan : x; }, 0.0, 1.0, 1e-10,
                                 1e-10, kIntervals);
    CHECK_FALSE(r.converged);
    CHECK(r.error == inf);
    CHECK(r.evaluations == 15);
  }
  SECTION("a pole hit exactly by the centre node") {
    // 0.5 is the centre of [0, 1]; 1/(x - 0.5) there is +inf.
    const auto r = sb::integrate([](double x) { return 1.0 / (x - 0.5); }, 0.0, 1.0, 1e-10,
                                 1e-10, kIntervals);
    CHECK_FALSE(r.converged);
    CHECK(r.error == inf);
  }
  SECTION("log of negative arguments after a few bisections") {
    // log(x - 1e-3) is NaN below 1e-3: no node of [0, 1] is there (the lowest is 0.0043),
    // but bisecting towards the singularity at 1e-3 reaches one.
    const auto r = sb::integrate([](double x) { return std::log(x - 1e-3); }, 0.0, 1.0,
                                 static_cast<const double*>(nullptr), 0, 0.0, 0.0, kIntervals);
    CAPTURE(r.evaluations, r.intervals);
    CHECK(r.evaluations > 15);
    CHECK(r.error == inf);
    CHECK(r.intervals <= kIntervals);
    CHECK_FALSE(r.converged);
    const auto s = sb::integrate([](double x) { return std::log(x); }, -1.0, 1.0, 1e-10, 1e-10,
                                 kIntervals);
    CHECK_FALSE(s.converged);
    CHECK(std::isnan(s.value));
  }
  SECTION("infinite everywhere, and in float") {
    const auto r =
        sb::integrate([inf](double) { return inf; }, 0.0, 1.0, 1e-10, 1e-10, kIntervals);
    CHECK_FALSE(r.converged);
    const float finf = std::numeric_limits<float>::infinity();
    const auto s = sb::integrate([finf](float x) { return x > 0.9f ? finf : x; }, 0.0f, 1.0f,
                                 1e-5f, 1e-5f, kIntervals);
    CHECK_FALSE(s.converged);
  }
  SECTION("non-finite limits are refused without evaluating f") {
    int calls = 0;
    const auto f = [&calls](double x) {
      ++calls;
      return x;
    };
    CHECK_FALSE(sb::integrate(f, 0.0, inf, 1e-10, 1e-10, kIntervals).converged);
    CHECK_FALSE(sb::integrate(f, nan, 1.0, 1e-10, 1e-10, kIntervals).converged);
    CHECK(calls == 0);
  }
}

#ifdef SCHLICKBRDF_HAVE_BOOST_MATH
TEST_CASE("integrals agree with Boost.Math gauss_kronrod<double, 15> as an independent oracle",
          "[quadrature]") {
  // Boost's own estimate is |K - G| per leaf, pessimistic for smooth f; agreement within the sum
  // of both estimates (plus rounding) is what two honest integrators must show.
  using boost::math::quadrature::gauss_kronrod;
  struct Case {
    const char* name;
    double (*f)(double);
    double a;
    double b;
  };
  const Case cases[] = {
      {"exp(-x^2) on [0, 3]", [](double x) { return std::exp(-x * x); }, 0.0, 3.0},
      {"sqrt(x) cos(x) on [0, 2]", [](double x) { return std::sqrt(x) * std::cos(x); }, 0.0,
       2.0},
      {"paper lobe n=100, in t = 1-u", [](double t) { return paper_lobe_in_t(t, 100.0); }, 0.0,
       1.0},
      {"cos(10x)/(1+x^2) on [-2, 3]", [](double x) { return std::cos(10 * x) / (1 + x * x); },
       -2.0, 3.0},
  };
  for (const Case& c : cases) {
    double boost_error = 0;
    const double oracle =
        gauss_kronrod<double, 15>::integrate(c.f, c.a, c.b, 20, 1e-12, &boost_error);
    // abs_tol too: cos(10x)/(1+x^2) integrates to 0.0077 from |f| ~ 1, so 1e-12 relative alone
    // would be below the 50 eps floor.
    const auto r = sb::integrate(c.f, c.a, c.b, 1e-13, 1e-12, kIntervals);
    CAPTURE(c.name, sci(oracle), sci(boost_error), sci(r.value), sci(r.error), r.evaluations);
    CHECK(r.converged);
    const double diff = std::fabs(r.value - oracle);
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * std::fabs(oracle);
    CHECK(diff <= r.error + boost_error + rounding);
  }
}
#endif
