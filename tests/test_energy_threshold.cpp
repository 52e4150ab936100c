// Energy thresholds (energy_threshold.hpp) and the maximum albedo over incidence (energy.hpp):
// the optimizer finds the global maximum, the threshold brackets the crossing for every model of
// the list, and the values measured independently (issue 12) are reproduced.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <schlickbrdf/schlickbrdf.hpp>

namespace sb = schlickbrdf;

namespace {

// Albedo integrals of these tests: 1e-12 relative, so two albedos near 1 differ by more than
// noise when they differ by more than albedo_noise.
constexpr double albedo_rel_tol = 1e-12;
constexpr double albedo_noise = 1e-11;
// The fine scan that checks the optimizer: 0.25-degree steps over [0, 90] (361 integrals).
constexpr double fine_scan_step_deg = 0.25;
// Relative step on each side of n* at which the gain must show / have vanished: 1e-3 is 10^4
// times the search's width, far outside its uncertainty, and close enough to n* that nothing
// else changes in between.
constexpr double bracket_step = 1e-3;
// The range every model is searched over here (the report's is wider): it holds every threshold
// the report finds, and keeps the search near 0.1 s per model.
constexpr double search_lo = 1e-2, search_hi = 1e2;
// The issue's values are stated to 3 or 4 digits: "about 0.0898", "near 0.564", "near 18.8 deg".
constexpr double issue_n_rel_tol = 1e-3;
constexpr double issue_theta_tol_deg = 0.1;
// "At or near normal incidence": the maximum of modified_schlick_half at its threshold.
constexpr double near_normal_deg = 1.0;

double max_on_fine_scan(sb::model m, double n, double coef) {
  double best = 0;
  for (double t = 0; t <= 90; t += fine_scan_step_deg)
    best = std::max(best, sb::detail::albedo_at_deg(m, n, coef, t, albedo_rel_tol).value);
  return best;
}

double max_albedo_at(sb::model m, double n) { return sb::max_albedo(m, n, sb::norm(m, n), albedo_rel_tol).albedo; }

sb::energy_threshold_result<double> threshold_of(sb::model m) {
  return sb::energy_threshold(m, sb::info(m).default_method, search_lo, search_hi);
}

// n* to 4 significant digits: the gain shows at n* (1 - 1e-4) and has gone at n* (1 + 1e-4).
void check_four_digits(sb::model m, double n_star) {
  constexpr double four_digits = 1e-4;
  const double below = max_albedo_at(m, n_star * (1 - four_digits)), above = max_albedo_at(m, n_star * (1 + four_digits));
  CAPTURE(sb::info(m).name, n_star, below, above);
  CHECK(below > 1 + albedo_noise);
  CHECK(above <= 1 + albedo_noise);
}

}  // namespace

TEST_CASE("threshold: the maximum over incidence is at least a 0.25-degree scan's maximum", "[energy][threshold]") {
  for (const sb::model_info& mi : sb::model_table) {
    for (double n : {0.02, 0.09, 0.3, 0.56, 3.0, 300.0}) {
      const double coef = sb::norm(mi.id, n);
      const auto r = sb::max_albedo(mi.id, n, coef, albedo_rel_tol);
      const double scan = max_on_fine_scan(mi.id, n, coef);
      CAPTURE(mi.name, n, r.albedo, r.theta_deg, scan);
      CHECK(r.converged);
      CHECK(r.albedo >= scan - albedo_noise);
      CHECK(r.theta_deg >= 0);
      CHECK(r.theta_deg <= 90);
    }
  }
}

TEST_CASE("threshold: the albedo at 90 degrees is the grazing limit", "[energy][threshold]") {
  // rho is continuous up to grazing: 90 degrees (cos = 0 exactly) continues the values just below.
  // rho has a square-root kink at 90 (the cone's edge), so 1e-6 degrees away it moves ~1e-4 at most.
  constexpr double limit_tol = 1e-4;
  for (const sb::model_info& mi : sb::model_table) {
    const double n = 0.3, coef = sb::norm(mi.id, n);
    const double at90 = sb::detail::albedo_at_deg(mi.id, n, coef, 90.0, albedo_rel_tol).value;
    const double below = sb::directional_albedo(mi.id, n, coef, sb::pi_v<double> / 2 * (1 - 1e-8), albedo_rel_tol).value;
    CAPTURE(mi.name, at90, below);
    CHECK(at90 > 0);
    CHECK(std::fabs(at90 - below) <= limit_tol);
  }
}

TEST_CASE("threshold: the gain ratio's limit at normal incidence matches the reflect closed form", "[energy][threshold]") {
  // For a reflect model the part of the lobe below the horizon at small theta is u < sin(theta),
  // so rho = cos(theta) + (pi/4) coef lobe(0+) theta^2 + O(theta^3) and
  // q(0) = -1 + (pi/2) coef lobe(0+), where lobe(0+) is the limit from above (lobe(0) itself is 0 by
  // the edge contract). The Gaussian has lobe(0+) = exp(-n pi^2 / 4) > 0. The extrapolation's
  // error is ~1e-7 (energy_threshold.hpp); 1e-6 leaves a factor 10. It needs q smooth at 0, so a
  // lobe smooth at u = 0: the rational lobes and the Gaussian, u^n (Phong) only for integer n
  // (else q ~ -1 + C theta^n); other lobes are not assumed to be. And n >= 0.5: below, the
  // rational lobes have a feature of width ~n at u = 0 (modified Schlick peaks at u = n / (c - n)),
  // finer than the 2-degree stencil (measured at n = 0.05: q0 off by 1.5e-2, still near -1).
  constexpr double limit_abs_tol = 1e-6;
  constexpr double u_above_zero = 1e-12;  // lobe(0+): the lobes' slopes at 0 are O(1)
  for (const sb::model_info& mi : sb::model_table) {
    if (mi.param != sb::parametrization::reflect) continue;
    for (double n : {0.5, 2.0, 7.0}) {
      const bool integer_n = !(n < std::floor(n)) && !(n > std::floor(n));
      const bool smooth_at_zero = mi.lobe == sb::lobe_kind::modified_schlick || mi.lobe == sb::lobe_kind::schlick ||
                                  mi.lobe == sb::lobe_kind::gaussian ||
                                  (mi.lobe == sb::lobe_kind::cosine_power && integer_n);
      if (!smooth_at_zero) continue;
      const double coef = sb::norm(mi.id, n);
      const double expected = -1 + sb::pi_v<double> / 2 * coef * sb::lobe(mi.lobe, u_above_zero, n);
      sb::detail::gain_probe<double> probe(mi.id, mi.default_method);
      const double q0 = probe.ratio_at_normal(n, coef);
      CAPTURE(mi.name, n, q0, expected);
      CHECK(std::fabs(q0 - expected) <= limit_abs_tol);
    }
  }
}

TEST_CASE("threshold: every model's threshold brackets the crossing of max albedo = 1", "[energy][threshold]") {
  for (const sb::model_info& mi : sb::model_table) {
    const auto t = threshold_of(mi.id);
    CAPTURE(mi.name, t.n, t.theta_deg, t.gains_below, t.crossings, static_cast<int>(t.outcome));
    CHECK(t.converged);
    CHECK(t.crossings <= 1);
    if (t.outcome != sb::threshold_outcome::found) {
      // No crossing: the ends of the range agree.
      const bool gains = t.outcome == sb::threshold_outcome::gains_everywhere;
      CHECK((max_albedo_at(mi.id, search_lo) > 1 + albedo_noise) == gains);
      CHECK((max_albedo_at(mi.id, search_hi) > 1 + albedo_noise) == gains);
      continue;
    }
    const double gaining = t.n * (t.gains_below ? 1 - bracket_step : 1 + bracket_step);
    const double not_gaining = t.n * (t.gains_below ? 1 + bracket_step : 1 - bracket_step);
    const double rho_gain = max_albedo_at(mi.id, gaining), rho_no = max_albedo_at(mi.id, not_gaining);
    CAPTURE(gaining, rho_gain, not_gaining, rho_no);
    CHECK(rho_gain > 1 + albedo_noise);
    CHECK(rho_no <= 1 + albedo_noise);
  }
}

TEST_CASE("threshold: modified_schlick gains below n = 0.0898, first at 18.8 degrees", "[energy][threshold]") {
  const auto t = threshold_of(sb::model::modified_schlick);
  CAPTURE(t.n, t.theta_deg);
  REQUIRE(t.outcome == sb::threshold_outcome::found);
  CHECK(t.gains_below);
  CHECK(std::fabs(t.n / 0.0898 - 1) <= issue_n_rel_tol);
  CHECK(std::fabs(t.theta_deg - 18.8) <= issue_theta_tol_deg);
  check_four_digits(sb::model::modified_schlick, t.n);
  // The issue's spot value: 1.0158 at n = 0.07, 30 degrees (4 decimals).
  const double rho = sb::directional_albedo(sb::model::modified_schlick, 0.07, sb::modified_schlick_norm(0.07),
                                            30 * sb::pi_v<double> / 180, albedo_rel_tol).value;
  CHECK(std::fabs(rho - 1.0158) <= 5e-5);
}

TEST_CASE("threshold: modified_schlick_half gains below n = 0.564, from normal incidence", "[energy][threshold]") {
  const auto t = threshold_of(sb::model::modified_schlick_half);
  CAPTURE(t.n, t.theta_deg);
  REQUIRE(t.outcome == sb::threshold_outcome::found);
  CHECK(t.gains_below);
  CHECK(std::fabs(t.n / 0.564 - 1) <= issue_n_rel_tol);
  CHECK(t.theta_deg <= near_normal_deg);
  check_four_digits(sb::model::modified_schlick_half, t.n);
  // Its maximum is at grazing incidence (the limit, 90 degrees) only for n below 0.2875 (README),
  // then moves toward normal incidence.
  for (double n : {0.1, 0.287, 0.288}) {
    const auto r = sb::max_albedo(sb::model::modified_schlick_half, n, sb::modified_schlick_half_norm(n), albedo_rel_tol);
    CAPTURE(n, r.theta_deg, r.albedo);
    CHECK((r.theta_deg >= 90.0) == (n < 0.2875));
  }
}

TEST_CASE("threshold: a range without a crossing says which side it is on", "[energy][threshold]") {
  const auto above = sb::energy_threshold(sb::model::modified_schlick, sb::norm_method::exact, 1.0, 10.0);
  CHECK(above.outcome == sb::threshold_outcome::never_gains);
  CHECK(above.crossings == 0);
  const auto below = sb::energy_threshold(sb::model::modified_schlick, sb::norm_method::exact, 0.01, 0.05);
  CHECK(below.outcome == sb::threshold_outcome::gains_everywhere);
  CHECK(below.n == 0);
}
