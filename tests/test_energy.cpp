// Energy properties: closed forms against quadrature, the 1-D albedo reduction against a
// brute-force 2-D integral, albedo geometry facts, and the energy violations the report lists.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include <schlickbrdf/schlickbrdf.hpp>

namespace sb = schlickbrdf;

namespace {

// Closed form vs adaptive quadrature (long double, tolerance 1e-13) at normal incidence: both
// are accurate to ~1e-15, so 1e-13 only leaves room for the quadrature's own tolerance.
constexpr double closed_vs_quadrature_rel_tol = 1e-13;
// The 1-D reduction vs a nested 2-D Gauss-Kronrod integral at 1e-12 (outer and inner): 1e-10
// leaves two orders of margin over the nested integral's error.
constexpr double reduction_vs_2d_rel_tol = 1e-10;
// Albedo integrals asked for 1e-10 relative (the CLI's accuracy claim); comparisons between two
// such integrals allow twice that plus rounding.
constexpr double albedo_rel_tol = 1e-10;
constexpr double albedo_cmp_rel_tol = 3e-10;

const std::vector<double> specularities = {1e-3, 0.01, 0.1, 0.5, 1, 1.25, 2, 5, 10, 30, 100, 1e3, 1e4, 1e5, 1e6};

double deg(double d) { return d * sb::pi_v<double> / 180; }

// Brute-force directional albedo: integral over V in (theta_v, phi_v) of f cos(theta_v) sin(theta_v),
// nested adaptive Gauss-Kronrod, phi in [0, pi] doubled by the mirror symmetry of the plane of
// incidence. Independent of the azimuthal reduction in energy.hpp. Breakpoints: the reflect
// lobe jumps to 0 where R.V = 0 (for small n its value there is far from 0), at
// cos(phi) = cot(theta_i) cot(theta_v); the outer integrand has kinks at theta_i (the peak) and
// pi/2 - theta_i (where that curve appears). Every inner integral must converge.
double brute_albedo(sb::model m, double n, double theta_i) {
  const glm::dvec3 N(0, 0, 1);
  const glm::dvec3 L(std::sin(theta_i), 0, std::cos(theta_i));
  bool ok = true;
  auto inner = [&](double theta_v) {
    auto g = [&](double phi) {
      glm::dvec3 V(std::sin(theta_v) * std::cos(phi), std::sin(theta_v) * std::sin(phi), std::cos(theta_v));
      return sb::brdf(m, N, L, V, n, 1.0) * std::cos(theta_v) * std::sin(theta_v);
    };
    double cphi = std::cos(theta_i) * std::cos(theta_v) / (std::sin(theta_i) * std::sin(theta_v));
    double pts[1] = {cphi > -1 && cphi < 1 ? std::acos(cphi) : 0.0};
    auto r = sb::integrate(g, 0.0, sb::pi_v<double>, pts, 1, 1e-15, 1e-12, 1000);
    ok = ok && r.converged;
    return r.value;
  };
  double pts[2] = {theta_i, sb::pi_v<double> / 2 - theta_i};
  auto r = sb::integrate(inner, 0.0, sb::pi_v<double> / 2, pts, 2, 1e-15, 1e-12, 1000);
  REQUIRE(ok);
  REQUIRE(r.converged);
  return 2 * r.value;
}

}  // namespace

TEST_CASE("energy: exact normalizations agree with adaptive quadrature at normal incidence", "[energy]") {
  for (const sb::model_info& mi : sb::model_table) {
    for (double n : specularities) {
      CAPTURE(mi.name, n);
      auto e = sb::numeric_energy<long double>(mi.id, n);
      REQUIRE(e.converged);
      long double coef = sb::norm<double>(mi.id, n);
      double err = static_cast<double>(coef * e.value - 1);
      CAPTURE(err, static_cast<double>(e.error));
      CHECK(std::fabs(err) <= closed_vs_quadrature_rel_tol);
    }
  }
}

TEST_CASE("energy: the 1-D albedo reduction matches a brute-force 2-D integral", "[energy]") {
  // Moderate n: the nested 2-D integral resolves these peaks; the 1-D reduction handles more.
  for (const sb::model_info& mi : sb::model_table) {
    // The three-quadratic lobe is only C^1 at its join and support end; brute_albedo has no
    // breakpoints on those curves and was 1.6e-9 off. Its 1-D albedo is checked against the
    // mpmath 2-D references (with the kinks as breakpoints) in test_known_values.cpp instead.
    if (mi.lobe == sb::lobe_kind::kuijk_blake) continue;
    for (double n : {0.05, 1.0, 10.0, 60.0}) {
      for (double t : {0.0, 25.0, 50.0, 75.0, 88.0}) {
        CAPTURE(mi.name, n, t);
        double coef = sb::norm(mi.id, n);
        auto r = sb::directional_albedo(mi.id, n, coef, deg(t), 1e-12);
        REQUIRE(r.converged);
        double b = coef * brute_albedo(mi.id, n, deg(t));
        CAPTURE(r.value, b);
        CHECK(std::fabs(r.value - b) <= reduction_vs_2d_rel_tol * b);
      }
    }
  }
}

TEST_CASE("energy: a reflect lobe fully above the horizon has albedo cos(theta_i) times its normal one",
          "[energy]") {
  // Phong n = 1e6 is negligible (cos^n < 1e-300) beyond 2 degrees from R, so for theta_i <= 80
  // the cone is far above the horizon and rho(theta_i) = cos(theta_i) rho(0) up to 1e-300.
  for (sb::model m : {sb::model::phong, sb::model::gaussian}) {
    const double n = 1e6;
    double coef = sb::norm(m, n);
    double rho0 = sb::directional_albedo(m, n, coef, 0.0, albedo_rel_tol).value;
    for (double t : {10.0, 40.0, 80.0}) {
      CAPTURE(sb::info(m).name, t);
      double rho = sb::directional_albedo(m, n, coef, deg(t), albedo_rel_tol).value;
      CHECK(std::fabs(rho - std::cos(deg(t)) * rho0) <= albedo_cmp_rel_tol * rho0);
    }
  }
}

TEST_CASE("energy: normalized albedo is 1 at normal incidence for every model and n", "[energy]") {
  for (const sb::model_info& mi : sb::model_table) {
    for (double n : {0.01, 1.0, 100.0, 1e4}) {
      CAPTURE(mi.name, n);
      auto r = sb::directional_albedo(mi.id, n, sb::norm(mi.id, n), 0.0, albedo_rel_tol);
      REQUIRE(r.converged);
      CHECK(std::fabs(r.value - 1) <= albedo_cmp_rel_tol);
      // The reported error bounds the true error (which is |r.value - 1| up to 1e-15), plus what the
      // estimate cannot see: the rounding of the nodes next to u = 1 (eps absolute), across which a
      // lobe changes by n eps relative. It shows where the estimate is at its rounding floor: Lyon's
      // lobe is a polynomial, which the Kronrod rule integrates exactly (1 + 7.6e-14 at n = 1e4
      // against an estimate of 1.1e-14; 2e-16 in long double).
      const double node_rounding = n * std::numeric_limits<double>::epsilon();
      CHECK(std::fabs(r.value - 1) <= r.error + 1e-14 + node_rounding);
    }
  }
}

TEST_CASE("energy: albedo is deterministic", "[energy]") {
  auto a = sb::directional_albedo(sb::model::blinn_phong, 37.0, 1.0, deg(63), albedo_rel_tol);
  auto b = sb::directional_albedo(sb::model::blinn_phong, 37.0, 1.0, deg(63), albedo_rel_tol);
  CHECK(a.value == b.value);
  CHECK(a.evaluations == b.evaluations);
}

TEST_CASE("energy: albedo in float tracks double", "[energy]") {
  // Float integrands carry ~1e-7 rounding; 1e-5 relative is what a float user can expect.
  constexpr double float_albedo_rel_tol = 1e-5;
  for (const sb::model_info& mi : sb::model_table) {
    CAPTURE(mi.name);
    float coef = sb::norm(mi.id, 20.0f);
    auto f = sb::directional_albedo<float>(mi.id, 20.0f, coef, float(deg(45)), 1e-6f);
    auto d = sb::directional_albedo<double>(mi.id, 20.0, sb::norm(mi.id, 20.0), deg(45), 1e-12);
    CHECK(std::fabs(f.value - d.value) <= float_albedo_rel_tol * d.value);
  }
}

TEST_CASE("energy: reflect models with n >= 1 conserve energy, their maximum is at normal incidence",
          "[energy]") {
  for (const sb::model_info& mi : sb::model_table) {
    if (mi.param != sb::parametrization::reflect) continue;
    const sb::model m = mi.id;
    for (double n : {1.0, 10.0, 1000.0}) {
      CAPTURE(sb::info(m).name, n);
      auto r = sb::max_albedo(m, n, sb::norm(m, n), albedo_rel_tol);
      CHECK(r.theta_deg == Approx(0.0).margin(1e-3));
      CHECK(r.albedo <= 1 + albedo_cmp_rel_tol);
    }
  }
}

TEST_CASE("energy: measured violations - modified Schlick at small n gains energy off normal incidence",
          "[energy]") {
  // For n < c/2 the lobe's maximum leaves u = 1 (it peaks at u = n/(c-n)), so normalizing at
  // normal incidence is not enough: measured 1.344 at 59.8 degrees for n = 0.01 (report section 5;
  // the thresholds themselves: test_energy_threshold.cpp).
  auto r = sb::max_albedo(sb::model::modified_schlick, 0.01, sb::modified_schlick_norm(0.01), albedo_rel_tol);
  CHECK(r.albedo > 1.3);
  CHECK(r.theta_deg > 50);
  CHECK(r.theta_deg < 70);
  // The half-vector variant gains energy at grazing incidence for small n (90 degrees: the limit).
  auto h = sb::max_albedo(sb::model::modified_schlick_half, 0.1, sb::modified_schlick_half_norm(0.1), albedo_rel_tol);
  CHECK(h.albedo > 1.5);
  CHECK(h.theta_deg > 85);
}

TEST_CASE("energy: the paper's fit and blinn8 do not conserve energy, exact forms do", "[energy]") {
  // Paper: 4.2e-2 at n = 2 (its maximum on [2, 1000]), 14.7% at n = 1, overshooting.
  double e2 = sb::energy_error(sb::model::modified_schlick, sb::norm_method::paper, 2.0);
  CHECK(e2 == Approx(4.234e-2).margin(5e-5));
  double e1 = sb::energy_error(sb::model::modified_schlick, sb::norm_method::paper, 1.0);
  CHECK(e1 == Approx(0.1472).margin(5e-4));
  // The fit's error on [2, 1000] never exceeds its value at n = 2.
  for (double n = 2; n <= 1000; n *= 1.05) {
    CAPTURE(n);
    CHECK(std::fabs(sb::energy_error(sb::model::modified_schlick, sb::norm_method::paper, n)) <= e2 + 1e-12);
  }
  // blinn8 is above the exact factor for every n > 0 (docs/normalization.md, section 3: +7.5% near n = 8.8).
  for (double n = 1e-3; n <= 1e6; n *= 1.5) {
    CAPTURE(n);
    CHECK(sb::blinn_phong_norm_blinn8(n) > sb::blinn_phong_norm(n));
  }
  CHECK(sb::energy_error(sb::model::blinn_phong, sb::norm_method::blinn8, 8.8) == Approx(0.075).margin(1e-3));
  for (const sb::model_info& mi : sb::model_table) {
    CAPTURE(mi.name);
    CHECK(std::fabs(sb::energy_error(mi.id, mi.default_method, 7.35)) <= closed_vs_quadrature_rel_tol);
  }
}
