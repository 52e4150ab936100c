// Energy forms, the fitted albedo, the conserving normalization and the Kulla-Conty compensation
// (energy_form.hpp, albedo_fit.hpp, compensation.hpp): energy (the compensated furnace is white,
// the conserving normalization never gains), known values (the fit against the quadrature),
// reciprocity, sampling (chi-square, pdf integral, furnace, consistency) and bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <schlickbrdf/compensation.hpp>
#include <schlickbrdf/energy.hpp>
#include <schlickbrdf/sampling_efficiency.hpp>

#include "float_checks.hpp"
#include "sampling_checks.hpp"

namespace sb = schlickbrdf;

namespace {

// SCHLICKBRDF_STATISTICS_MODEL_STRIDE (sampling_checks.hpp' statistics_model) thins the
// statistical and sweeping cases below to every k-th model under the sanitizer preset.
using sbrdf_test::statistics_model;

// The bound on the compensated furnace albedo; its goal, 1e-4, is what the fit aims at
// (albedo_fit.hpp: 1.05e-4 measured by the tool), and the test prints the worst deviation.
constexpr double compensated_albedo_tol = 1e-3;
// A conserving material never reflects more than this.
constexpr double conserving_albedo_bound = 1 + 1e-9;
// The fit against fresh quadrature values, |E_fit - E| / max(1, E): the tool measured 1.05e-4 at
// 2000 random points per (model, form); 2e-4 leaves room for other points, and is 5x below the
// issue's 1e-3.
constexpr double fit_tol = 2e-4;
// E_avg of the fit against the quadrature of the exact E: the average of errors below fit_tol.
constexpr double average_tol = 2e-4;
// Accuracy of every quadrature here: far below the tolerances above.
constexpr double quadrature_rel_tol = 1e-10;
// Where the form conserves energy already (max albedo below 1 - 1e-4), the conserving
// coefficient is the exact one up to the fit's 1e-6 safety margin (and float rounding).
constexpr double conserving_equal_tol = 2e-6;

// Specularities between the fit's nodes (integers and refined midpoints of log10 n): offsets
// 0.37 and 0.87 put them inside cells, two per decade over [1e-6, 1e10].
std::vector<double> off_node_specularities() {
  std::vector<double> out;
  for (int k = -6; k < 10; ++k)
    for (double f : {0.37, 0.87}) out.push_back(std::pow(10.0, k + f));
  return out;
}

const double furnace_incidences_deg[] = {0, 10, 30, 50, 70, 80, 85, 89};

double rad(double deg) { return deg * sb::pi_v<double> / 180; }

const sb::energy_form all_forms[] = {sb::energy_form::plain, sb::energy_form::neumann};

std::string describe(sb::model m, sb::energy_form form, double n) {
  return std::string(sb::info(m).name) + " " + sb::energy_form_name(form) + " n = " + std::to_string(n);
}

// Total albedo of a material at theta_i in degrees (compensation.hpp's material_albedo: the base
// by quadrature, the compensation lobe's from the fit; the sampling furnace below checks it
// against the BRDF itself).
double material_albedo(const sb::energy_material<double>& mat, double theta_deg) {
  return sb::material_albedo(mat, rad(theta_deg), quadrature_rel_tol).value;
}

}  // namespace

TEST_CASE("energy: a compensated material on a conserving base reflects all the light at every incidence",
          "[energy][compensation]") {
  double worst = 0;
  std::string worst_case;
  for (const sb::model_info& mi : sb::model_table)
    for (sb::energy_form form : all_forms)
      for (double n : off_node_specularities()) {
        if (!statistics_model(mi.id)) continue;
        const auto mat = sb::make_energy_material(mi.id, n, sb::energy_options{form, true, true});
        for (double deg : furnace_incidences_deg) {
          const double albedo = material_albedo(mat, deg);
          INFO(describe(mi.id, form, n) << ", theta_i = " << deg << " deg: albedo " << albedo);
          CHECK(std::fabs(albedo - 1) <= compensated_albedo_tol);
          if (std::fabs(albedo - 1) > worst) {
            worst = std::fabs(albedo - 1);
            worst_case = describe(mi.id, form, n) + ", theta_i = " + std::to_string(deg);
          }
        }
      }
  WARN("compensated furnace: max |albedo - 1| = " << worst << " at " << worst_case);
}

TEST_CASE("energy: with the conserving normalization no albedo exceeds 1 at any incidence", "[energy][conserving]") {
  double highest = 0;
  for (const sb::model_info& mi : sb::model_table)
    for (sb::energy_form form : all_forms)
      for (double n : off_node_specularities()) {
        if (!statistics_model(mi.id)) continue;
        const double coef = sb::conserving_norm(mi.id, form, n);
        const auto peak = sb::max_albedo(mi.id, form, n, coef, quadrature_rel_tol);
        INFO(describe(mi.id, form, n) << ": max albedo " << peak.albedo << " at " << peak.theta_deg << " deg");
        CHECK(peak.albedo <= conserving_albedo_bound);
        highest = std::max(highest, peak.albedo);
        const double exact_peak = peak.albedo * sb::norm(mi.id, n) / coef;
        if (exact_peak < 1 - 1e-4) CHECK(std::fabs(coef / sb::norm(mi.id, n) - 1) <= conserving_equal_tol);
      }
  WARN("conserving normalization: highest albedo " << highest);
}

TEST_CASE("albedo fit: known values: the fitted albedo and its average agree with the quadrature",
          "[energy][albedo_fit][known_values]") {
  double worst = 0, worst_average = 0;
  std::uint64_t seed = 15;
  for (const sb::model_info& mi : sb::model_table)
    for (sb::energy_form form : all_forms) {
      sb::detail::splitmix64 rng{seed++};
      for (int k = 0; k < 150; ++k) {
        const double n = std::pow(10.0, -6 + 16 * rng.uniform()), deg = 89 * rng.uniform();
        const auto fit = sb::make_albedo_fit(mi.id, form, n);
        const double exact =
            sb::directional_albedo(mi.id, form, n, sb::norm(mi.id, n), rad(deg), quadrature_rel_tol).value;
        const double err = std::fabs(sb::fitted_albedo(fit, std::cos(rad(deg))) - exact) / std::max(1.0, exact);
        INFO(describe(mi.id, form, n) << ", theta_i = " << deg << " deg: exact " << exact << ", error " << err);
        CHECK(err <= fit_tol);
        worst = std::max(worst, err);
      }
      for (double n : {1e-5, 0.3, 7.0, 2e3, 5e8}) {
        auto e_mu = [&](double mu) {
          return 2 * mu * sb::directional_albedo(mi.id, form, n, sb::norm(mi.id, n), std::acos(mu), 1e-9).value;
        };
        const double exact = sb::integrate(e_mu, 0.0, 1.0, 0.0, 1e-8, 200).value;
        const double average = sb::fitted_average(sb::make_albedo_fit(mi.id, form, n));
        const double err = std::fabs(average - exact) / std::max(1.0, exact);
        INFO(describe(mi.id, form, n) << ": E_avg exact " << exact << ", error " << err);
        CHECK(err <= average_tol);
        worst_average = std::max(worst_average, err);
      }
    }
  WARN("albedo fit: worst error " << worst << " (E), " << worst_average << " (E_avg)");
}

// A material's column (the x stencil applied per y node) against the fit itself: the same
// weights summed in the other order, so they differ by rounding only: the sum of 16 products with
// weights of magnitude up to ~1.3 (measured: a few eps). 64 eps relative to max(1, E) leaves room
// for other compilers and catches any indexing slip (an off-by-one row or node is ~1e-3 away).
template <class T>
constexpr T column_rounding_tol = T(64) * std::numeric_limits<T>::epsilon();

TEMPLATE_TEST_CASE("albedo fit: known values: a material's albedo column equals the fit up to rounding",
                   "[albedo_fit][known_values]", float, double) {
  using T = TestType;
  T worst = 0;
  std::uint64_t seed = 31;
  for (const sb::model_info& mi : sb::model_table)
    for (sb::energy_form form : all_forms) {
      sb::detail::splitmix64 rng{seed++};
      for (int k = 0; k < 40; ++k) {
        const T n = T(std::pow(10.0, -6 + 16 * rng.uniform()));
        const auto fit = sb::make_albedo_fit(mi.id, form, n);
        const sb::albedo_column<T> column = sb::make_albedo_column(fit);
        REQUIRE(column.count <= sb::albedo_column_capacity);
        for (int j = 0; j <= 16; ++j) {
          const T mu = j < 16 ? T(rng.uniform()) : T(1);
          const T f = sb::fitted_albedo(fit, mu), c = sb::column_albedo(column, mu);
          const T err = std::fabs(c - f) / std::max(T(1), f);
          INFO(describe(mi.id, form, double(n)) << ", mu = " << mu << ": fit " << f << ", column " << c);
          CHECK(err <= column_rounding_tol<T>);
          worst = std::max(worst, err);
        }
        // Hostile cosines read as the fit reads them: NaN and below 0 as grazing, above 1 as 1.
        for (T mu : {std::numeric_limits<T>::quiet_NaN(), T(-2), T(0), T(3), std::numeric_limits<T>::infinity()}) {
          const T c = sb::column_albedo(column, mu);
          INFO(describe(mi.id, form, double(n)) << ", mu = " << mu << ": column " << c);
          CHECK((sbrdf_test::is_finite(c) && c >= T(0)));
          CHECK(std::fabs(c - sb::fitted_albedo(fit, mu)) <= column_rounding_tol<T> * std::max(T(1), c));
        }
      }
    }
  WARN("albedo column: largest relative difference from the fit " << worst << " (" << sizeof(T) * 8 << "-bit)");
}

TEST_CASE("albedo fit: the Hermite stencil reproduces quadratics exactly on uneven nodes",
          "[albedo_fit][known_values]") {
  const double nodes[] = {0, 0.1, 0.35, 0.4, 0.8, 1.0};
  auto q = [](double t) { return 3 * t * t - 2 * t + 1; };
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0;
    const auto st = sb::detail::hermite_weights(nodes, 6, t);
    double sum = 0;
    for (int a = 0; a < 4; ++a)
      if (st.first + a >= 0 && st.first + a < 6) sum += st.w[a] * q(nodes[st.first + a]);
    INFO("t = " << t << ": " << sum << " vs " << q(t));
    CHECK(std::fabs(sum - q(t)) <= 1e-14);
  }
}

TEST_CASE("reciprocity: every form and the compensated materials are symmetric in L and V bit for bit",
          "[reciprocity][compensation]") {
  sb::detail::splitmix64 rng{77};
  for (const sb::model_info& mi : sb::model_table)
    for (sb::energy_form form : all_forms)
      for (bool compensated : {false, true}) {
        const auto mat = sb::make_energy_material(mi.id, 3.0, sb::energy_options{form, true, compensated});
        for (int k = 0; k < 500; ++k) {
          const double a = rng.uniform(), b = rng.uniform(), c = 2 * rng.uniform() - 1;
          INFO(describe(mi.id, form, 3.0) << (compensated ? " compensated" : "") << ": NoL " << a << ", NoV " << b
                                          << ", LoV " << c);
          CHECK(sb::brdf(mat, a, b, c) == sb::brdf(mat, b, a, c));
        }
      }
}

TEST_CASE("bad input: forms, fits and materials give finite values, 0 below the horizon", "[bad_input][compensation]") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double hostile[] = {0.0, -0.0, 1e-300, -1e-300, 1.0, -1.0, 1e300, -1e300, inf, -inf, nan};
  for (const sb::model_info& mi : sb::model_table)
    for (sb::energy_form form : all_forms) {
      for (double n : {0.0, -1.0, 1e-12, 1e20, inf, nan}) {
        const auto mat = sb::make_energy_material(mi.id, n, sb::energy_options{form, true, true});
        INFO(describe(mi.id, form, n));
        CHECK(sbrdf_test::is_finite(mat.coef));
        CHECK(sbrdf_test::is_finite(mat.compensation_scale));
      }
      const auto mat = sb::make_energy_material(mi.id, 10.0, sb::energy_options{form, true, true});
      for (double a : hostile)
        for (double b : hostile) {
          INFO(describe(mi.id, form, 10.0) << ": NoL " << a << ", NoV " << b);
          CHECK(sbrdf_test::is_finite(sb::fitted_albedo(mat.fit, a)));
          const double f = sb::brdf(mat, a, b, 0.5);
          const double g = sb::brdf(mi.id, form, a, b, 0.5, 10.0, mat.coef);
          if (!sbrdf_test::positive(a) || !sbrdf_test::positive(b)) {
            CHECK(f == 0);
            CHECK(g == 0);
          } else if (sbrdf_test::is_finite(a) && sbrdf_test::is_finite(b) && a <= 1 && b <= 1) {
            CHECK(sbrdf_test::is_finite(f));
            CHECK(sbrdf_test::is_finite(g));
          }
        }
    }
}

TEST_CASE("energy forms: plain is the model's BRDF bit for bit and neumann divides it by max(N.L, N.V)",
          "[energy][known_values]") {
  sb::detail::splitmix64 rng{5};
  for (const sb::model_info& mi : sb::model_table)
    for (int k = 0; k < 200; ++k) {
      const double a = rng.uniform(), b = rng.uniform(), c = 2 * rng.uniform() - 1, n = 0.5 + 100 * rng.uniform();
      const double plain = sb::brdf(mi.id, a, b, c, n, 1.0);
      INFO(sb::info(mi.id).name << ": NoL " << a << ", NoV " << b << ", LoV " << c << ", n " << n);
      CHECK(sb::brdf(mi.id, sb::energy_form::plain, a, b, c, n, 1.0) == plain);
      CHECK(sb::brdf(mi.id, sb::energy_form::neumann, a, b, c, n, 1.0) ==
            plain * (1 / std::max({a, b, sb::neumann_min_cosine<double>})));
    }
}

// ---- sampling ----

namespace {

constexpr double chi2_family_significance = 0.01;
constexpr double furnace_family_significance = 0.01;
// Samples per chi-square case and per furnace case (the furnace's standard errors are then 0.1% to
// 1% of the albedo, its bound about 4 of them).
constexpr std::size_t chi2_samples = 100000;
constexpr std::size_t furnace_samples = 50000;
// Cell integrals as in test_sampling.cpp but to 1e-7 relative: the expected counts of 1e5
// samples are then exact to 0.01, and the sum to ~1e-7, within the pdf integral's 1e-6.
constexpr double cell_rel_tol = 1e-7;
constexpr double cell_abs_tol = 1e-10;
constexpr int cell_max_intervals = 60;
constexpr double pdf_integral_tol = 1e-6;

const double sampling_specularities[] = {0.5, 100};
const double sampling_incidences_deg[] = {30, 80};

sb::energy_material<double> compensated_material(sb::model m, sb::energy_form form, double n) {
  return sb::make_energy_material(m, n, sb::energy_options{form, true, true});
}

// The furnace cases: every model at both n and incidences.
constexpr std::size_t sampling_case_count = std::size_t(sb::model_count) * 2 * 2;
// The chi-square cases, the slow ones (800 cell integrals each): every model at both n, with one
// (form, incidence) per n, plain at 45 degrees for n = 0.5 and neumann at 80 for n = 100. The form
// and the incidence change only the mixture weight E(N.V) (0.3 to 0.9 in these cases), so one
// pair per n tests the mixture as well as all four would, at a quarter of the cost.
constexpr std::size_t chi2_case_count = std::size_t(sb::model_count) * 2;
const sb::energy_form chi2_forms[] = {sb::energy_form::plain, sb::energy_form::neumann};
const double chi2_incidences_deg[] = {45, 80};

}  // namespace

TEST_CASE("sampling: compensated samples follow the mixture pdf (chi-square) and the pdf integrates to 1",
          "[sampling][compensation]") {
  const double case_level = 1 - std::pow(1 - chi2_family_significance, 1.0 / chi2_case_count);
  double min_p = 1, worst_integral = 0;
  std::uint64_t seed = 900;
  for (const sb::model_info& mi : sb::model_table)
    for (std::size_t ni = 0; ni < std::size(sampling_specularities); ++ni) {
      if (!statistics_model(mi.id)) continue;
      const double n = sampling_specularities[ni], ti = chi2_incidences_deg[ni];
      const sb::energy_form form = chi2_forms[ni];
      const auto mat = compensated_material(mi.id, form, n);
      const sbrdf_test::geometry g(rad(ti));
      auto density = [&](const glm::dvec3& L) { return sb::pdf(mat, g.N, g.V, L); };
      int unconverged = 0;
      std::vector<double> expected =
          sbrdf_test::cell_integrals(density, g, n, cell_abs_tol, cell_rel_tol, cell_max_intervals, unconverged);
      double total = 0;
      for (double e : expected) total += e;
      if (mi.param == sb::parametrization::half) {
        bool converged = true;
        total = sbrdf_test::half_pdf_integral(density, g, n, cell_abs_tol, cell_rel_tol, cell_max_intervals,
                                              converged);
      }
      for (double& e : expected) e *= chi2_samples;
      const std::vector<double> edges = sbrdf_test::z_edges(n);
      std::vector<double> observed(expected.size(), 0);
      sb::detail::splitmix64 rng{seed++};
      for (std::size_t k = 0; k < chi2_samples; ++k) {
        const double xi1 = rng.uniform(), xi2 = rng.uniform();
        observed[std::size_t(g.cell(sb::sample(mat, g.N, g.V, xi1, xi2).L, edges))] += 1;
      }
      const sbrdf_test::chi2_outcome o = sbrdf_test::chi_square(expected, observed);
      INFO(describe(mi.id, form, n) << ", theta_i = " << ti << " deg: chi2 = " << o.chi2 << ", dof = " << o.dof
                                    << ", p = " << o.p_value << " (case level " << case_level
                                    << "), pdf integral - 1 = " << total - 1);
      CHECK(!o.impossible);
      CHECK(o.p_value >= case_level);
      CHECK(std::fabs(total - 1) <= pdf_integral_tol);
      min_p = std::min(min_p, o.p_value);
      worst_integral = std::max(worst_integral, std::fabs(total - 1));
    }
  WARN("compensated sampling: smallest p-value " << min_p << ", worst |pdf integral - 1| " << worst_integral);
}

TEST_CASE("sampling: the white furnace of every new sampler agrees with the material's albedo",
          "[sampling][compensation]") {
  // neumann alone, plain + compensation, neumann + compensation: 3 samplers per model, n and incidence.
  const double sigmas = sbrdf_test::furnace_sigmas(int(3 * sampling_case_count), furnace_family_significance);
  double worst = 0;
  std::uint64_t seed = 4000;
  for (const sb::model_info& mi : sb::model_table)
    for (double n : sampling_specularities)
      for (double ti : sampling_incidences_deg)
        for (int variant = 0; variant < 3; ++variant) {
          if (!statistics_model(mi.id)) continue;
          const sb::energy_form form = variant == 1 ? sb::energy_form::plain : sb::energy_form::neumann;
          const bool compensated = variant != 0;
          const auto mat = sb::make_energy_material(mi.id, n, sb::energy_options{form, compensated, compensated});
          const sbrdf_test::geometry g(rad(ti));
          sb::detail::splitmix64 rng{seed++};
          double mean = 0, m2 = 0;
          for (std::size_t k = 0; k < furnace_samples; ++k) {
            const double xi1 = rng.uniform(), xi2 = rng.uniform();
            const double w = sb::sample(mat, g.N, g.V, xi1, xi2).weight;
            const double d = w - mean;
            mean += d / double(k + 1);
            m2 += d * (w - mean);
          }
          const double se = std::sqrt(m2 / double(furnace_samples - 1) / double(furnace_samples));
          const double expected = material_albedo(mat, ti);
          INFO(describe(mi.id, form, n) << (compensated ? " compensated" : "") << ", theta_i = " << ti << " deg: MC "
                                        << mean << " +- " << se << ", expected " << expected);
          CHECK(std::fabs(mean - expected) <= sigmas * se + 1e-9);
          worst = std::max(worst, std::fabs(mean - expected) / se);
        }
  WARN("new samplers' furnace: largest deviation " << worst << " standard errors (bound " << sigmas << ")");
}

TEST_CASE("sampling: sample() of a material agrees with pdf() and brdf() at the drawn direction",
          "[sampling][compensation]") {
  std::uint64_t seed = 7000;
  for (const sb::model_info& mi : sb::model_table)
    for (sb::energy_form form : all_forms)
      for (bool compensated : {false, true}) {
        const auto mat = sb::make_energy_material(mi.id, 20.0, sb::energy_options{form, compensated, compensated});
        const sbrdf_test::geometry g(rad(50));
        sb::detail::splitmix64 rng{seed++};
        for (int k = 0; k < 2000; ++k) {
          const double xi1 = rng.uniform(), xi2 = rng.uniform();
          const auto s = sb::sample(mat, g.N, g.V, xi1, xi2);
          if (!s.valid) {
            CHECK(s.weight == 0);
            continue;
          }
          const double p = sb::pdf(mat, g.N, g.V, s.L);
          const double w = sb::brdf(mat, g.N, s.L, g.V) * glm::dot(g.N, s.L) / p;
          INFO(describe(mi.id, form, 20.0) << (compensated ? " compensated" : "") << ": xi " << xi1 << ", " << xi2
                                           << ": pdf " << s.pdf << " vs " << p << ", weight " << s.weight << " vs " << w);
          CHECK(std::fabs(s.pdf - p) <= 1e-9 * p);
          CHECK(std::fabs(s.weight - w) <= 1e-9 * w);
        }
      }
}
