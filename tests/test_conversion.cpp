// Parameter conversions (conversion.hpp): round trips, monotonicity, the criterion's minimum
// checked by an independent integral, the usual rules approximately recovered, and the CLI's
// `convert` printing the library's value.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <schlickbrdf/schlickbrdf.hpp>
#include <schlickbrdf/conversion.hpp>

#include "cli.hpp"

namespace sb = schlickbrdf;

namespace {

// The requirement: n -> reference -> n (and back) agree to 1e-9 relative in double. The
// roots are solved to 1000 eps in ln(parameter), so a failure here means the two directions do not
// solve the same relation.
constexpr double round_trip_rel_tol = 1e-9;
// The tested range of the conversions (conversion.hpp).
constexpr double range_lo = 1, range_hi = 1e4;
// Seeded log-uniform specularities per model for the round trips, plus the range ends.
constexpr unsigned round_trip_seed = 20261217u;
constexpr int round_trips_per_model = 3;

std::vector<double> round_trip_specularities(sb::model m) {
  std::mt19937_64 rng(round_trip_seed + static_cast<unsigned>(m));
  std::uniform_real_distribution<double> decade(std::log10(range_lo), std::log10(range_hi));
  std::vector<double> v = {range_lo, range_hi};
  for (int i = 0; i < round_trips_per_model; ++i) v.push_back(std::pow(10.0, decade(rng)));
  return v;
}

// J(r, n) of the criterion, computed here on its own: 2 pi integral_0^1 (f_model - f_phong)^2 mu dmu
// by the adaptive quadrature (1e-9 relative: the lobes carry ~n eps of rounding near the peak, and
// a 1% step changes J by ~1e-4 of itself) with
// the highlight scales as breakpoints, in t = 1 - mu.
double phong_misfit(sb::model m, double r, double n) {
  const double cm = sb::norm(m, n), cp = sb::phong_norm(r);
  auto f = [&](double t) {
    const double mu = 1 - t;
    const double d = sb::brdf(m, 1.0, mu, mu, n, cm) - sb::brdf(sb::model::phong, 1.0, mu, mu, r, cp);
    return d * d * mu;
  };
  double pts[24];
  int np = 0;
  for (double s = 1 / std::max(n, r) / 16; s < 1 && np < 24; s *= 4) pts[np++] = s;
  auto res = sb::integrate(f, 0.0, 1.0, pts, np, 0.0, 1e-9, 1000);
  CAPTURE(sb::info(m).name, r, n, res.error, res.value);
  CHECK(res.converged);
  return 2 * sb::pi_v<double> * res.value;
}

}  // namespace

TEST_CASE("conversion: round trips through Phong and GGX agree to 1e-9 relative in double", "[conversion]") {
  for (const sb::model_info& mi : sb::model_table)
    for (double n : round_trip_specularities(mi.id)) {
      CAPTURE(mi.name, n);
      const auto r = sb::phong_exponent_equivalent(mi.id, n);
      const auto back = sb::specularity_from_phong_exponent(mi.id, r.value);
      REQUIRE(r.converged);
      REQUIRE(back.converged);
      CHECK(std::fabs(back.value / n - 1) <= round_trip_rel_tol);
      const auto a = sb::ggx_alpha_equivalent(mi.id, n);
      const auto a_back = sb::specularity_from_ggx_alpha(mi.id, a.value);
      REQUIRE(a.converged);
      REQUIRE(a_back.converged);
      CHECK(std::fabs(a_back.value / n - 1) <= round_trip_rel_tol);
    }
}

TEST_CASE("conversion: model to model through the Phong exponent round-trips", "[conversion]") {
  const sb::conversion_family from{false, sb::model::modified_schlick};
  for (const sb::model_info& mi : sb::model_table) {
    const sb::conversion_family to{false, mi.id};
    const auto there = sb::convert_parameter(from, 50.0, to);
    const auto back = sb::convert_parameter(to, there.value, from);
    CAPTURE(mi.name, there.value, back.value);
    REQUIRE(there.converged);
    REQUIRE(back.converged);
    CHECK(std::fabs(back.value / 50.0 - 1) <= round_trip_rel_tol);
  }
}

TEST_CASE("conversion: the equivalents are monotone in n", "[conversion]") {
  // Two points per decade over the tested range: Phong exponents rise with n, alphas fall.
  for (const sb::model_info& mi : sb::model_table) {
    double last_r = 0, last_alpha = 2;
    for (double n = range_lo; n <= range_hi * 1.0001; n *= std::sqrt(10.0)) {
      const auto r = sb::phong_exponent_equivalent(mi.id, n);
      const auto a = sb::ggx_alpha_equivalent(mi.id, n);
      CAPTURE(mi.name, n, r.value, a.value);
      REQUIRE(r.converged);
      REQUIRE(a.converged);
      CHECK(r.value > last_r);
      CHECK(a.value < last_alpha);
      last_r = r.value;
      last_alpha = a.value;
    }
  }
}

TEST_CASE("conversion: the best specularity is the minimum of the least-squares misfit", "[conversion]") {
  // J computed independently (phong_misfit) is larger 1% to either side of the returned n; 1% is
  // far outside the central difference's 1e-10 shift of the stationarity, and J's curvature
  // makes a 1% step change J by far more than the integral's 1e-12 tolerance.
  constexpr double step = 0.01;
  for (const sb::model_info& mi : sb::model_table) {
    if (mi.id == sb::model::phong) continue;
    for (double r : {3.0, 80.0, 2000.0}) {
      const auto fit = sb::specularity_from_phong_exponent(mi.id, r);
      const double n = fit.value;
      CAPTURE(mi.name, r, n);
      if (!fit.converged) {
        // No n reaches r: the model's equivalents saturate below it (the three-quadratic lobe
        // tends to a fixed shape; kuijk_blake_half's largest Phong exponent is 58).
        CHECK(sb::phong_exponent_equivalent(mi.id, sb::specularity_max<double>).value < r);
        continue;
      }
      const double j = phong_misfit(mi.id, r, n);
      CAPTURE(j);
      CHECK(phong_misfit(mi.id, r, n * (1 + step)) > j);
      CHECK(phong_misfit(mi.id, r, n * (1 - step)) > j);
    }
  }
}

TEST_CASE("conversion: Phong to itself is the identity", "[conversion]") {
  for (double n : {1.0, 7.5, 1e3}) {
    CHECK(sb::phong_exponent_equivalent(sb::model::phong, n).value == n);
    CHECK(sb::specularity_from_phong_exponent(sb::model::phong, n).value == n);
  }
}

TEST_CASE("conversion: Blinn-Phong's 4n rule is recovered for large n", "[conversion]") {
  // cos^(4m)(theta/2) and cos^m(theta) agree to second order in theta, and the highlight's
  // angle falls like 1/sqrt(m), so 4 r / n - 1 falls like 1/n: measured -2.49e-3 at n = 1000 and
  // -2.50e-4 at n = 1e4 (-2.5 / n); the bound 5 / n holds that with a margin of 2 and fails if 4n
  // is not the limit.
  for (double n : {1000.0, 1e4}) {
    const double r = sb::phong_exponent_equivalent(sb::model::blinn_phong, n).value;
    CAPTURE(n, r);
    CHECK(std::fabs(4 * r / n - 1) < 5 / n);
  }
}

TEST_CASE("conversion: GGX alpha follows Walter's sqrt(2 / (e + 2)) of the half-vector exponent", "[conversion]") {
  // Walter et al.'s correspondence is for a Phong distribution of microfacet normals (N.H), i.e.
  // Blinn-Phong's exponent e, and matches the curvature of D at its peak, not the least squares of
  // the BRDFs: GGX's heavier tail makes the fit narrower, alpha / Walter's = 0.77 at e = 10 rising
  // to 0.90 at e = 1e4 (measured). Within [0.7, 1] it is the same trend; Phong's exponent n
  // (about e / 4) then gives about half of sqrt(2 / (n + 2)).
  for (double e : {10.0, 100.0, 1e4}) {
    const double ratio = sb::ggx_alpha_equivalent(sb::model::blinn_phong, e).value / std::sqrt(2 / (e + 2));
    CAPTURE(e, ratio);
    CHECK(ratio > 0.7);
    CHECK(ratio < 1.0);
  }
}

TEST_CASE("conversion: `schlickbrdf convert` prints the library's value with 17 digits", "[conversion][cli]") {
  std::ostringstream out, err;
  const int rc = schlickbrdf_cli::run({"schlickbrdf", "convert", "--from", "modified_schlick", "--param", "50", "--to", "ggx"},
                                      out, err);
  char expect[64];
  std::snprintf(expect, sizeof expect, "%.17g\n", sb::ggx_alpha_equivalent(sb::model::modified_schlick, 50.0).value);
  CHECK(rc == 0);
  CHECK(err.str().empty());
  CHECK(out.str() == expect);
}

TEST_CASE("conversion: every model has its four fits, each within its stated error", "[conversion][fast]") {
  // The stated error (max_rel_error, measured by tools/fit_conversions.py on 121 points of the range)
  // may be exceeded between those points by the error curve's rise: a 1.25x margin covers that.
  constexpr double between_points_margin = 1.25;
  constexpr int points_per_fit = 6;
  std::mt19937_64 rng(round_trip_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const sb::model_info& mi : sb::model_table)
    for (int k = 0; k < 4; ++k) {
      const auto kind = static_cast<sb::conversion_kind>(k);
      const sb::conversion_fit* fit = nullptr;
      for (const sb::conversion_fit& f : sb::conversion_fits)
        if (f.m == mi.id && f.kind == kind) fit = &f;
      CAPTURE(mi.name, k);
      REQUIRE(fit != nullptr);
      for (int i = 0; i < points_per_fit; ++i) {
        const double x = std::exp(fit->lo + (fit->hi - fit->lo) * unit(rng));
        double exact = 0;
        if (kind == sb::conversion_kind::phong_exponent) exact = sb::phong_exponent_equivalent(mi.id, x).value;
        if (kind == sb::conversion_kind::specularity_from_phong_exponent) exact = sb::specularity_from_phong_exponent(mi.id, x).value;
        if (kind == sb::conversion_kind::ggx_alpha) exact = sb::ggx_alpha_equivalent(mi.id, x).value;
        if (kind == sb::conversion_kind::specularity_from_ggx_alpha) exact = sb::specularity_from_ggx_alpha(mi.id, x).value;
        const double fast = sb::conversion_fast(mi.id, kind, x);
        CAPTURE(x, exact, fast, fit->max_rel_error);
        CHECK(std::fabs(fast / exact - 1) <= fit->max_rel_error * between_points_margin);
        CHECK(std::fabs(fast / exact - 1) <= sb::conversion_fit_bound);
      }
    }
}

TEST_CASE("conversion: the float fits are the double fits to float rounding", "[conversion][fast]") {
  // One log, eight multiply-adds on |t| <= 1 and one exp whose argument is at most ~25 in size:
  // the exp amplifies the argument's rounding, 25 * 2^-24 = 1.5e-6, so 4e-6 bounds the float form.
  constexpr double float_rel_tol = 4e-6;
  for (const sb::conversion_fit& f : sb::conversion_fits)
    for (double t : {0.0, 0.3, 0.77, 1.0}) {
      const double x = std::exp(f.lo + (f.hi - f.lo) * t);
      const double d = sb::conversion_fit_eval(f, x);
      const float g = sb::conversion_fit_eval(f, static_cast<float>(x));
      CAPTURE(sb::info(f.m).name, static_cast<int>(f.kind), x, d, g);
      CHECK(std::fabs(static_cast<double>(g) / d - 1) <= float_rel_tol);
    }
}
