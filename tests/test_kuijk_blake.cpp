// Known values of the three-quadratic lobe (kuijk_blake.hpp): the peak, value and slope continuity
// at the breakpoints a and b, zero support beyond b, the small-n rule (n clamped up to n_min where
// a = b), and the closed-form normalization against the mpmath references and an independent
// long-double quadrature of the definition.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include <schlickbrdf/schlickbrdf.hpp>

#include "reference_values.hpp"

namespace sb = schlickbrdf;

namespace {

// The accuracy claim for exact normalizations in double: 1e-14 relative against the
// 40-digit references (measured 8.8e-16 on [1e-3, 1e10] with the prototype).
constexpr double double_norm_rel_tol = 1e-14;
// Lobe values where the formula is evaluated with a handful of roundings: a few ulps.
constexpr double lobe_rel_tol = 8 * 2.2e-16;
// One-sided finite differences of the slope at a breakpoint with step h: the second derivative
// (|lobe''| <= 2 / (a b)) times h, relative to the slope 2 / b; h = 1e-7 gives 1e-7 / a at most
// plus rounding 2.2e-16 / h = 2e-9.
constexpr double slope_step = 1e-7;
constexpr double slope_rel_tol = 1e-5;
// The specularities the known values are checked at: below n_min, at it, the horizon-cut ranges
// (a >= pi/2 below 0.80, b >= pi/2 below 2.22), the half model's cuts (2a, 2b = pi/2 near 1.75
// and 13.7) and large n.
const double test_ns[] = {1e-3, 0.5, 0.629186262923246772552, 0.7, 0.9, 1.5, 1.75, 2.2, 2.3, 10, 13.7, 50, 1e4, 1e8};

struct breaks {
  double a, b;
};

// a and b straight from the formula (no clamp): the test's own reading of the definition.
breaks formula_ab(double n) {
  return {(n + 5.6) / (n * (0.09 * n + 5.2)), (n + 65) / (5 * n + 31.7)};
}

double lobe_at_angle(double alpha, double n) { return sb::kuijk_blake_lobe(std::cos(alpha), n); }

// integral over alpha in [lo, hi] of lobe sin(2 alpha) by composite Gauss-Kronrod in long double,
// the kinks a and b as breakpoints: an independent check of the closed form (no series).
long double quadrature_J(long double a, long double b, long double n) {
  const long double half_pi = 1.57079632679489661923132169163975144L;
  std::vector<long double> pts = {0.0L};
  for (long double p : {a, b})
    if (p < half_pi) pts.push_back(p);
  pts.push_back(b < half_pi ? b : half_pi);
  long double total = 0;
  auto f = [&](long double x) { return sb::kuijk_blake_lobe(std::cos(x), n) * std::sin(2 * x); };
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    if (pts[i + 1] <= pts[i]) continue;
    auto r = sb::integrate(f, pts[i], pts[i + 1], nullptr, 0, 0.0L, 1e-18L, 1000);
    total += r.value;
  }
  return total;
}

}  // namespace

TEST_CASE("kuijk_blake: the lobe peaks at 1 for u = 1 and is 0 at and below the horizon", "[known_values][kuijk_blake]") {
  for (double n : test_ns) {
    CAPTURE(n);
    CHECK(sb::kuijk_blake_lobe(1.0, n) == 1.0);
    CHECK(sb::kuijk_blake_lobe(1.0f, float(n)) == 1.0f);
    CHECK(sb::kuijk_blake_lobe(0.0, n) == 0.0);
    CHECK(sb::kuijk_blake_lobe(-0.5, n) == 0.0);
    CHECK(sb::kuijk_blake_lobe(1.5, n) == 1.0);  // u > 1 read as 1
  }
}

TEST_CASE("kuijk_blake: the three pieces at interior points", "[known_values][kuijk_blake]") {
  // n = 10: a = 15.6 / 61 = 0.25573770..., b = 75 / 81.7 = 0.91799265...
  const double n = 10;
  const breaks k = formula_ab(n);
  REQUIRE(k.a == Approx(15.6 / 61.0).epsilon(lobe_rel_tol));
  REQUIRE(k.b == Approx(75.0 / 81.7).epsilon(lobe_rel_tol));
  const double inner = 0.5 * k.a, middle = 0.5 * (k.a + k.b), beyond = 1.01 * k.b;
  CHECK(lobe_at_angle(inner, n) == Approx(1 - inner * inner / (k.a * k.b)).epsilon(1e-13));
  CHECK(lobe_at_angle(middle, n) == Approx((middle - k.b) * (middle - k.b) / (k.b * (k.b - k.a))).epsilon(1e-13));
  CHECK(lobe_at_angle(beyond, n) == 0.0);
  // Monotone in alpha, within [0, 1].
  double prev = 1;
  for (int i = 0; i <= 1000; ++i) {
    const double v = sb::kuijk_blake_lobe(1 - i / 1000.0, n);
    CHECK(v >= 0.0);
    CHECK(v <= prev);
    prev = v;
  }
}

TEST_CASE("kuijk_blake: value and slope are continuous at alpha = a and alpha = b", "[known_values][kuijk_blake]") {
  for (double n : {0.9, 1.5, 2.3, 10.0, 50.0, 1e4}) {
    CAPTURE(n);
    const breaks k = formula_ab(n);
    for (double p : {k.a, k.b}) {
      if (p + slope_step >= 0.5 * sb::pi_v<double>) continue;  // beyond the horizon
      CAPTURE(p);
      const double below = lobe_at_angle(p - slope_step, n), above = lobe_at_angle(p + slope_step, n);
      const double at = p == k.a ? (k.b - k.a) / k.b : 0.0;  // the value both pieces give
      CHECK(std::fabs(below - at) <= 2 * slope_step * 2 / k.b);
      CHECK(std::fabs(above - at) <= 2 * slope_step * 2 / k.b);
      // slopes: -2 / b at a from both sides, 0 at b from both sides
      const double left = (lobe_at_angle(p, n) - below) / slope_step;
      const double right = (above - lobe_at_angle(p, n)) / slope_step;
      const double expect = p == k.a ? -2 / k.b : 0.0;
      CHECK(left == Approx(expect).epsilon(slope_rel_tol).margin(2 * slope_step / (k.a * k.b)));
      CHECK(right == Approx(expect).epsilon(slope_rel_tol).margin(2 * slope_step / (k.a * k.b)));
    }
  }
}

TEST_CASE("kuijk_blake: n is clamped up to n_min, the root of a(n) = b(n)", "[known_values][kuijk_blake]") {
  const double n_min = sb::detail::kuijk_blake_n_min<double>;
  // The root: a(n_min) = b(n_min) to rounding, a < b above, a > b below.
  const breaks at = formula_ab(n_min);
  CHECK(at.a == Approx(at.b).epsilon(1e-15));
  CHECK(formula_ab(n_min * (1 + 1e-9)).a < formula_ab(n_min * (1 + 1e-9)).b);
  CHECK(formula_ab(n_min * (1 - 1e-9)).a > formula_ab(n_min * (1 - 1e-9)).b);
  // The cubic 0.09 n^3 + 6.05 n^2 + 278.3 n - 177.52 vanishes there (its slope is about 286).
  CHECK(std::fabs(((0.09 * n_min + 6.05) * n_min + 278.3) * n_min - 177.52) < 1e-12);
  // Every n below n_min (and n <= 0, NaN) is the model at n_min: lobes and normalizations alike.
  for (double n : {0.0, 1e-300, 1e-6, 0.1, 0.5, 0.629, -3.0, std::nan("")}) {
    CAPTURE(n);
    for (double u : {1.0, 0.9, 0.5, 0.2, 0.01}) CHECK(sb::kuijk_blake_lobe(u, n) == sb::kuijk_blake_lobe(u, n_min));
    CHECK(sb::kuijk_blake_norm(n) == sb::kuijk_blake_norm(n_min));
    CHECK(sb::kuijk_blake_half_norm(n) == sb::kuijk_blake_half_norm(n_min));
  }
  // At n_min the lobe is the single quadratic 1 - alpha^2 / b^2 (b = 1.883 > pi/2: cut at the horizon).
  const double b = at.b;
  CHECK(b > 0.5 * sb::pi_v<double>);
  for (double alpha : {0.1, 0.7, 1.5})
    CHECK(lobe_at_angle(alpha, n_min) == Approx(1 - alpha * alpha / (b * b)).epsilon(1e-12));
  // Above n_min the lobe moves with n (a second interval opens).
  CHECK(lobe_at_angle(1.2, 0.7) != lobe_at_angle(1.2, n_min));
}

TEST_CASE("kuijk_blake: large n tends to the limit lobe (1 - alpha / 0.2)^2, not to a delta", "[known_values][kuijk_blake]") {
  // b(n) = 0.2 + 58.66 / (5 n + 31.7) and a(n) ~ 11.1 / n: at n = 1e8, b = 0.2 + 1.2e-7 and
  // a = 1.1e-7, so (b - alpha)^2 / (b (b - a)) differs from the limit by about
  // 2 (b - 0.2) / (0.2 - alpha) + a / b relative: 2.4e-5 at alpha = 0.19.
  const double n = 1e8;
  const double limit_rel_tol = 3e-5;
  for (double alpha : {0.01, 0.05, 0.1, 0.19})
    CHECK(lobe_at_angle(alpha, n) == Approx((1 - alpha / 0.2) * (1 - alpha / 0.2)).epsilon(limit_rel_tol));
  CHECK(lobe_at_angle(0.2001, n) == 0.0);
  // coef tends to 1 / (pi J(0, 0.2)) = 48.0 (reflect) and 1 / (pi J(0, 0.4)) = 12.2 (half); E ~ b^3,
  // so from n = 1e8 to 1e10 (b - 0.2 from 1.2e-7 to 1.2e-9) coef moves by 3 * 1.2e-7 / 0.2 = 1.8e-6.
  const double coef_limit_rel_tol = 2e-6;
  CHECK(sb::kuijk_blake_norm(1e10) == Approx(sb::kuijk_blake_norm(1e8)).epsilon(coef_limit_rel_tol));
  CHECK(sb::kuijk_blake_norm(1e10) > sb::kuijk_blake_norm(1e8));
  // n = +inf behaves like n = 1e10 (clamp_specularity)
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(sb::kuijk_blake_norm(inf) == sb::kuijk_blake_norm(1e10));
  CHECK(sb::kuijk_blake_lobe(0.999, inf) == sb::kuijk_blake_lobe(0.999, 1e10));
}

TEST_CASE("kuijk_blake: the closed-form normalizations match the mpmath references to 1e-14", "[known_values][kuijk_blake]") {
  int count = 0;
  double worst = 0;
  for (const auto& r : schlickbrdf_ref::coef_refs) {
    const bool reflect = std::strcmp(r.model, "kuijk_blake") == 0;
    const bool half = std::strcmp(r.model, "kuijk_blake_half") == 0;
    if (!reflect && !half) continue;
    const double c = reflect ? sb::kuijk_blake_norm(r.n) : sb::kuijk_blake_half_norm(r.n);
    const double rel = double(std::fabs((long double)c - r.coef) / r.coef);
    INFO(r.model << " n = " << r.n << ": " << c << " vs " << double(r.coef) << " (" << rel << " relative)");
    CHECK(rel <= double_norm_rel_tol);
    worst = std::max(worst, rel);
    ++count;
  }
  CHECK(count == 60);
  WARN("kuijk_blake normalizations: max relative error " << worst << " against mpmath over " << count << " references");
}

TEST_CASE("kuijk_blake: each branch of the closed form agrees with a long-double quadrature of the lobe", "[known_values][kuijk_blake]") {
  // Branches: a >= pi/2 (n < 0.80), b >= pi/2 (n < 2.22), b < pi/2; the half model's at 2a, 2b.
  for (double n : test_ns) {
    CAPTURE(n);
    const auto k = sb::detail::kuijk_blake_ab((long double)n);
    const long double J = quadrature_J(k.a, k.b, n);
    CHECK(sb::kuijk_blake_energy(n) == Approx(double(sb::pi_v<long double> * J)).epsilon(double_norm_rel_tol));
    // the half model: E = 2 pi integral_0^{pi/4} lobe(beta) sin(4 beta) d beta
    const long double quarter_pi = 0.785398163397448309615660845819875721L;
    auto g = [&](long double x) { return sb::kuijk_blake_lobe(std::cos(x), (long double)n) * std::sin(4 * x); };
    std::vector<long double> pts = {0.0L};
    for (long double p : {k.a, k.b})
      if (p < quarter_pi) pts.push_back(p);
    pts.push_back(quarter_pi);
    long double Eh = 0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      Eh += sb::integrate(g, pts[i], pts[i + 1], nullptr, 0, 0.0L, 1e-18L, 1000).value;
    CHECK(sb::kuijk_blake_half_energy(n) == Approx(double(2 * sb::pi_v<long double> * Eh)).epsilon(double_norm_rel_tol));
  }
}

TEST_CASE("kuijk_blake: the series terms are the closed forms they replace", "[known_values][kuijk_blake]") {
  // Away from 0, where the closed forms do not cancel much, the sums equal them to 1e-14 absolute.
  for (double x : {0.3, 0.8, 1.2, 1.5}) {
    CAPTURE(x);
    const auto s = sb::detail::kuijk_blake_series(x);
    const double s2x = std::sin(2 * x), c2x = std::cos(2 * x), sx = std::sin(x);
    CHECK(s.s0 == Approx(sx * sx).margin(1e-14));
    CHECK(s.s1 == Approx(-x * c2x / 2 + s2x / 4).margin(1e-14));
    CHECK(s.s2 == Approx(-x * x * c2x / 2 + x * s2x / 2 - sx * sx / 2).margin(1e-14));
    CHECK(s.w == Approx((x * x - x * s2x + sx * sx) / 2).margin(1e-14));
    CHECK(s.uc == Approx((2 * x - s2x) / 4).margin(1e-14));
    CHECK(s.us == Approx((2 * x * x - 1 + c2x) / 4).margin(1e-14));
    CHECK(s.sin2 == Approx(s2x).margin(1e-14));
    CHECK(s.cos2 == Approx(c2x).margin(1e-14));
  }
}
