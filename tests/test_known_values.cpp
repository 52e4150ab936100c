// Known values: lobes at special points, the paper's table, and every normalization and
// directional albedo against the independent mpmath references in reference_values.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include <schlickbrdf/schlickbrdf.hpp>

#include "cli.hpp"
#include "reference_values.hpp"

namespace sb = schlickbrdf;

namespace {

// The accuracy claim for the closed forms and series in double: 1e-14 relative against
// the 40-digit reference over n in [1e-3, 1e8] (measured: <= 1.3e-15).
constexpr double double_norm_rel_tol = 1e-14;
// Float instantiation of the same code: the closed forms' cancellation costs up to 15 float ulps
// (measured 9.1e-7 over [1e-3, 1e8]); 2e-6 is 17 ulps.
constexpr double float_norm_rel_tol = 2e-6;
// Directional albedo (CLI accuracy claim 1e-10), integrated at 1e-12 in long double here.
constexpr double albedo_rel_tol = 1e-10;
// Lobe values at points where they are exact in binary (u = 1, n = 1.25, ...): a few ulps.
constexpr double lobe_rel_tol = 4 * 2.2e-16;

sb::model model_of(const char* name) {
  auto m = sb::find_model(name);
  REQUIRE(m.has_value());
  return *m;
}

}  // namespace

TEST_CASE("known values: every lobe peaks at u = 1 with its stated value", "[known_values]") {
  for (double n : {1e-3, 0.5, 1.25, 10.0, 1e8}) {
    CAPTURE(n);
    // Modified Schlick: 2/c^3 = 1.024 for every n.
    CHECK(sb::modified_schlick_lobe(1.0, n) == Approx(1.024).epsilon(lobe_rel_tol));
    CHECK(sb::schlick_lobe(1.0, n) == 1.0);
    CHECK(sb::cosine_power_lobe(1.0, n) == 1.0);
    CHECK(sb::gaussian_lobe(1.0, n) == 1.0);
    CHECK(sb::modified_schlick_lobe(1.0f, float(n)) == Approx(1.024f).epsilon(4 * 1.2e-7));
  }
}

TEST_CASE("known values: lobes at interior points", "[known_values]") {
  // modified Schlick at u = 0.5, n = 2: 2*0.5 / (1.25 (1 + 0.625)^2) = 1 / (1.25 * 2.640625).
  CHECK(sb::modified_schlick_lobe(0.5, 2.0) == Approx(1.0 / (1.25 * 2.640625)).epsilon(lobe_rel_tol));
  // n = c: the lobe is 2u / c^3 (the denominator is c for every u).
  CHECK(sb::modified_schlick_lobe(0.3, 1.25) == Approx(0.6 / 1.953125).epsilon(lobe_rel_tol));
  // Schlick at n = 1 is the identity; at u = 0.5, n = 3: 0.5 / 2.
  CHECK(sb::schlick_lobe(0.37, 1.0) == Approx(0.37).epsilon(lobe_rel_tol));
  CHECK(sb::schlick_lobe(0.5, 3.0) == Approx(0.25).epsilon(lobe_rel_tol));
  CHECK(sb::cosine_power_lobe(0.5, 3.0) == Approx(0.125).epsilon(lobe_rel_tol));
  // Gaussian at u = cos(0.1), n = 50: exp(-0.5).
  CHECK(sb::gaussian_lobe(std::cos(0.1), 50.0) == Approx(std::exp(-0.5)).epsilon(1e-14));
  // Float Gaussian uses acos_poly (2.2e-8 absolute): against the double lobe at the same float
  // input, the relative error is at most 2 n a 2.2e-8 = 2.2e-7 plus float rounding of exp.
  const float uf = float(std::cos(0.1));
  CHECK(sb::gaussian_lobe(uf, 50.0f) == Approx(sb::gaussian_lobe(double(uf), 50.0)).epsilon(5e-7));
  // The stable form n (1-u) + c u keeps the lobe accurate at n = 1e8 next to u = 1.
  const double u = 1 - 1e-9, n = 1e8;
  const long double d = (long double)n * (1 - (long double)u) + 1.25L * u;
  CHECK(sb::modified_schlick_lobe(u, n) == Approx(double(2 * (long double)u / (1.25L * d * d))).epsilon(1e-15));
}

TEST_CASE("known values: acos_poly is within its Abramowitz-Stegun bound", "[known_values]") {
  // A&S 4.4.46 quotes |error| <= 2e-8 on [0, 1] (by symmetry on [-1, 0]); with the published
  // 10-digit coefficients we measure 2.18e-8 (at x = 0, a0 vs pi/2), so the bound is 2.2e-8.
  constexpr double as_bound = 2.2e-8;
  for (int i = -1000; i <= 1000; ++i) {
    double x = i / 1000.0;
    CAPTURE(x);
    CHECK(std::fabs(sb::acos_poly(x) - std::acos(x)) <= as_bound);
  }
}

TEST_CASE("known values: the paper's coefficient table", "[known_values]") {
  for (const auto& row : schlickbrdf_ref::paper_refs) {
    CAPTURE(row.n, row.coef_paper_table);
    double exact = sb::modified_schlick_norm(row.n);
    CHECK(std::round(exact * 1000) / 1000 == Approx(row.coef_paper_table).margin(1e-12));
  }
  // The fit's closed expression at a few points (hand-evaluated).
  CHECK(sb::modified_schlick_norm_paper(2.0) == Approx(0.25 - 45.76 / 48.578 + 1.317).epsilon(1e-15));
}

TEMPLATE_TEST_CASE("known values: normalizations match the mpmath references", "[known_values]", double, float) {
  using T = TestType;
  const double tol = std::is_same<T, double>::value ? double_norm_rel_tol : float_norm_rel_tol;
  for (const auto& ref : schlickbrdf_ref::coef_refs) {
    sb::model m = model_of(ref.model);
    // Float inputs: evaluate at the float nearest n and compare with the double at that float.
    T n = static_cast<T>(ref.n);
    double expected = static_cast<double>(ref.coef);
    if (std::is_same<T, float>::value) {
      if (static_cast<double>(n) != ref.n) expected = sb::norm<double>(m, static_cast<double>(n));
    }
    double got = static_cast<double>(sb::norm<T>(m, n));
    CAPTURE(ref.model, ref.n, got, expected);
    CHECK(std::fabs(got / expected - 1) <= tol);
  }
}

TEST_CASE("known values: every model of the table has its mpmath references", "[known_values]") {
  // A row added to model_list.inc without `python3 tools/make_references.py > tests/reference_values.hpp`
  // would otherwise pass every reference test untested.
  constexpr int coef_refs_per_model = 30;     // tools/make_references.py COEF_N
  constexpr int albedo_refs_per_model = 15;   // ALBEDO_N x ALBEDO_THETA
  for (const sb::model_info& mi : sb::model_table) {
    int coefs = 0, albedos = 0;
    for (const auto& ref : schlickbrdf_ref::coef_refs) coefs += std::string(ref.model) == mi.name;
    for (const auto& ref : schlickbrdf_ref::albedo_refs) albedos += std::string(ref.model) == mi.name;
    CAPTURE(mi.name, coefs, albedos);
    CHECK(coefs == coef_refs_per_model);
    CHECK(albedos == albedo_refs_per_model);
  }
}

TEST_CASE("known values: the removable singularities are continuous", "[known_values]") {
  // Series and closed form meet at |z| = 1/2; across n = c (modified Schlick) and n = 1 (Schlick)
  // the value must vary smoothly: compare neighbours 1e-9 apart, which differ by ~1e-9 relative.
  for (sb::model m : {sb::model::modified_schlick, sb::model::modified_schlick_half, sb::model::schlick,
                      sb::model::schlick_half}) {
    for (double center : {1.0, 1.25}) {
      double a = sb::norm(m, center - 1e-9), b = sb::norm(m, center), c = sb::norm(m, center + 1e-9);
      CAPTURE(sb::info(m).name, center, a, b, c);
      CHECK(std::fabs(a / b - 1) < 1e-8);
      CHECK(std::fabs(c / b - 1) < 1e-8);
      CHECK(((a <= b && b <= c) || (a >= b && b >= c)));
    }
  }
  // Int(1.25) = 1.024 / 3 exactly in the limit; Int_s(1) = 1/3.
  CHECK(sb::modified_schlick_moment(1.25) == Approx(1.024 / 3).epsilon(double_norm_rel_tol));
  CHECK(sb::schlick_moment(1.0) == Approx(1.0 / 3).epsilon(double_norm_rel_tol));
}

TEST_CASE("known values: large-n asymptotes", "[known_values]") {
  // docs/normalization.md, section 6: coef ~ (n - 3.75 + 2.5 ln(0.8 n)) / (2.56 pi) for the modified Schlick lobe; the
  // next term is O(ln(n)/n), so at n = 1e8 the relative gap is below 1e-6.
  const double n = 1e8;
  double asym = (n - 3.75 + 2.5 * std::log(0.8 * n)) / (2.56 * sb::pi_v<double>);
  CHECK(sb::modified_schlick_norm(n) == Approx(asym).epsilon(1e-6));
  // Gaussian: (n + 2/3 + 8/(45 n)) / pi.
  CHECK(sb::gaussian_norm(1e4) == Approx((1e4 + 2.0 / 3 + 8 / 45e4) / sb::pi_v<double>).epsilon(1e-12));
}

TEST_CASE("known values: directional albedo matches the mpmath 2-D references", "[known_values][energy]") {
  int checked = 0;
  for (const auto& ref : schlickbrdf_ref::albedo_refs) {
    sb::model m = model_of(ref.model);
    long double coef = sb::norm<long double>(m, ref.n);
    auto r = sb::directional_albedo<long double>(m, ref.n, coef, ref.theta_deg * sb::pi_v<long double> / 180, 1e-12L);
    double expected = static_cast<double>(ref.albedo);
    double got = static_cast<double>(r.value);
    CAPTURE(ref.model, ref.n, ref.theta_deg, got, expected, static_cast<double>(ref.error_bound));
    REQUIRE(r.converged);
    CHECK(std::fabs(got - expected) <= albedo_rel_tol * expected + static_cast<double>(ref.error_bound));
    // The integrator's error estimate bounds the true error.
    CHECK(std::fabs(got - expected) <= static_cast<double>(r.error) + static_cast<double>(ref.error_bound) + 1e-15);
    ++checked;
  }
  CHECK(checked > 0);
}

TEST_CASE("known values: the CLI prints coef to 1e-14 of the reference", "[known_values][cli]") {
  // The acceptance points: n = 1e-3, 1, 1.25, 2, 1e3, 1e8 for modified_schlick.
  for (const auto& ref : schlickbrdf_ref::coef_refs) {
    if (std::string(ref.model) != "modified_schlick") continue;
    if (!(ref.n == 1e-3 || ref.n == 1 || ref.n == 1.25 || ref.n == 2 || ref.n == 1e3 || ref.n == 1e8)) continue;
    char n_text[64];
    std::snprintf(n_text, sizeof n_text, "%.17g", ref.n);
    std::ostringstream out, err;
    int rc = schlickbrdf_cli::run({"schlickbrdf", "coef", "--model", "modified_schlick", "--n", n_text}, out, err);
    CAPTURE(ref.n, out.str(), err.str());
    REQUIRE(rc == 0);
    double printed = std::strtod(out.str().c_str(), nullptr);
    CHECK(std::fabs(printed / static_cast<double>(ref.coef) - 1) <= double_norm_rel_tol);
  }
}
