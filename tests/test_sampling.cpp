// Sampling properties (sampling.hpp): chi-square goodness of fit of the sampled directions against
// pdf(), the pdf integrates to 1 over the sphere, sample() agrees with brdf() and pdf() at every
// sampled direction, the Monte Carlo white furnace agrees with the quadrature albedo, finite
// results for hostile input, and the batch forms. The hidden [.measure] cases print the variance
// numbers of docs/sampling.md.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include <schlickbrdf/energy.hpp>
#include <schlickbrdf/sampling.hpp>
#include <schlickbrdf/sampling_efficiency.hpp>

#include "sampling_checks.hpp"

namespace sb = schlickbrdf;

namespace {

using sbrdf_test::chi2_cos_cells;
using sbrdf_test::chi2_phi_cells;
using sbrdf_test::chi2_outcome;
using sbrdf_test::chi_square;
using sbrdf_test::furnace_sigmas;
using sbrdf_test::geometry;
using sbrdf_test::statistics_model;
using sbrdf_test::z_edges;

// Significance of the whole chi-square family (all models, n and incidences together), as in
// PBRT-v4's and Mitsuba 3's tests; each case is tested at the Sidak-corrected level. Under
// SCHLICKBRDF_STATISTICS_MODEL_STRIDE (statistics_model) fewer cases run at the same per-case
// level, which only makes the family stricter; the skipped models' seeds are stepped over so a
// case draws the same numbers in every stage.
constexpr double chi2_family_significance = 0.01;
// Samples per chi-square case: enough that the cells with the lobe's tail carry counts >= 5, small
// enough that the model_count x 5 n x 3 incidences cases (180) run in a few seconds.
constexpr std::size_t chi2_samples = 200000;

// Per-cell integrals of the pdf: 1e-8 relative (abs 1e-10 per cell, 8e-8 over the sphere)
// makes the expected counts exact far below the statistical noise of 2e5 samples. The half
// models' pdf has an integrable 1/|L + V| point singularity at L = -V, held at sqrt(eps) by
// half_pdf_vh_floor, where the nested rule cannot reach these tolerances; it stops after
// cell_max_intervals (the cells' sum is what the integral test checks).
constexpr double cell_rel_tol = 1e-8;
constexpr double cell_abs_tol = 1e-10;
constexpr int cell_max_intervals = 60;
// The pdf integrates to 1 over the sphere; the integrals above are accurate to ~1e-9, so 1e-6 (the
// issue's bound) is met with margin when the sampler's density is normalized.
constexpr double pdf_integral_tol = 1e-6;
// sample()'s pdf and weight against pdf() and brdf() N.L / pdf() at the drawn L, in double: the
// two differ only by rounding of the recomputed cosines, amplified by the lobe's sharpness
// (d ln lobe / d u ~ 2n at n = 1000), which stays below 1e-10; 1e-5 is the bound.
// Near L = -V (half models) pdf() is only as accurate as 1 + L.V (sampling.hpp): there the
// bound is widened by consistency_conditioning_eps / (1 + L.V).
constexpr double consistency_rel_tol = 1e-5;
constexpr double consistency_conditioning_eps = 8 * std::numeric_limits<double>::epsilon();
constexpr std::size_t consistency_samples = 5000;
// White furnace: the Monte Carlo mean of the weights against directional_albedo within
// furnace_sigmas() standard errors, plus the quadrature's own 1e-10. A fixed 3 sigma per case
// fails by chance in 1 - 0.9973^180 = 38% of runs over the 180 cases of 12 models; like the
// chi-square family, the whole furnace family is tested at this significance (Sidak-corrected per
// case: 4.0 sigma for 180 cases).
constexpr double furnace_family_significance = 0.01;
constexpr std::size_t furnace_samples = 200000;

const double specularities[] = {0.5, 2, 10, 100, 1000};
const double incidences_deg[] = {0, 45, 80};

double deg(double d) { return d * sb::pi_v<double> / 180; }

template <sb::model M>
std::vector<double> compute_cell_integrals(const geometry& g, double n, int& unconverged) {
  auto pdf = [&](const glm::dvec3& L) { return sb::pdf<M>(g.N, g.V, L, n); };
  return sbrdf_test::cell_integrals(pdf, g, n, cell_abs_tol, cell_rel_tol, cell_max_intervals, unconverged);
}

struct cell_table {
  std::vector<double> integrals;
  int unconverged = 0;
};

// The cell integrals of one case, computed once for the chi-square and the integral test.
template <sb::model M>
const cell_table& cell_integrals(double n, double theta_i_deg) {
  static std::map<std::pair<double, double>, cell_table> cache;
  auto it = cache.find({n, theta_i_deg});
  if (it != cache.end()) return it->second;
  cell_table t;
  t.integrals = compute_cell_integrals<M>(geometry(deg(theta_i_deg)), n, t.unconverged);
  return cache.emplace(std::make_pair(n, theta_i_deg), std::move(t)).first->second;
}

std::string write_histograms(const std::string& name, const std::vector<double>& expected,
                             const std::vector<double>& observed) {
  std::filesystem::path path = std::filesystem::absolute("sampling_chi2_" + name + ".txt");
  std::ofstream f(path);
  f << "# " << name << ": grid " << chi2_cos_cells << " (cos theta' around R, rows: see z_edges()) x " << chi2_phi_cells
    << " (phi', columns)\n# observed\n";
  for (int i = 0; i < chi2_cos_cells; ++i) {
    for (int j = 0; j < chi2_phi_cells; ++j) f << observed[i * chi2_phi_cells + j] << (j + 1 < chi2_phi_cells ? " " : "\n");
  }
  f << "# expected\n";
  for (int i = 0; i < chi2_cos_cells; ++i) {
    for (int j = 0; j < chi2_phi_cells; ++j) f << expected[i * chi2_phi_cells + j] << (j + 1 < chi2_phi_cells ? " " : "\n");
  }
  return path.string();
}

constexpr std::size_t chi2_case_count = std::size_t(sb::model_count) * (sizeof specularities / sizeof specularities[0]) *
                                        (sizeof incidences_deg / sizeof incidences_deg[0]);

// Weight f N.L / pdf recomputed from the library's brdf() and pdf() at L.
template <sb::model M>
double recomputed_weight(const geometry& g, const glm::dvec3& L, double n, double coef) {
  double NoL = glm::dot(g.N, L), NoV = glm::dot(g.N, g.V), LoV = glm::dot(L, g.V);
  double f = sb::model_traits<M>::brdf(NoL, NoV, LoV, n, coef);
  double p = sb::pdf<M>(g.N, g.V, L, n);
  return f * NoL / p;
}

}  // namespace

TEST_CASE("sampling: chi-square goodness of fit of the samples against pdf", "[sampling]") {
  const double case_significance = 1 - std::pow(1 - chi2_family_significance, 1.0 / chi2_case_count);
  double min_p = 1;
  std::string min_case;
  int cases = 0;
  std::uint64_t seed = 1;
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    if (!statistics_model(M)) {  // the sanitizer stage's stride; the other models keep their seeds
      seed += std::size(specularities) * std::size(incidences_deg);
      return;
    }
    for (double n : specularities) {
      for (double ti : incidences_deg) {
        const geometry g(deg(ti));
        const double coef = sb::model_traits<M>::norm(n);
        std::vector<double> expected = cell_integrals<M>(n, ti).integrals;
        for (double& e : expected) e *= chi2_samples;
        const std::vector<double> edges = z_edges(n);
        std::vector<double> observed(expected.size(), 0);
        sb::detail::splitmix64 rng{seed++};
        for (std::size_t k = 0; k < chi2_samples; ++k) {
          double xi1 = rng.uniform(), xi2 = rng.uniform();
          observed[g.cell(sb::sample<M>(g.N, g.V, n, coef, xi1, xi2).L, edges)] += 1;
        }
        chi2_outcome o = chi_square(expected, observed);
        ++cases;
        const std::string name = std::string(sb::info(M).name) + "_n" + std::to_string(n) + "_theta" + std::to_string(ti);
        if (o.p_value < min_p) {
          min_p = o.p_value;
          min_case = name;
        }
        INFO("model " << sb::info(M).name << ", n = " << n << ", theta_i = " << ti << " deg: chi2 = " << o.chi2
                      << ", dof = " << o.dof << ", p = " << o.p_value << " (case level " << case_significance << ")");
        bool ok = !o.impossible && o.p_value >= case_significance;
        if (!ok) INFO("histograms written to " << write_histograms(name, expected, observed));
        CHECK(ok);
      }
    }
  });
  WARN("chi-square: smallest p-value " << min_p << " (" << min_case << ") over " << cases
                                       << " cases, per-case level " << case_significance);
}

TEST_CASE("sampling: the chi-square test rejects samples from a different pdf and writes its histograms",
          "[sampling]") {
  // Samples at n = 10 against the expected counts of n = 12: a 20% error in n must be rejected far
  // below the per-case level, else the goodness-of-fit test above could not fail.
  std::vector<double> expected = cell_integrals<sb::model::modified_schlick>(12, 45).integrals;
  for (double& e : expected) e *= chi2_samples;
  const std::vector<double> edges = z_edges(12);
  const geometry g(deg(45));
  std::vector<double> observed(expected.size(), 0);
  sb::detail::splitmix64 rng{4242};
  for (std::size_t k = 0; k < chi2_samples; ++k) {
    double xi1 = rng.uniform(), xi2 = rng.uniform();
    observed[g.cell(sb::sample<sb::model::modified_schlick>(g.N, g.V, 10.0, 1.0, xi1, xi2).L, edges)] += 1;
  }
  chi2_outcome o = chi_square(expected, observed);
  INFO("chi2 = " << o.chi2 << ", dof = " << o.dof << ", p = " << o.p_value);
  CHECK(o.p_value < 1e-12);
  const std::string path = write_histograms("self_check_n10_vs_n12", expected, observed);
  INFO("histograms at " << path);
  std::ifstream f(path);
  std::string first;
  std::getline(f, first);
  CHECK(first.rfind("# self_check_n10_vs_n12", 0) == 0);
  f.close();
  std::filesystem::remove(path);
}

// Integral over the sphere of L of a half model's pdf, computed over the half-vector h that L
// mirrors V about: L = 2 (V.h) h - V maps the whole sphere of h twice onto the sphere of L
// (h and -h give the same L) with dL = 4 |V.h| dh, so the integral of pdf(L(h)) 4 |V.h| over the
// sphere of h, in polar coordinates about N, is twice the integral over L. This checks the
// Jacobian and the |N.h| reading of pdf() exactly as the sampler maps h, without the point
// L = -V where pdf() is singular (the whole great circle V.h = 0 maps onto it): on the cells of
// the L sphere the rule cannot resolve that point where the lobe's density is compact or kinked
// along the circle (kuijk_blake_half, n = 10 at 45 deg: 1.8e-4 of the sphere went unseen there
// while every cell reported convergence; a polar rule about -V found 1 - 8e-8).
template <sb::model M>
double half_pdf_integral(const geometry& g, double n, bool& converged) {
  auto pdf = [&](const glm::dvec3& L) { return sb::pdf<M>(g.N, g.V, L, n); };
  return sbrdf_test::half_pdf_integral(pdf, g, n, cell_abs_tol, cell_rel_tol, cell_max_intervals, converged);
}

TEST_CASE("sampling: the pdf integrates to 1 over the sphere", "[sampling]") {
  double worst = 0;
  std::string worst_case;
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    for (double n : specularities) {
      for (double ti : incidences_deg) {
        double total = 0;
        bool converged = true;
        if constexpr (sb::info(M).param == sb::parametrization::half) {
          total = half_pdf_integral<M>(geometry(deg(ti)), n, converged);
        } else {
          const cell_table& t = cell_integrals<M>(n, ti);
          for (double c : t.integrals) total += c;
          converged = t.unconverged == 0;
        }
        INFO("model " << sb::info(M).name << ", n = " << n << ", theta_i = " << ti << " deg: integral - 1 = "
                      << total - 1 << (converged ? "" : " (not converged)"));
        CHECK(std::fabs(total - 1) <= pdf_integral_tol);
        if (std::fabs(total - 1) > worst) {
          worst = std::fabs(total - 1);
          worst_case = std::string(sb::info(M).name) + " n = " + std::to_string(n) + " theta_i = " + std::to_string(ti);
        }
      }
    }
  });
  WARN("pdf integral: max |integral - 1| = " << worst << " at " << worst_case);
}

TEST_CASE("sampling: sample() pdf and weight agree with pdf() and brdf() at the drawn direction", "[sampling]") {
  double worst_pdf = 0, worst_weight = 0;
  std::uint64_t seed = 1000;
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    for (double n : specularities) {
      for (double ti : incidences_deg) {
        const geometry g(deg(ti));
        const double coef = sb::model_traits<M>::norm(n);
        sb::detail::splitmix64 rng{seed++};
        for (std::size_t k = 0; k < consistency_samples; ++k) {
          double xi1 = rng.uniform(), xi2 = rng.uniform();
          sb::sample_result<double> s = sb::sample<M>(g.N, g.V, n, coef, xi1, xi2);
          double p = sb::pdf<M>(g.N, g.V, s.L, n);
          double w = recomputed_weight<M>(g, s.L, n, coef);
          double ep = std::fabs(s.pdf - p) / p;
          const double LoV = glm::dot(s.L, g.V);
          const double cond = sb::info(M).param == sb::parametrization::half
                                  ? consistency_conditioning_eps / std::max(1 + LoV, 1e-300)
                                  : 0.0;
          if (cond < consistency_rel_tol) worst_pdf = std::max(worst_pdf, ep);
          const double ew = s.valid ? std::fabs(s.weight - w) / w : 0.0;
          if (s.valid) worst_weight = std::max(worst_weight, ew);
          // The checks below, evaluated without Catch2 first: its INFO formats the message on every
          // pass, which over these 900,000 samples took most of the test's time. A failing sample
          // gets the message and the REQUIRE that names what failed.
          // Invalid means no contribution, and brdf() agrees that there is none.
          if (std::isfinite(s.pdf) && std::isfinite(s.weight) && std::fabs(glm::length(s.L) - 1) < 1e-12 &&
              ep <= consistency_rel_tol + cond && (s.valid ? ew <= consistency_rel_tol : s.weight == 0 && w == 0))
            continue;
          INFO("model " << sb::info(M).name << ", n = " << n << ", theta_i = " << ti << " deg, xi = " << xi1 << ", "
                        << xi2 << ": pdf " << s.pdf << " vs " << p << ", weight " << s.weight << " vs " << w
                        << ", valid " << s.valid << ", N.L " << glm::dot(g.N, s.L));
          REQUIRE(std::isfinite(s.pdf));
          REQUIRE(std::isfinite(s.weight));
          REQUIRE(std::fabs(glm::length(s.L) - 1) < 1e-12);
          REQUIRE(ep <= consistency_rel_tol + cond);
          if (s.valid) {
            REQUIRE(ew <= consistency_rel_tol);
          } else {
            REQUIRE(s.weight == 0);
            REQUIRE(w == 0);
          }
        }
      }
    }
  });
  // Every sample passed the REQUIREs above; the worst errors, as assertions the run records.
  CHECK(worst_pdf <= consistency_rel_tol);
  CHECK(worst_weight <= consistency_rel_tol);
  WARN("consistency: max relative error pdf " << worst_pdf << ", weight " << worst_weight);
}

// Sampler inputs at the ends of [0, 1]: xi = 0 (a QMC sequence's first point) and the largest value
// below 1, with the smallest positive ones next to 0. Each sample is either valid, with its pdf and
// weight equal to pdf(N, V, L) and brdf() N.L / pdf() recomputed at the returned L, or invalid with
// weight 0 (sampling.hpp: u below sampling_min_cosine is invalid; before that rule xi1 = 0 gave
// Phong a "valid" u = DBL_MIN^(1/(n+1)) whose recomputed pdf was 0.1 to 1e94 off in double).
// Tolerance: ends_base_rel_tol, plus the rounding of the recomputed lobe cosine (about 2 eps,
// absolute) times the log-slope |d ln p / du| of the lobe's density, which is at most 2n / u for
// every lobe here (u^n: n / u; the rational lobes and the Gaussian: about 2n near the peak), i.e.
// 4 n eps / u, and 8 eps for the rest of the arithmetic; half models recompute u from 1 + L.V,
// which amplifies both by 1 / (1 + L.V) (as in the consistency test above). Measured: 1.24e-3 in
// float at n = 1e4 (Gaussian at 45 degrees), 3e-4 for Phong n = 20 at xi1 = 0 (u = 2^-6, float),
// below 1e-11 in double.
constexpr double ends_base_rel_tol = 1e-5;
const double ends_specularities[] = {0.5, 1, 1.25, 2, 20, 100, 1000, 10000};

template <class T>
double ends_rel_tol(double n, double u, double LoV, bool half) {
  const double eps = std::numeric_limits<T>::epsilon();
  const double amplification = half ? 1 / std::max(1 + LoV, 1e-300) : 1.0;
  return ends_base_rel_tol + (4 * n / u + 8) * eps * amplification;
}

TEMPLATE_TEST_CASE("sampling: xi at the ends of [0, 1] gives a consistent sample or an invalid one of weight 0",
                   "[sampling][edges]", float, double) {
  using T = TestType;
  using vec = glm::vec<3, T>;
  const T one_below = std::nextafter(T(1), T(0));
  const T xis1[] = {T(0), std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::min(), one_below};
  const T xis2[] = {T(0), T(0.5), one_below};
  int valid_count = 0, checked = 0;
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    constexpr bool half = sb::info(M).param == sb::parametrization::half;
    for (double n : ends_specularities) {
      for (double ti : incidences_deg) {
        const T t = T(deg(ti));
        const vec N(T(0), T(0), T(1)), V(std::sin(t), T(0), std::cos(t));
        const T coef = sb::model_traits<M>::norm(T(n));
        for (T xi1 : xis1) {
          for (T xi2 : xis2) {
            const sb::sample_result<T> s = sb::sample<M>(N, V, T(n), coef, xi1, xi2);
            ++checked;
            INFO("model " << sb::info(M).name << ", n = " << n << ", theta_i = " << ti << " deg, xi = " << xi1 << ", "
                          << xi2 << ": valid " << s.valid << ", pdf " << s.pdf << ", weight " << s.weight
                          << ", u " << sb::sample_lobe<M>(xi1, T(n)).cos_theta);
            REQUIRE(std::isfinite(s.pdf));
            REQUIRE(std::isfinite(s.weight));
            if (!s.valid) {
              REQUIRE(s.weight == T(0));
              continue;
            }
            ++valid_count;
            const T p = sb::pdf<M>(N, V, s.L, T(n));
            const T NoL = glm::dot(N, s.L);
            const T w = sb::model_traits<M>::brdf(NoL, glm::dot(N, V), glm::dot(s.L, V), T(n), coef) * NoL / p;
            const double u = double(sb::sample_lobe<M>(xi1, T(n)).cos_theta);
            const double tol = ends_rel_tol<T>(n, u, double(glm::dot(s.L, V)), half);
            CAPTURE(p, w, tol);
            REQUIRE(std::fabs(double(s.pdf) - double(p)) <= tol * double(s.pdf));
            REQUIRE(std::fabs(double(s.weight) - double(w)) <= tol * double(s.weight));
          }
        }
      }
    }
  });
  // Not vacuous: at xi1 = 1 - ulp the draw is at the lobe's peak, valid wherever L is above the
  // horizon; xi1 = 0 is invalid for the rational lobes (u = 0) and valid for the cosine power at
  // larger n and for the Gaussian (alpha = 0).
  CHECK(valid_count > checked / 4);
}

TEST_CASE("sampling: the white furnace estimate agrees with the quadrature albedo", "[sampling]") {
  const double sigmas = furnace_sigmas(static_cast<int>(chi2_case_count), furnace_family_significance);  // the same model x n x incidence grid
  double worst_sigmas = 0;
  std::uint64_t seed = 5000;
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    if (!statistics_model(M)) {  // as in the chi-square
      seed += std::size(specularities) * std::size(incidences_deg);
      return;
    }
    for (double n : specularities) {
      for (double ti : incidences_deg) {
        const double coef = sb::model_traits<M>::norm(n);
        sb::sampling_efficiency_result<double> e = sb::sampling_efficiency(M, n, deg(ti), furnace_samples, seed++);
        sb::albedo_result<double> a = sb::directional_albedo(M, n, coef, deg(ti), 1e-10);
        double sig = std::fabs(e.mean - a.value) / e.standard_error;
        INFO("model " << sb::info(M).name << ", n = " << n << ", theta_i = " << ti << " deg: MC " << e.mean << " +- "
                      << e.standard_error << ", quadrature " << a.value << " (" << sig << " sigma)");
        REQUIRE(a.converged);
        CHECK(std::fabs(e.mean - a.value) <= sigmas * e.standard_error + 1e-10 * a.value);
        worst_sigmas = std::max(worst_sigmas, sig);
      }
    }
  });
  WARN("white furnace: largest deviation " << worst_sigmas << " standard errors (bound " << sigmas << ")");
}

namespace {

// True for the first model of model_table on m's lobe: the tests of a lobe's own draw
// (sample_lobe<M> is the lobe's <lobe>_sample_lobe) visit each lobe once.
bool first_model_of_its_lobe(sb::model m) {
  for (const sb::model_info& mi : sb::model_table)
    if (mi.lobe == sb::info(m).lobe) return mi.id == m;
  return false;
}

}  // namespace

TEST_CASE("sampling: results are finite for hostile input and invalid samples weigh 0", "[sampling][bad_input]") {
  const double big = std::numeric_limits<double>::max();
  const double ns[] = {0, 1e-300, 1e-8, 1e-6, 0.3, 1, 1.25, 3, 1e4, 1e10, 1e15, big, -1, -big};
  // The lobe draws themselves (n = 1 and n = c have lambda = 0, where xi = 0 gave 0/0 in lobe / p).
  // Every lobe through the model list: its draw once, through the first model on it.
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    if (!first_model_of_its_lobe(M)) return;
    for (double n : ns) {
      for (double xi : {0.0, 1e-300, 0.5, 1.0, -1.0}) {
        sb::lobe_sample<double> d = sb::sample_lobe<M>(xi, n);
        sb::lobe_sample<float> f = sb::sample_lobe<M>(float(xi), float(n));
        INFO("lobe draw of " << sb::info(M).name << ", xi = " << xi << ", n = " << n << ": " << d.cos_theta << " "
                             << d.sin_theta << " " << d.density << " " << d.ratio << " (float " << f.cos_theta << " "
                             << f.sin_theta << " " << f.density << " " << f.ratio << ")");
        REQUIRE(std::isfinite(d.cos_theta + d.sin_theta + d.density + d.ratio));
        REQUIRE(std::isfinite(f.cos_theta + f.sin_theta + f.density + f.ratio));
      }
    }
  });
  const double xis[] = {0, 1e-300, 1e-16, 0.5, 1 - 1e-16, std::nextafter(1.0, 0.0), 1, -1, 2, big, -big,
                        std::numeric_limits<double>::quiet_NaN()};
  const glm::dvec3 N(0, 0, 1);
  const glm::dvec3 Vs[] = {{0, 0, 1}, {std::sin(1.5707), 0, std::cos(1.5707)}, {1, 0, 0}, {0.6, 0, -0.8},
                           {0, 0, -1}, {0, 0, 0}, {3, 4, 12}, {1e-300, 0, 1e-300}};
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    for (double n : ns) {
      for (const glm::dvec3& V : Vs) {
        for (double xi1 : xis) {
          for (double xi2 : xis) {
            sb::sample_result<double> s = sb::sample<M>(N, V, n, 1.0, xi1, xi2);
            float nf = static_cast<float>(std::max(std::min(n, 1e30), -1e30));
            sb::sample_result<float> sf = sb::sample<M>(glm::vec3(N), glm::vec3(V), nf, 1.0f, static_cast<float>(xi1),
                                                        static_cast<float>(xi2));
            double p = sb::pdf<M>(N, V, s.L, n);
            // As in the consistency test: Catch2's message only for a failing input (193,536 of them).
            if (std::isfinite(s.pdf) && std::isfinite(s.weight) && std::isfinite(p) &&
                std::isfinite(s.L.x + s.L.y + s.L.z) && std::isfinite(sf.pdf) && std::isfinite(sf.weight) &&
                std::isfinite(sf.L.x + sf.L.y + sf.L.z) && s.weight >= 0 && sf.weight >= 0 && (s.valid || s.weight == 0) &&
                (sf.valid || sf.weight == 0) && (!s.valid || glm::dot(N, s.L) > 0))
              continue;
            INFO("model " << sb::info(M).name << ", n = " << n << ", V = " << V.x << " " << V.y << " " << V.z
                          << ", xi = " << xi1 << ", " << xi2 << ": pdf " << s.pdf << ", weight " << s.weight
                          << ", float pdf " << sf.pdf << ", weight " << sf.weight);
            REQUIRE(std::isfinite(s.pdf));
            REQUIRE(std::isfinite(s.weight));
            REQUIRE(std::isfinite(p));
            REQUIRE(std::isfinite(s.L.x + s.L.y + s.L.z));
            REQUIRE(std::isfinite(sf.pdf));
            REQUIRE(std::isfinite(sf.weight));
            REQUIRE(std::isfinite(sf.L.x + sf.L.y + sf.L.z));
            REQUIRE(s.weight >= 0);
            REQUIRE(sf.weight >= 0);
            if (!s.valid) REQUIRE(s.weight == 0);
            if (!sf.valid) REQUIRE(sf.weight == 0);
            if (s.valid) REQUIRE(glm::dot(N, s.L) > 0);
          }
        }
      }
    }
  });
}

// Found by the contract fuzzer (docs/fuzzing.md, bugs 6 and 7): finite but huge, unnormalized N, V
// overflowed inside the sampler (the reflect axis 2 (N.V) N grows like the cube of the length, so
// float overflowed from about 5e12): inf weights of "valid" samples and NaN directions.
TEST_CASE("sampling: huge unnormalized vectors give finite results and invalid samples of weight 0", "[sampling][bad_input]") {
  auto check = [](auto scale) {
    using T = decltype(scale);
    using vec = glm::vec<3, T>;
    const vec N(T(0), T(0), scale), V(T(0.6) * scale, T(0), T(0.8) * scale);
    sb::for_each_model([&](auto tag) {
      constexpr sb::model M = decltype(tag)::value;
      for (T n : {T(1e-6), T(10), T(1e4), T(1e10)}) {
        for (T xi1 : {T(0), T(0.5), T(0.999)}) {
          const sb::sample_result<T> r = sb::sample<M>(N, V, n, T(1), xi1, T(0.25));
          const sb::sample_result<T> rr = sb::sample(M, N, V, n, T(1), xi1, T(0.25));
          const T p = sb::pdf<M>(N, V, r.L, n);
          const T pm = sb::pdf(M, N, V, V, n);
          INFO(sb::info(M).name << " scale " << scale << " n " << n << " xi1 " << xi1 << ": L " << r.L.x << " "
                                << r.L.y << " " << r.L.z << " pdf " << r.pdf << " weight " << r.weight << " valid "
                                << r.valid << " pdf(N, V, L) " << p);
          REQUIRE(std::isfinite(r.L.x));
          REQUIRE(std::isfinite(r.L.y));
          REQUIRE(std::isfinite(r.L.z));
          REQUIRE(std::isfinite(r.pdf));
          REQUIRE(r.pdf >= 0);
          REQUIRE(std::isfinite(r.weight));
          REQUIRE(r.weight >= 0);
          REQUIRE(std::isfinite(p));
          REQUIRE(p >= 0);
          REQUIRE(std::isfinite(pm));
          REQUIRE(pm >= 0);
          if (!r.valid) REQUIRE(r.weight == 0);
          REQUIRE(rr.valid == r.valid);
          REQUIRE(rr.weight == r.weight);
        }
      }
    });
  };
  // The fuzzer's lengths 1e13 .. 1e20 in float (1e18: inf weight with valid == true, 2e19: NaN L).
  for (float scale : {1e13f, 1e18f, 1e19f, 2e19f, 1e20f, 1e30f, 3e38f}) check(scale);
  for (double scale : {1e103, 1e150, 1e200, 1e308}) check(scale);
  // The overflow case itself: L, pdf replaced (L = N, pdf 0), weight 0, invalid.
  const glm::vec3 N(0, 0, 1e18f), V(0.6e18f, 0, 0.8e18f);
  const sb::sample_result<float> r = sb::sample<sb::model::phong>(N, V, 10.0f, 1.0f, 0.5f, 0.25f);
  CHECK(!r.valid);
  CHECK(r.weight == 0);
  CHECK(r.pdf == 0);
  CHECK(r.L == N);
}

// Found by the contract fuzzer (docs/fuzzing.md, bug 7): u left [0, 1] by one rounding in float.
TEST_CASE("sampling: sample_lobe cosines stay in the unit interval", "[sampling][edges]") {
  // schlick at n ~ 1e9 gave u = 1 + 2^-23.
  for (auto [xi, n] : {std::pair<float, float>{0x1.d3f2d4p-1f, 0x1.6106d2p+30f}, {0x1.e0d55cp-1f, 0x1.a0aa28p+28f},
                       {0x1.a885f2p-1f, 0x1.27be98p+31f}}) {
    const sb::lobe_sample<float> l = sb::schlick_sample_lobe(xi, n);
    INFO("schlick xi " << xi << " n " << n << ": u - 1 = " << l.cos_theta - 1.0f << ", sin " << l.sin_theta);
    CHECK(l.cos_theta <= 1.0f);
    CHECK(l.cos_theta >= 0.0f);
    CHECK(l.sin_theta >= 0.0f);
    CHECK(l.sin_theta <= 1.0f);
    CHECK(std::isfinite(l.density));
    CHECK(std::isfinite(l.ratio));
  }
  // modified_schlick at n < c, xi = 1: linear_warp's v (the cosine there) gave 1 + 2^-23.
  for (float n : {1.0f, 1e-6f, 0.5f}) {
    const sb::lobe_sample<float> l = sb::modified_schlick_sample_lobe(1.0f, n);
    INFO("modified_schlick xi 1 n " << n << ": u - 1 = " << l.cos_theta - 1.0f);
    CHECK(l.cos_theta <= 1.0f);
    CHECK(l.sin_theta >= 0.0f);
  }
  // gaussian at xi -> 1: alpha = float(pi / 2), cos(alpha) = -4.37e-8.
  for (auto [xi, n] : {std::pair<float, float>{1.0f, 1e-6f}, {1.0f, 0.1f}, {0x1.fffffep-1f, 0.1f}}) {
    const sb::lobe_sample<float> l = sb::gaussian_sample_lobe(xi, n);
    INFO("gaussian xi " << xi << " n " << n << ": u = " << l.cos_theta << ", sin " << l.sin_theta);
    CHECK(l.cos_theta >= 0.0f);
    CHECK(l.cos_theta <= 1.0f);
    CHECK(l.sin_theta <= 1.0f);
  }
  // Every lobe, a sweep of xi and n in float and double.
  auto sweep = [](auto zero) {
    using T = decltype(zero);
    for (int i = 0; i <= 4096; ++i) {
      const T xi = i == 4096 ? T(1) : T(i) / T(4096);
      for (T n : {T(1e-6), T(0.1), T(1), T(1.25), T(10), T(1e4), T(4.4e8), T(1.5e9), T(1e10)}) {
        sb::for_each_model([&](auto tag) {  // every lobe once, through the first model on it
          constexpr sb::model M = decltype(tag)::value;
          if (!first_model_of_its_lobe(M)) return;
          const sb::lobe_sample<T> d = sb::sample_lobe<M>(xi, n);
          // Catch2's message only for a failing draw (as in the consistency test).
          if (d.cos_theta >= T(0) && d.cos_theta <= T(1) && d.sin_theta >= T(0) && d.sin_theta <= T(1)) return;
          INFO("lobe of " << sb::info(M).name << " xi " << xi << " n " << n << ": u " << d.cos_theta << " sin " << d.sin_theta);
          REQUIRE(d.cos_theta >= T(0));
          REQUIRE(d.cos_theta <= T(1));
          REQUIRE(d.sin_theta >= T(0));
          REQUIRE(d.sin_theta <= T(1));
        });
      }
    }
  };
  sweep(0.0f);
  sweep(0.0);
}

// The float draw of a lobe against the double draw at the same xi: their density and sin(theta)
// agree to a few float roundings, amplified by the warps (worst measured 8.8e-6, kuijk_blake at xi
// near 1). Schlick's float draw at n ~ 1e10 was 291x off in density and 20x in sin(theta): its
// 1 - u came from 1 + v l exprel(v l) with exp(v l) ~ 1e-10, a total cancellation (and a negative
// 1 - u where the compiler fused it into an FMA; the contract fuzzer at -march=native).
TEST_CASE("sampling: float lobe draws agree with the double draw up to huge n", "[sampling][known_values]") {
  constexpr double float_draw_tolerance = 1e-4;
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    if (!first_model_of_its_lobe(M)) return;
    for (float n : {1e4f, 1e6f, 4.4e8f, 1.5e9f, 1e10f})
      for (int i = 1; i < 256; ++i) {
        const float xi = static_cast<float>(i) / 256.0f;
        const sb::lobe_sample<float> f = sb::sample_lobe<M>(xi, n);
        const sb::lobe_sample<double> d = sb::sample_lobe<M>(static_cast<double>(xi), static_cast<double>(n));
        const double density_error = std::fabs(f.density - d.density) / d.density;
        const double sin_error = std::fabs(f.sin_theta - d.sin_theta) / d.sin_theta;
        if (density_error <= float_draw_tolerance && sin_error <= float_draw_tolerance) continue;
        INFO("lobe of " << sb::info(M).name << " xi " << xi << " n " << n << ": density " << f.density << " vs "
                        << d.density << ", sin " << f.sin_theta << " vs " << d.sin_theta);
        CHECK(density_error <= float_draw_tolerance);
        CHECK(sin_error <= float_draw_tolerance);
      }
  });
  SUCCEED();
}

TEST_CASE("sampling: batch forms equal the single calls", "[sampling][batch]") {
  constexpr std::size_t count = 257;
  std::vector<glm::dvec3> N(count), V(count);
  std::vector<double> xi1(count), xi2(count);
  sb::detail::splitmix64 rng{77};
  for (std::size_t i = 0; i < count; ++i) {
    double t = 1.5 * rng.uniform(), ph = 6.28 * rng.uniform();
    N[i] = glm::dvec3(0, 0, 1);
    V[i] = glm::dvec3(std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph), std::cos(t));
    xi1[i] = rng.uniform();
    xi2[i] = rng.uniform();
  }
  for (const sb::model_info& mi : sb::model_table) {
    const double n = 20, coef = sb::norm(mi.id, n);
    std::vector<sb::sample_result<double>> out(count);
    sb::sample_batch(mi.id, N.data(), V.data(), xi1.data(), xi2.data(), n, coef, out.data(), count);
    std::vector<double> NoL(count), NoV(count), LoV(count), p(count);
    for (std::size_t i = 0; i < count; ++i) {
      sb::sample_result<double> s = sb::sample(mi.id, N[i], V[i], n, coef, xi1[i], xi2[i]);
      INFO("model " << mi.name << ", i = " << i);
      REQUIRE(out[i].L == s.L);
      REQUIRE(out[i].pdf == s.pdf);
      REQUIRE(out[i].weight == s.weight);
      REQUIRE(out[i].valid == s.valid);
      NoL[i] = glm::dot(N[i], s.L);
      NoV[i] = glm::dot(N[i], V[i]);
      LoV[i] = glm::dot(s.L, V[i]);
    }
    sb::pdf_batch(mi.id, NoL.data(), NoV.data(), LoV.data(), n, p.data(), count);
    for (std::size_t i = 0; i < count; ++i) {
      INFO("model " << mi.name << ", i = " << i);
      REQUIRE(p[i] == sb::pdf(mi.id, NoL[i], NoV[i], LoV[i], n));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Measurements for docs/sampling.md (hidden: run with `schlickbrdf_tests "[.measure]"`). Relative
// standard deviation per sample of the white-furnace estimator for alternative draws of the lobe
// cosine u, every other step (azimuth, mirror, weight) being the library's.

namespace {

constexpr std::size_t measure_samples = 400000;

// A draw of u with its exact density p(u) per du.
struct u_draw {
  double u, omu, p;
};

// The cheap proposal alone (docs/sampling.md): q = n c / w^2 for n >= c, uniform below.
u_draw cheap_modified_schlick(double xi, double n) {
  const double c = sb::modified_schlick_c<double>;
  if (n < c) return {xi, 1 - xi, 1};
  double d = c * (1 - xi) + xi * n;
  double u = xi * n / d, omu = c * (1 - xi) / d;
  double w = n * omu + c * u;
  return {u, omu, n * c / (w * w)};
}

// Exact inversion of the modified Schlick lobe 2u / (c w^2), w = n + b u, b = c - n, by
// safeguarded Newton on its closed-form CDF G(u) / G(1),
// G(u) = 2 / (c b^2) [log1p(b u / n) - b u / w] (n != c).
u_draw exact_modified_schlick(double xi, double n) {
  const double c = sb::modified_schlick_c<double>, b = c - n;
  auto G = [&](double u) { return 2 / (c * b * b) * (std::log1p(b * u / n) - b * u / (n + b * u)); };
  const double G1 = G(1);
  double lo = 0, hi = 1, u = 0.5;
  for (int it = 0; it < 100; ++it) {
    double F = G(u) / G1 - xi;
    if (F > 0) hi = u; else lo = u;
    double dens = sb::modified_schlick_lobe(u, n) / G1;
    double next = dens > 0 ? u - F / dens : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - u) < 1e-15) { u = next; break; }
    u = next;
  }
  return {u, 1 - u, sb::modified_schlick_lobe(u, n) / G1};
}

// Tabulated inversion of any lobe: segments with nodes 1 - u geometric from 1 down to 1e-8 / n
// (plus [1 - 1e-8 / n, 1]), masses by the adaptive integrator, piecewise-constant density.
struct table_sampler {
  std::vector<double> nodes, cdf, mass;
  double total = 0;
  template <class Lobe>
  table_sampler(Lobe lobe, double n, int segments) {
    double tmin = 1e-8 / std::max(n, 1.0);
    nodes.push_back(0);
    for (int k = 1; k < segments; ++k) nodes.push_back(1 - std::pow(tmin, double(k) / segments));
    nodes.push_back(1);
    cdf.push_back(0);
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
      double m = sb::integrate(lobe, nodes[k], nodes[k + 1], 0.0, 1e-12, 200).value;
      mass.push_back(m);
      total += m;
      cdf.push_back(total);
    }
  }
  u_draw draw(double xi) const {
    double t = xi * total;
    std::size_t k = std::upper_bound(cdf.begin(), cdf.end(), t) - cdf.begin();
    k = std::min(std::max<std::size_t>(k, 1), mass.size()) - 1;
    double f = mass[k] > 0 ? (t - cdf[k]) / mass[k] : 0.5;
    double width = nodes[k + 1] - nodes[k];
    double u = nodes[k] + f * width;
    return {u, 1 - u, mass[k] / (total * width)};
  }
};

template <sb::model M, class Draw>
double measured_relative_std(double n, double theta_i, Draw draw, std::uint64_t seed) {
  const geometry g(theta_i);
  const double coef = sb::model_traits<M>::norm(n);
  sb::detail::splitmix64 rng{seed};
  double mean = 0, m2 = 0;
  for (std::size_t i = 0; i < measure_samples; ++i) {
    double xi1 = rng.uniform(), xi2 = rng.uniform();
    u_draw d = draw(xi1);
    sb::lobe_sample<double> ls{d.u, std::sqrt(d.omu * (1 + d.u)), d.p,
                               d.p > 0 ? sb::model_traits<M>::lobe(d.u, n) / d.p : 0.0};
    sb::sample_result<double> s = sb::info(M).param == sb::parametrization::reflect
                                      ? sb::detail::sample_reflect(g.N, g.V, ls, coef, xi2)
                                      : sb::detail::sample_half(g.N, g.V, ls, coef, xi2);
    double dd = s.weight - mean;
    mean += dd / double(i + 1);
    m2 += dd * (s.weight - mean);
  }
  return std::sqrt(m2 / double(measure_samples - 1)) / mean;
}

}  // namespace

TEST_CASE("sampling: measured variance of alternative lobe draws", "[.measure]") {
  std::uint64_t seed = 90000;
  std::printf("model theta_i n | library cheap exact_newton table64 table4096 | cosine\n");
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    for (double ti : {0.0, 60.0}) {
      for (double n : {0.5, 2.0, 10.0, 100.0, 1000.0}) {
        auto lobe = [n](double u) { return sb::model_traits<M>::lobe(u, n); };
        table_sampler t64(lobe, n, 64), t4096(lobe, n, 4096);
        double lib = measured_relative_std<M>(n, deg(ti), [n](double xi) {
          sb::lobe_sample<double> l = sb::sample_lobe<M>(xi, n);
          double u = l.cos_theta;
          return u_draw{u, l.sin_theta * l.sin_theta / (1 + u), l.density};
        }, seed++);
        double cheap = -1, exact = -1;
        if constexpr (sb::info(M).lobe == sb::lobe_kind::modified_schlick) {
          cheap = measured_relative_std<M>(n, deg(ti), [n](double xi) { return cheap_modified_schlick(xi, n); }, seed++);
          exact = measured_relative_std<M>(n, deg(ti), [n](double xi) { return exact_modified_schlick(xi, n); }, seed++);
        }
        double r64 = measured_relative_std<M>(n, deg(ti), [&](double xi) { return t64.draw(xi); }, seed++);
        double r4096 = measured_relative_std<M>(n, deg(ti), [&](double xi) { return t4096.draw(xi); }, seed++);
        // Cosine sampling of L about N: u from L's cosines, weight pi f.
        const geometry g(deg(ti));
        const double coef = sb::model_traits<M>::norm(n);
        sb::detail::splitmix64 rng{seed++};
        double mean = 0, m2 = 0;
        for (std::size_t i = 0; i < measure_samples; ++i) {
          double r = std::sqrt(rng.uniform()), phi = 2 * sb::pi_v<double> * rng.uniform();
          glm::dvec3 L(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - r * r)));
          double w = sb::pi_v<double> * sb::model_traits<M>::brdf(L.z, g.V.z, glm::dot(L, g.V), n, coef);
          double d = w - mean;
          mean += d / double(i + 1);
          m2 += d * (w - mean);
        }
        double cosine = std::sqrt(m2 / double(measure_samples - 1)) / mean;
        std::printf("%s %g %g | %.4f %.4f %.4f %.4f %.4f | %.4f\n", sb::info(M).name, ti, n, lib, cheap, exact, r64,
                    r4096, cosine);
      }
    }
  });
}
