#pragma once
// Statistical checks of importance samplers shared by the sampling tests (test_sampling.cpp,
// test_compensation.cpp): the chi-square goodness of fit of sampled directions against a pdf on
// a grid around the mirror direction (PBRT-v4's chiSquareTest), the cell integrals of the pdf that
// give its expected counts, the Sidak-corrected furnace bound, and the sanitizer stage's model
// stride.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <glm/geometric.hpp>

#include <schlickbrdf/quadrature.hpp>
#include <schlickbrdf/sampling.hpp>

namespace sbrdf_test {

namespace sb = schlickbrdf;

// SCHLICKBRDF_STATISTICS_MODEL_STRIDE=k (the sanitizer preset sets 3) runs the statistical and
// sweeping cases of the sampling tests on every k-th model only (ids 0, k, 2k, ...; with 3 both
// lobe cosines and four lobes): under the sanitizers they check memory and undefined behaviour,
// which a quarter of the models exercises as well as all of them, at a quarter of the cost.
// Unset: every model. The per-case levels stay those of the whole family (stricter for fewer
// cases), and each case keeps its seed.
inline bool statistics_model(sb::model m) {
  const char* v = std::getenv("SCHLICKBRDF_STATISTICS_MODEL_STRIDE");
  const int stride = v != nullptr && std::atoi(v) > 1 ? std::atoi(v) : 1;
  return int(m) % stride == 0;
}

// Grid over the sphere in the frame of the mirror direction R: 20 rows in z = cos(theta') x 40
// columns in phi' (PBRT-v4's 20 x 40). The rows are [-1, 0] and then 19 rows geometric in 1 - z
// from 1 down to chi2_peak_scale / max(n, 1), plus the cap above: every lobe, however narrow,
// spreads over many rows (a uniform grid in z puts all of a lobe at n = 1000 into its top row and
// tests only the tail). The cone edge R.L = 0 of the reflect lobes is the row boundary z = 0.
constexpr int chi2_cos_cells = 20;
constexpr double chi2_peak_scale = 0.01;
constexpr int chi2_phi_cells = 40;
// Cells with an expected count below 5 are pooled (the chi-square approximation needs >= 5).
constexpr double chi2_min_expected = 5;

// Regularized upper incomplete gamma Q(a, x) (Press et al. 2007, "Numerical Recipes", 6.2: the
// series for x < a + 1, Lentz's continued fraction above), for the chi-square p-value
// Q(dof / 2, chi2 / 2). Accurate to ~1e-14, far below any significance used here.
inline double gamma_q(double a, double x) {
  if (x <= 0) return 1;
  const double gln = std::lgamma(a);
  if (x < a + 1) {
    double ap = a, sum = 1 / a, del = sum;
    for (int i = 0; i < 1000; ++i) {
      ap += 1;
      del *= x / ap;
      sum += del;
      if (std::fabs(del) < std::fabs(sum) * 1e-15) break;
    }
    return 1 - sum * std::exp(-x + a * std::log(x) - gln);
  }
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    double del = d * c;
    h *= del;
    if (std::fabs(del - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - gln) * h;
}

// The test geometry: N = z, V in the xz plane at theta_i, the frame (R, b1, b2) of the mirror
// direction in which the chi-square grid lives.
struct geometry {
  glm::dvec3 N, V, R, b1, b2;
  explicit geometry(double theta_i) {
    N = glm::dvec3(0, 0, 1);
    V = glm::dvec3(std::sin(theta_i), 0, std::cos(theta_i));
    R = glm::dvec3(-V.x, -V.y, V.z);
    sb::orthonormal_basis(R, b1, b2);
  }
  glm::dvec3 direction(double z, double phi) const {
    double s = std::sqrt(std::max(0.0, 1 - z * z));
    return z * R + s * (std::cos(phi) * b1 + std::sin(phi) * b2);
  }
  // Cell index of L on the grid of row edges `z_edges` (ascending, chi2_cos_cells + 1), clamped.
  int cell(const glm::dvec3& L, const std::vector<double>& z_edges) const {
    double z = glm::dot(L, R);
    double phi = std::atan2(glm::dot(L, b2), glm::dot(L, b1));
    int i = static_cast<int>(std::upper_bound(z_edges.begin(), z_edges.end(), z) - z_edges.begin()) - 1;
    int j = static_cast<int>((phi + sb::pi_v<double>) / (2 * sb::pi_v<double>) * chi2_phi_cells);
    i = std::min(std::max(i, 0), chi2_cos_cells - 1);
    j = std::min(std::max(j, 0), chi2_phi_cells - 1);
    return i * chi2_phi_cells + j;
  }
};

// Row edges in z for specularity n (see chi2_cos_cells).
inline std::vector<double> z_edges(double n) {
  std::vector<double> e = {-1.0, 0.0};
  const double s_min = chi2_peak_scale / std::max(n, 1.0);
  for (int k = 1; k < chi2_cos_cells - 1; ++k) e.push_back(1 - std::pow(s_min, double(k) / (chi2_cos_cells - 2)));
  e.push_back(1.0);
  return e;
}


// Integral of pdf(L) over each grid cell (nested adaptive Gauss-Kronrod, z outer with the peak
// breakpoints 1 - 4^j / n inside the cell, phi inner). Also counts the cells whose integrals did
// not all converge.
template <class Pdf>
std::vector<double> cell_integrals(const Pdf& pdf, const geometry& g, double n, double abs_tol, double rel_tol,
                                   int max_intervals, int& unconverged) {
  std::vector<double> out(chi2_cos_cells * chi2_phi_cells);
  unconverged = 0;
  std::vector<double> peak;
  for (double s = 1 / n; s < 1; s *= 4) peak.push_back(1 - s);
  const std::vector<double> edges = z_edges(n);
  for (int i = 0; i < chi2_cos_cells; ++i) {
    double z0 = edges[i], z1 = edges[i + 1];
    std::vector<double> pts;
    for (double p : peak)
      if (p > z0 && p < z1) pts.push_back(p);
    for (int j = 0; j < chi2_phi_cells; ++j) {
      double p0 = -sb::pi_v<double> + 2 * sb::pi_v<double> * j / chi2_phi_cells;
      double p1 = p0 + 2 * sb::pi_v<double> / chi2_phi_cells;
      bool converged = true;
      auto inner = [&](double z) {
        auto f = [&](double phi) { return pdf(g.direction(z, phi)); };
        auto r = sb::integrate(f, p0, p1, abs_tol, rel_tol, max_intervals);
        converged = converged && r.converged;
        return r.value;
      };
      auto r = sb::integrate(inner, z0, z1, pts.data(), static_cast<int>(pts.size()), abs_tol, rel_tol,
                             max_intervals);
      if (!(converged && r.converged)) ++unconverged;
      out[i * chi2_phi_cells + j] = r.value;
    }
  }
  return out;
}

// Integral of pdf(L) over the sphere for a half-vector pdf: over H about N (z outer, phi inner),
// L = 2 (V.h) h - V with the Jacobian 4 |V.h|; the L sphere's cells cannot resolve the singular
// point L = -V (test_sampling.cpp says where that was found).
template <class Pdf>
double half_pdf_integral(const Pdf& pdf, const geometry& g, double n, double abs_tol, double rel_tol,
                         int max_intervals, bool& converged) {
  std::vector<double> pts = {0.0};
  for (double s = 1 / n; s < 1; s *= 4) {
    pts.push_back(1 - s);
    pts.push_back(s - 1);
  }
  std::sort(pts.begin(), pts.end());
  glm::dvec3 t1(0), t2(0);
  sb::orthonormal_basis(g.N, t1, t2);
  converged = true;
  auto ring = [&](double z) {
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    auto f = [&](double phi) {
      const glm::dvec3 h = z * g.N + s * (std::cos(phi) * t1 + std::sin(phi) * t2);
      const double vh = glm::dot(g.V, h);
      return pdf(2 * vh * h - g.V) * 4 * std::fabs(vh);
    };
    auto r = sb::integrate(f, -sb::pi_v<double>, sb::pi_v<double>, abs_tol, rel_tol, max_intervals);
    converged = converged && r.converged;
    return r.value;
  };
  auto r = sb::integrate(ring, -1.0, 1.0, pts.data(), static_cast<int>(pts.size()), abs_tol, rel_tol,
                         max_intervals);
  converged = converged && r.converged;
  return r.value / 2;
}

struct chi2_outcome {
  double chi2;
  int dof;
  double p_value;
  bool impossible;  // a sample fell where the pdf integrates to 0
};

// PBRT-v4's chiSquareTest: cells sorted by expected count, those below chi2_min_expected pooled.
inline chi2_outcome chi_square(const std::vector<double>& expected, const std::vector<double>& observed) {
  std::vector<int> order(expected.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
  chi2_outcome o{0, -1, 1, false};
  double pooled_e = 0, pooled_o = 0;
  for (int k : order) {
    if (expected[k] == 0) {
      if (observed[k] > 0) o.impossible = true;
    } else if (expected[k] < chi2_min_expected) {
      pooled_e += expected[k];
      pooled_o += observed[k];
    } else {
      double d = observed[k] - expected[k];
      o.chi2 += d * d / expected[k];
      ++o.dof;
    }
  }
  if (pooled_e > 0) {
    double d = pooled_o - pooled_e;
    o.chi2 += d * d / pooled_e;
    ++o.dof;
  }
  o.p_value = o.dof > 0 ? gamma_q(0.5 * o.dof, 0.5 * o.chi2) : 1;
  return o;
}


// The two-sided normal quantile of the Sidak-corrected per-case significance for `cases` cases
// at the family's significance
// (bisection on erfc, whose root is simple and bracketed by [0, 40]).
inline double furnace_sigmas(int cases, double family_significance) {
  const double per_case = 1 - std::pow(1 - family_significance, 1.0 / cases);
  double lo = 0, hi = 40;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > per_case ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace sbrdf_test
