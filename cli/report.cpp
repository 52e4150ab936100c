// `schlickbrdf report`: the paper's table and error curve next to the exact normalization,
// then energy, albedo, maximum albedo, reciprocity, sampling efficiency and energy thresholds of
// every model, the fidelity of every lobe to Phong (fidelity.cpp), the parameter conversions
// (conversions.cpp) and the energy forms (energy_forms.cpp). Markdown + gnuplot PNGs. Each section
// is measured into its own struct (measure_*), then printed from it (print_*); write_report runs
// the eleven in order.
#include "report.hpp"
#include "format.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <schlickbrdf/schlickbrdf.hpp>

#include "cli.hpp"
#include "conversions.hpp"
#include "energy_forms.hpp"
#include "fidelity.hpp"

namespace schlickbrdf_cli {
namespace sb = schlickbrdf;
namespace fs = std::filesystem;

namespace {

// The paper's Fig. 2 table: n and coef printed to 3 decimals.
struct paper_row {
  double n;
  double coef;
};
constexpr paper_row paper_table[] = {{1, 0.419},  {2, 0.600},  {3, 0.765},  {5, 1.073},
                                     {7, 1.367},  {9, 1.653},  {10, 1.793}, {30, 4.476},
                                     {40, 5.779}, {50, 7.071}, {70, 9.634}};

// Albedo integrals in the report: 1e-10 relative, the accuracy the report claims.
constexpr double albedo_rel_tol = 1e-10;
// A maximum albedo above 1 + this counts as an energy violation: 100x the albedo tolerance, so a
// violation is never an integration artefact.
constexpr double violation_tol = 1e-8;
// Incidence angles of the albedo tables and curves.
const std::vector<double> albedo_angles = {0, 15, 30, 45, 60, 70, 80, 85, 89};
// Specularities of the per-model tables.
const std::vector<double> table_n = {0.01, 0.1, 1, 2, 10, 100, 1000, 1e4};
// Reciprocity: seeded random direction pairs per model.
constexpr int reciprocity_pairs = 100000;
constexpr unsigned reciprocity_seed = 20261213u;
// Sampling efficiency: white-furnace samples per (model, n, theta_i) and sampler. 20000 gives the
// relative standard deviation to about 1% (its own relative error is ~ sqrt(kurtosis / 2N)) and
// keeps the section near 1 s; seeded so the table reproduces.
constexpr std::size_t efficiency_samples = 20000;
constexpr std::uint64_t efficiency_seed = 20261215u;
const std::vector<double> efficiency_n = {2, 10, 100, 1000};
const std::vector<double> efficiency_angles = {0, 60};

// Relative standard deviation per sample of the white-furnace estimator with cosine-weighted
// hemisphere sampling (pdf N.L / pi, weight pi f): the baseline the library's sampling beats.
double cosine_relative_std(sb::model m, double n, double theta_i, std::size_t samples, std::uint64_t seed) {
  const glm::dvec3 N(0, 0, 1);
  const glm::dvec3 V(std::sin(theta_i), 0, std::cos(theta_i));
  const double coef = sb::norm(m, n);
  sb::detail::splitmix64 rng{seed};
  double mean = 0, m2 = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    double r = std::sqrt(rng.uniform()), phi = 2 * sb::pi_v<double> * rng.uniform();
    glm::dvec3 L(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1 - r * r)));
    double w = sb::pi_v<double> * sb::brdf(m, N, L, V, n, coef);
    double d = w - mean;
    mean += d / double(i + 1);
    m2 += d * (w - mean);
  }
  double sd = std::sqrt(m2 / double(samples - 1));
  return mean > 0 ? sd / mean : std::numeric_limits<double>::infinity();
}

std::string e3(double x) { return fmt("%.3e", x); }

// Log-spaced grid from a to b with k points per decade (ends included).
std::vector<double> log_grid(double a, double b, int per_decade) {
  std::vector<double> v;
  int steps = static_cast<int>(std::lround(std::log10(b / a) * per_decade));
  for (int i = 0; i <= steps; ++i) v.push_back(a * std::pow(10.0, double(i) / per_decade));
  return v;
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// Runs a gnuplot script; returns an empty string or the reason it failed.
std::string run_gnuplot(const fs::path& script) {
  std::string cmd = "gnuplot '" + script.string() + "' 2>&1";
  int rc = std::system(cmd.c_str());
  if (rc != 0) return "gnuplot failed on " + script.string();
  return {};
}

// Reciprocity residual of a model: max |f(L,V) - f(V,L)| / max(f(L,V), tiny) over random pairs.
double reciprocity_residual(sb::model m, double n, double coef) {
  std::mt19937_64 rng(reciprocity_seed + static_cast<unsigned>(m));
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto dir = [&]() {
    double z = uni(rng), phi = 2 * sb::pi_v<double> * uni(rng);
    double r = std::sqrt(std::max(0.0, 1 - z * z));
    return glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  const glm::dvec3 N(0, 0, 1);
  double worst = 0;
  for (int i = 0; i < reciprocity_pairs; ++i) {
    glm::dvec3 L = dir(), V = dir();
    double a = sb::brdf(m, N, L, V, n, coef), b = sb::brdf(m, N, V, L, n, coef);
    double scale = std::max(std::max(a, b), 1e-300);
    worst = std::max(worst, std::fabs(a - b) / scale);
  }
  return worst;
}


// "|---|---|...": the Markdown rule under a header of `columns` columns.
std::string table_rule(std::size_t columns) {
  std::string s = "|";
  for (std::size_t i = 0; i < columns; ++i) s += "---|";
  return s;
}

// "[k/11] what" on the progress stream, one line per section.
class stage_counter {
 public:
  explicit stage_counter(std::ostream& progress) : progress_(progress) {}
  void next(const std::string& what) { progress_ << "[" << ++step_ << "/" << steps << "] " << what << "\n" << std::flush; }

 private:
  static constexpr int steps = 11;
  std::ostream& progress_;
  int step_ = 0;
};

// ---- 1. The paper's table ----------------------------------------------------------------------

struct paper_table_row {
  double n, table, exact, fit;
  bool reproduced;  // exact coef rounds to the table's 3 decimals
};
struct paper_table_section {
  std::vector<paper_table_row> rows;
  int reproduced = 0;
};

paper_table_section measure_paper_table() {
  paper_table_section s;
  for (const paper_row& row : paper_table) {
    const double exact = sb::modified_schlick_norm(row.n);
    const bool ok = std::fabs(std::round(exact * 1000) / 1000 - row.coef) < 1e-9;
    s.rows.push_back({row.n, row.coef, exact, sb::modified_schlick_norm_paper(row.n), ok});
    s.reproduced += ok;
  }
  return s;
}

void print_paper_table(std::ostream& md, const paper_table_section& s) {
  md << "## 1. The paper's coefficient table (its Fig. 2) and fit\n\n"
     << "| n | paper table | exact coef (ours) | exact rounds to table | paper fit | fit energy error coef_fit/coef_exact - 1 |\n"
     << "|---|---|---|---|---|---|\n";
  for (const paper_table_row& r : s.rows)
    md << "| " << r.n << " | " << fmt("%.3f", r.table) << " | " << format17(r.exact) << " | " << (r.reproduced ? "yes" : "NO")
       << " | " << fmt("%.6f", r.fit) << " | " << fmt("%+.4e", r.fit / r.exact - 1) << " |\n";
  md << "\n" << s.reproduced << " of " << s.rows.size() << " table values reproduced.\n\n";
}

// ---- 2. The error curve: fit vs exact, and the exact normalization checked by quadrature -------

struct error_curve_point {
  double n;
  double fit_error;    // signed energy error of the paper's fit
  double exact_error;  // |exact coef * quadrature energy - 1|
};
struct error_curve_section {
  std::vector<error_curve_point> points;
  double worst_fit = 0, worst_fit_n = 0;  // max |fit error| for n >= 2, and where
  double worst_exact = 0;
  double at1 = 0, at125 = 0, limit = 0;   // fit error at n = 1, 1.25 and 1e8
};

double fit_energy_error(double n) { return sb::energy_error(sb::model::modified_schlick, sb::norm_method::paper, n); }

error_curve_section measure_error_curve() {
  // 40 points per decade on [1, 1000], plus n = 2 where the paper locates its maximum.
  std::vector<double> curve_n = log_grid(1, 1000, 40);
  curve_n.push_back(2);
  std::sort(curve_n.begin(), curve_n.end());
  error_curve_section s;
  for (double n : curve_n) {
    const double fit_err = fit_energy_error(n);
    const long double e_num = sb::numeric_energy<long double>(sb::model::modified_schlick, n).value;
    const double exact_err = std::fabs(static_cast<double>(sb::modified_schlick_norm(n) * e_num - 1));
    s.points.push_back({n, fit_err, exact_err});
    if (n >= 2 && std::fabs(fit_err) > s.worst_fit) {
      s.worst_fit = std::fabs(fit_err);
      s.worst_fit_n = n;
    }
    s.worst_exact = std::max(s.worst_exact, exact_err);
  }
  s.at1 = fit_energy_error(1.0);
  s.at125 = fit_energy_error(1.25);
  s.limit = fit_energy_error(1e8);
  return s;
}

// The data of coef_error.png; exact errors floored at 1e-17 for the log scale.
void write_error_curve_dat(const fs::path& file, const error_curve_section& s) {
  std::ofstream curve(file);
  curve << "# n  |fit energy error|  |exact energy error vs quadrature|\n";
  for (const error_curve_point& p : s.points)
    curve << format17(p.n) << " " << format17(std::fabs(p.fit_error)) << " " << format17(std::max(p.exact_error, 1e-17)) << "\n";
}

void print_error_curve(std::ostream& md, const error_curve_section& s) {
  md << "## 2. Energy error of the fit (the paper's Fig. 6) and of the exact normalization\n\n"
     << "Energy error = coef * 2 pi * Int(n) - 1 at normal incidence.\n\n"
     << "| quantity | measured | paper |\n|---|---|---|\n"
     << "| max abs error of the fit on [2, 1000] | " << e3(s.worst_fit) << " at n = " << s.worst_fit_n << " | 4.2e-2 |\n"
     << "| fit error at n = 1 | " << fmt("%+.4e", s.at1) << " | 14.7% |\n"
     << "| fit error at n = 1.25 | " << fmt("%+.4e", s.at125) << " | |\n"
     << "| fit error at n = 1e8 (slope 0.125 vs 1/(2.56 pi)) | " << fmt("%+.4e", s.limit) << " | |\n"
     << "| exact normalization vs quadrature, max on [1, 1000] | " << e3(s.worst_exact) << " | |\n\n"
     << "Where the fit's error is positive it reflects more energy than it receives.\n\n"
     << "![coef error](coef_error.png)\n\n";
}

// ---- 3. Energy per model and method ------------------------------------------------------------

struct energy_row {
  const char* model;
  const char* method;
  std::vector<double> errors;  // coef_method * E(n) - 1, one per table_n
};

// Signed normal-incidence energy error; the numeric method is kept in long double.
double energy_error_ld(sb::model m, sb::norm_method meth, double n) {
  const long double coef = meth == sb::norm_method::numeric ? sb::normalization<long double>(m, meth, n)
                                                             : sb::normalization<double>(m, meth, n);
  return static_cast<double>(coef * sb::numeric_energy<long double>(m, n).value - 1);
}

std::vector<energy_row> measure_energy() {
  std::vector<energy_row> rows;
  for (const sb::model_info& mi : sb::model_table)
    for (int k = 0; k < sb::norm_method_count; ++k) {
      const auto meth = static_cast<sb::norm_method>(k);
      if (!sb::supports(mi.id, meth)) continue;
      energy_row row{mi.name, sb::norm_method_name(meth), {}};
      for (double n : table_n) row.errors.push_back(energy_error_ld(mi.id, meth, n));
      rows.push_back(row);
    }
  return rows;
}

void print_energy(std::ostream& md, const std::vector<energy_row>& rows) {
  md << "## 3. Normal-incidence energy per model and method\n\n"
     << "Signed error coef_method * E(n) - 1 with E(n) by adaptive quadrature in long double (tolerance 1e-13), "
        "so the closed forms are checked, not assumed.\n\n"
     << "| model | method |";
  for (double n : table_n) md << " n=" << n << " |";
  md << "\n" << table_rule(2 + table_n.size()) << "\n";
  for (const energy_row& row : rows) {
    md << "| " << row.model << " | " << row.method << " |";
    for (double e : row.errors) md << " " << fmt("%+.2e", e) << " |";
    md << "\n";
  }
  md << "\n";
}

// ---- 4. Directional albedo over incidence ------------------------------------------------------

// n = 0.1 shows the small-n energy gain of the modified Schlick lobes (section 5).
const std::vector<double> albedo_n = {0.1, 1, 10, 100, 1000};
// The curves: theta_i = 0, 0.5, ..., 89.5 degrees, albedo to 1e-8 (a plot needs no more).
constexpr int albedo_curve_points = 180;
constexpr double albedo_curve_step_deg = 0.5;
constexpr double albedo_curve_rel_tol = 1e-8;

struct albedo_model {
  std::string name;
  std::vector<std::vector<double>> table;  // [albedo_n][albedo_angles]
  std::vector<std::vector<double>> curve;  // [curve point][albedo_n]
};

double albedo_at(sb::model m, double n, double theta_deg, double rel_tol) {
  return sb::directional_albedo(m, n, sb::norm(m, n), theta_deg * sb::pi_v<double> / 180, rel_tol).value;
}

albedo_model measure_albedo(const sb::model_info& mi) {
  albedo_model a{mi.name, {}, {}};
  for (double n : albedo_n) {
    std::vector<double> row;
    for (double t : albedo_angles) row.push_back(albedo_at(mi.id, n, t, albedo_rel_tol));
    a.table.push_back(row);
  }
  for (int i = 0; i < albedo_curve_points; ++i) {
    std::vector<double> point;
    for (double n : albedo_n) point.push_back(albedo_at(mi.id, n, albedo_curve_step_deg * i, albedo_curve_rel_tol));
    a.curve.push_back(point);
  }
  return a;
}

std::vector<albedo_model> measure_albedos() {
  std::vector<albedo_model> v;
  for (const sb::model_info& mi : sb::model_table) v.push_back(measure_albedo(mi));
  return v;
}

// albedo_<model>.dat: theta_deg, then one column per albedo_n (the data of albedo_<model>.png).
void write_albedo_dat(const fs::path& file, const albedo_model& a) {
  std::ofstream dat(file);
  dat << "theta_deg";
  for (double n : albedo_n) dat << " n=" << n;
  dat << "\n";
  for (std::size_t i = 0; i < a.curve.size(); ++i) {
    dat << albedo_curve_step_deg * static_cast<double>(i);
    for (double rho : a.curve[i]) dat << " " << format17(rho);
    dat << "\n";
  }
}

void print_albedos(std::ostream& md, const std::vector<albedo_model>& models) {
  md << "## 4. Directional albedo rho(theta_i) of the normalized models\n\n";
  for (const albedo_model& a : models) {
    md << "### " << a.name << "\n\n| n |";
    for (double t : albedo_angles) md << " " << t << " deg |";
    md << "\n" << table_rule(1 + albedo_angles.size()) << "\n";
    for (std::size_t k = 0; k < albedo_n.size(); ++k) {
      md << "| " << albedo_n[k] << " |";
      for (double rho : a.table[k]) md << " " << fmt("%.6f", rho) << " |";
      md << "\n";
    }
    md << "\n![albedo " << a.name << "](albedo_" << a.name << ".png)\n\n";
  }
}

// ---- 5. Maximum albedo over incidence, n across [0.01, 1e4]; energy violations ---------------

struct max_albedo_row {
  std::string model;
  double best = 0, best_n = 0, best_theta = 0;  // largest max albedo over the sweep, and where
  double off_lo = 0, off_hi = 0;                // n range where the maximum is off normal incidence
};
struct violation {
  std::string model, method;
  double n, theta, rho;
};
struct max_albedo_section {
  std::size_t sweep_size = 0;
  std::vector<max_albedo_row> rows;
  std::vector<violation> violations;
};

// Every method but numeric scales the accurate maximum by coef_method / coef; above 1 +
// violation_tol it is a violation.
void add_violations(const sb::model_info& mi, double n, const sb::max_albedo_result<double>& r, std::vector<violation>& out) {
  const double coef = sb::norm(mi.id, n);
  for (int k = 0; k < sb::norm_method_count; ++k) {
    const auto meth = static_cast<sb::norm_method>(k);
    if (!sb::supports(mi.id, meth) || meth == sb::norm_method::numeric) continue;
    const double rho = r.albedo * sb::normalization(mi.id, meth, n) / coef;
    if (rho > 1 + violation_tol) out.push_back({mi.name, sb::norm_method_name(meth), n, r.theta_deg, rho});
  }
}

max_albedo_row sweep_model(const sb::model_info& mi, const std::vector<double>& sweep, std::vector<violation>& violations) {
  max_albedo_row row;
  row.model = mi.name;
  for (double n : sweep) {
    const auto r = sb::max_albedo(mi.id, n, sb::norm(mi.id, n), albedo_rel_tol);
    if (r.albedo > row.best) {
      row.best = r.albedo;
      row.best_n = n;
      row.best_theta = r.theta_deg;
    }
    if (r.theta_deg > 1e-3) {
      if (row.off_lo == 0) row.off_lo = n;
      row.off_hi = n;
    }
    add_violations(mi, n, r, violations);
  }
  return row;
}

// The slowest section: one progress line per model.
max_albedo_section measure_max_albedo(std::ostream& progress) {
  const std::vector<double> sweep = log_grid(0.01, 1e4, 4);
  max_albedo_section s;
  s.sweep_size = sweep.size();
  for (const sb::model_info& mi : sb::model_table) {
    s.rows.push_back(sweep_model(mi, sweep, s.violations));
    progress << "  " << mi.name << " (" << s.rows.size() << "/" << sb::model_count << ")\n" << std::flush;
  }
  return s;
}

void print_violations(std::ostream& md, const std::vector<violation>& violations) {
  md << "\n### Energy violations (" << violations.size() << ")\n\n";
  if (violations.empty()) {
    md << "None.\n\n";
    return;
  }
  md << "| model | method | n | theta_i of max (deg) | max rho |\n|---|---|---|---|---|\n";
  for (const violation& v : violations)
    md << "| " << v.model << " | " << v.method << " | " << fmt("%g", v.n) << " | " << fmt("%.3f", v.theta) << " | "
       << fmt("%.6f", v.rho) << " |\n";
  md << "\n";
}

void print_max_albedo(std::ostream& md, const max_albedo_section& s) {
  md << "## 5. Maximum albedo over incidence, n in [0.01, 1e4] (" << s.sweep_size << " values, 4 per decade)\n\n"
     << "Maximum over theta_i in [0, 90] degrees (90: the grazing limit; 1-degree grid, then golden section to 1e-6 degree) of rho with the "
        "model's accurate normalization; other methods scale it by coef_method / coef.\n\n"
     << "| model | max rho (accurate coef) | at n | at theta_i (deg) | incidence of max != 0 for n in |\n|---|---|---|---|---|\n";
  for (const max_albedo_row& r : s.rows)
    md << "| " << r.model << " | " << fmt("%.12f", r.best) << " | " << r.best_n << " | " << fmt("%.4f", r.best_theta)
       << " | " << (r.off_hi > 0 ? fmt("%g", r.off_lo) + " .. " + fmt("%g", r.off_hi) : std::string("never")) << " |\n";
  print_violations(md, s.violations);
}

// ---- 6. Reciprocity ----------------------------------------------------------------------------

const std::vector<double> reciprocity_n = {1.0, 100.0, 1e4};

struct reciprocity_row {
  const char* model;
  std::vector<double> residuals;  // one per reciprocity_n
};
struct reciprocity_section {
  std::vector<reciprocity_row> rows;
  double worst = 0;
};

reciprocity_section measure_reciprocity() {
  reciprocity_section s;
  for (const sb::model_info& mi : sb::model_table) {
    reciprocity_row row{mi.name, {}};
    for (double n : reciprocity_n) {
      const double r = reciprocity_residual(mi.id, n, sb::norm(mi.id, n));
      s.worst = std::max(s.worst, r);
      row.residuals.push_back(r);
    }
    s.rows.push_back(row);
  }
  return s;
}

void print_reciprocity(std::ostream& md, const reciprocity_section& s) {
  md << "## 6. Reciprocity f(L, V) = f(V, L)\n\n"
     << reciprocity_pairs << " seeded random direction pairs per model and n; max relative residual.\n\n"
     << "| model | n=1 | n=100 | n=1e4 |\n|---|---|---|---|\n";
  for (const reciprocity_row& row : s.rows) {
    md << "| " << row.model << " |";
    for (double r : row.residuals) md << " " << e3(r) << " |";
    md << "\n";
  }
  md << "\n";
}

// ---- 7. Sampling efficiency --------------------------------------------------------------------

struct efficiency_cell {
  double brdf;    // relative std per sample with the library's sampling
  double cosine;  // the same with cosine-weighted hemisphere sampling
};
struct efficiency_row {
  const char* model;
  double theta_deg;
  std::vector<efficiency_cell> cells;  // one per efficiency_n
};
struct efficiency_section {
  std::vector<efficiency_row> rows;
  double worst = 0;    // largest brdf relative std
  double seconds = 0;  // time of the measurement (printed in the summary only)
};

efficiency_section measure_efficiency() {
  const auto start = std::chrono::steady_clock::now();
  efficiency_section s;
  std::uint64_t seed = efficiency_seed;  // one seed per estimate, in table order
  for (const sb::model_info& mi : sb::model_table)
    for (double deg : efficiency_angles) {
      const double ti = deg * sb::pi_v<double> / 180;
      efficiency_row row{mi.name, deg, {}};
      for (double n : efficiency_n) {
        const auto e = sb::sampling_efficiency(mi.id, n, ti, efficiency_samples, seed++);
        const double c = cosine_relative_std(mi.id, n, ti, efficiency_samples, seed++);
        s.worst = std::max(s.worst, e.relative_std);
        row.cells.push_back({e.relative_std, c});
      }
      s.rows.push_back(row);
    }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

void print_efficiency(std::ostream& md, const efficiency_section& s) {
  md << "## 7. Sampling efficiency\n\n"
     << "Relative standard deviation per sample (std / mean of one sample's weight f N.L / pdf) of the white-furnace "
        "estimate of rho(theta_i), "
     << efficiency_samples << " seeded samples each: `brdf` is the library's sampling (sampling.hpp), `cos` cosine-"
        "weighted hemisphere sampling. A value s means (100 s)^2 samples for a 1% estimate; the exact inversion of the "
        "lobe would leave only the N.L factor (docs/sampling.md).\n\n"
     << "| model | theta_i |";
  for (double n : efficiency_n) md << " n=" << n << " brdf | n=" << n << " cos |";
  md << "\n" << table_rule(2 + 2 * efficiency_n.size()) << "\n";
  for (const efficiency_row& row : s.rows) {
    md << "| " << row.model << " | " << row.theta_deg << " |";
    for (const efficiency_cell& c : row.cells) md << " " << fmt("%.3f", c.brdf) << " | " << fmt("%.3f", c.cosine) << " |";
    md << "\n";
  }
  md << "\nLargest relative standard deviation with the library's sampling: " << fmt("%.3f", s.worst) << ".\n\n";
}

// ---- 8. Energy thresholds ---------------------------------------------------------------------

// The search range: section 5's sweep widened down to 1e-3 (the small-n gains) and up to 1e4.
constexpr double threshold_n_lo = 1e-3, threshold_n_hi = 1e4;
// The maximum albedo is also shown at n* (1 -+ this) on the gaining side: the size of the gain just
// past the threshold (10^4 times the search's width, so clearly on that side).
constexpr double threshold_past_step = 1e-3;

// The plot of a found threshold: rho(theta_i) at n* times these, 0.5-degree steps over [0, 90].
const std::vector<double> threshold_curve_factors = {0.9, 1.0, 1.1};
constexpr int threshold_curve_points = 181;
constexpr double threshold_curve_step_deg = 0.5;

struct threshold_row {
  const char* model;
  const char* method;
  sb::energy_threshold_result<double> t;
  sb::max_albedo_result<double> past;      // found: the maximum at n* (1 -+ threshold_past_step)
  std::vector<std::vector<double>> curve;  // found: [curve point][threshold_curve_factors]
};

// rho over incidence at n* times each factor, 90 degrees as the grazing limit (what the plot shows:
// the curve at n* touches 1 where the gain starts).
std::vector<std::vector<double>> threshold_curve(const sb::model_info& mi, sb::norm_method meth, double n_star) {
  std::vector<std::vector<double>> curve;
  for (int i = 0; i < threshold_curve_points; ++i) {
    std::vector<double> point;
    const double theta_deg = threshold_curve_step_deg * static_cast<double>(i);
    for (double f : threshold_curve_factors) {
      const double n = n_star * f, coef = sb::normalization(mi.id, meth, n);
      point.push_back(sb::detail::albedo_at_deg(mi.id, n, coef, theta_deg, albedo_curve_rel_tol).value);
    }
    curve.push_back(point);
  }
  return curve;
}
struct threshold_section {
  std::vector<threshold_row> rows;
  double seconds = 0;  // time of the searches (printed in the summary only)
};

// The threshold of one (model, method), and the maximum albedo just past it.
threshold_row measure_threshold(const sb::model_info& mi, sb::norm_method meth) {
  threshold_row row{mi.name, sb::norm_method_name(meth),
                    sb::energy_threshold(mi.id, meth, threshold_n_lo, threshold_n_hi), {}, {}};
  if (row.t.outcome == sb::threshold_outcome::found) {
    const double n = row.t.n * (row.t.gains_below ? 1 - threshold_past_step : 1 + threshold_past_step);
    row.past = sb::max_albedo(mi.id, n, sb::normalization(mi.id, meth, n), albedo_rel_tol);
    row.curve = threshold_curve(mi, meth, row.t.n);
  }
  return row;
}

// The accurate method of every model: the other methods' normal-incidence errors change sign many times
// (the fast fits are minimax), so their crossings say nothing new (section 5 lists their violations).
threshold_section measure_thresholds(std::ostream& progress) {
  const auto start = std::chrono::steady_clock::now();
  threshold_section s;
  for (const sb::model_info& mi : sb::model_table) {
    s.rows.push_back(measure_threshold(mi, mi.default_method));
    progress << "  " << mi.name << " (" << s.rows.size() << "/" << sb::model_count << ")\n" << std::flush;
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

std::string threshold_cell(const sb::energy_threshold_result<double>& t) {
  const std::string range = "[" + fmt("%g", t.n_lo) + ", " + fmt("%g", t.n_hi) + "]";
  switch (t.outcome) {
    case sb::threshold_outcome::found: return fmt("%.4g", t.n);
    case sb::threshold_outcome::never_gains: return "none in " + range;
    case sb::threshold_outcome::gains_everywhere: return "gains everywhere in " + range;
  }
  return "?";
}

void print_threshold_row(std::ostream& md, const threshold_row& r) {
  const bool found = r.t.outcome == sb::threshold_outcome::found;
  md << "| " << r.model << " | " << r.method << " | " << threshold_cell(r.t) << " | "
     << (found ? (r.t.gains_below ? "below n*" : "above n*") : "") << " | " << (found ? fmt("%.1f", r.t.theta_deg) : "")
     << " | " << (found ? "1 + " + fmt("%.2e", r.past.albedo - 1) + " at " + fmt("%.1f", r.past.theta_deg) + " deg"
                        : "")
     << " |\n";
}

void print_thresholds(std::ostream& md, const threshold_section& s) {
  md << "## 8. Energy thresholds\n\n"
     << "n* is where the maximum albedo over incidence crosses 1, found by bisection on log n (to 1e-7 relative) "
        "inside the bracket of a scan of " << fmt("%g", threshold_n_lo) << " .. " << fmt("%g", threshold_n_hi)
     << " at 2 points per decade; the maximum over incidence by a 1-degree scan of [0, 90] (90 as the grazing "
        "limit) and golden section. The sign tested is that of (rho - 1) / (1 - cos theta_i), whose limit at normal "
        "incidence is the albedo's curvature there (energy_threshold.hpp). theta_i is where the albedo first exceeds 1 "
        "as n crosses n* (0: the gain grows out of normal incidence); the last column is the maximum albedo at n* (1 "
        "-+ " << fmt("%g", threshold_past_step) << ") on the gaining side. Each model with its accurate normalization; "
        "`schlickbrdf threshold --model M --method X` searches any other.\n\n"
     << "| model | method | n* | gains | theta_i of the first gain (deg) | max albedo just past n* |\n"
     << table_rule(6) << "\n";
  for (const threshold_row& r : s.rows) print_threshold_row(md, r);
  md << "\n";
  for (const threshold_row& r : s.rows)
    if (!r.curve.empty()) md << "![threshold " << r.model << "](threshold_" << r.model << ".png)\n\n";
}

// threshold_<model>.dat: theta_deg, then rho at n* times each factor (the data of threshold_<model>.png).
void write_threshold_dat(const fs::path& file, const threshold_row& r) {
  std::ofstream dat(file);
  dat << "theta_deg";
  for (double f : threshold_curve_factors) dat << " n=" << fmt("%.4g", r.t.n * f);
  dat << "\n";
  for (std::size_t i = 0; i < r.curve.size(); ++i) {
    dat << threshold_curve_step_deg * static_cast<double>(i);
    for (double rho : r.curve[i]) dat << " " << format17(rho);
    dat << "\n";
  }
}

// ---- The whole report --------------------------------------------------------------------------

struct report_data {
  paper_table_section paper;
  error_curve_section curve;
  std::vector<energy_row> energy;
  std::vector<albedo_model> albedo;
  max_albedo_section max_albedo;
  reciprocity_section reciprocity;
  efficiency_section efficiency;
  threshold_section thresholds;
  fidelity_section fidelity;
  conversion_section conversions;
  energy_forms_section forms;
};

report_data measure_all(std::ostream& progress) {
  stage_counter stage(progress);
  report_data r;
  stage.next("paper table");
  r.paper = measure_paper_table();
  stage.next("error curve of the fit and of the exact normalization");
  r.curve = measure_error_curve();
  stage.next("energy of every model and method");
  r.energy = measure_energy();
  stage.next("directional albedo over incidence");
  r.albedo = measure_albedos();
  stage.next("maximum albedo over incidence for n in [0.01, 1e4]");
  r.max_albedo = measure_max_albedo(progress);
  stage.next("reciprocity");
  r.reciprocity = measure_reciprocity();
  stage.next("sampling efficiency");
  r.efficiency = measure_efficiency();
  stage.next("energy thresholds");
  r.thresholds = measure_thresholds(progress);
  stage.next("fidelity of every lobe to Phong");
  r.fidelity = measure_fidelity();
  stage.next("parameter conversions");
  r.conversions = measure_conversions();
  stage.next("energy forms");
  r.forms = measure_energy_forms();
  return r;
}

std::string markdown(const report_data& r) {
  std::ostringstream md;
  md << "# schlickbrdf report\n\n"
     << "Generated by `schlickbrdf report`. Albedo integrals to " << e3(albedo_rel_tol)
     << " relative (adaptive Gauss-Kronrod G7/K15). Energy violation: maximum albedo over incidence above 1 + "
     << e3(violation_tol) << ".\n\n";
  print_paper_table(md, r.paper);
  print_error_curve(md, r.curve);
  print_energy(md, r.energy);
  print_albedos(md, r.albedo);
  print_max_albedo(md, r.max_albedo);
  print_reciprocity(md, r.reciprocity);
  print_efficiency(md, r.efficiency);
  print_thresholds(md, r.thresholds);
  print_fidelity_markdown(md, r.fidelity);
  print_conversions_markdown(md, r.conversions);
  print_energy_forms_markdown(md, r.forms);
  return md.str();
}

// report.md and the .dat files; sections 9 and 10 write their gnuplot scripts with their data,
// into `scripts`. Empty, or the reason it failed.
std::string write_files(const fs::path& dir, const report_data& r, std::vector<std::string>& scripts) {
  write_error_curve_dat(dir / "coef_error.dat", r.curve);
  scripts = write_fidelity_plot_files(dir.string(), r.fidelity);
  scripts.push_back(write_conversion_plot_files(dir.string(), r.conversions));
  for (const std::string& script : write_energy_forms_plot_files(dir.string(), r.forms)) scripts.push_back(script);
  for (const albedo_model& a : r.albedo) write_albedo_dat(dir / ("albedo_" + a.name + ".dat"), a);
  for (const threshold_row& t : r.thresholds.rows)
    if (!t.curve.empty()) write_threshold_dat(dir / ("threshold_" + std::string(t.model) + ".dat"), t);
  std::ofstream report(dir / "report.md");
  report << markdown(r);
  report.close();
  if (!report) return "cannot write " + (dir / "report.md").string();
  return {};
}

void write_coef_error_script(const fs::path& dir) {
  std::ofstream gp(dir / "coef_error.gp");
  gp << "set terminal pngcairo size 900,560\nset output '" << (dir / "coef_error.png").string() << "'\n"
     << "set logscale xy\nset format y '10^{%L}'\nset xlabel 'n'\nset ylabel '|coef * E(n) - 1|'\n"
     << "set title 'Normal-incidence energy error of the modified Schlick normalization'\nset grid\n"
     << "set key top right\n"
     << "plot '" << (dir / "coef_error.dat").string() << "' using 1:2 with lines lw 2 title 'paper fit', \\\n"
     << "     '' using 1:3 with points pt 7 ps 0.5 title 'exact closed form vs quadrature'\n";
}

fs::path write_albedo_script(const fs::path& dir, const std::string& name) {
  const fs::path gpfile = dir / ("albedo_" + name + ".gp");
  std::ofstream gp(gpfile);
  gp << "set terminal pngcairo size 720,480\nset output '" << (dir / ("albedo_" + name + ".png")).string() << "'\n"
     << "set xlabel 'theta_i (degrees)'\nset ylabel 'directional albedo'\nset xrange [0:90]\nset yrange [0:*]\n"
     << "set title '" << name << " (normalized at normal incidence)' noenhanced\nset grid\nset key bottom left\n"
     << "plot for [k=2:" << albedo_n.size() + 1 << "] '" << (dir / ("albedo_" + name + ".dat")).string()
     << "' using 1:k with lines lw 2 title columnhead(k)\n";
  return gpfile;
}

// rho over incidence around n*, with the line rho = 1 the curve at n* touches.
fs::path write_threshold_script(const fs::path& dir, const std::string& name) {
  const fs::path gpfile = dir / ("threshold_" + name + ".gp");
  std::ofstream gp(gpfile);
  gp << "set terminal pngcairo size 720,480\nset output '" << (dir / ("threshold_" + name + ".png")).string() << "'\n"
     << "set xlabel 'theta_i (degrees)'\nset ylabel 'directional albedo'\nset xrange [0:90]\n"
     << "set title '" << name << " around its energy threshold n*' noenhanced\nset grid\nset key bottom left\n"
     << "plot for [k=2:" << threshold_curve_factors.size() + 1 << "] '"
     << (dir / ("threshold_" + name + ".dat")).string() << "' using 1:k with lines lw 2 title columnhead(k), 1 with lines dt 2 lc rgb 'black' title 'albedo 1'\n";
  return gpfile;
}

// The gnuplot scripts and PNGs, stopping at the first failure; empty, or the reason.
std::string write_plots(const fs::path& dir, const report_data& r, const std::vector<std::string>& scripts) {
  write_coef_error_script(dir);
  std::string why = run_gnuplot(dir / "coef_error.gp");
  for (const sb::model_info& mi : sb::model_table) {
    if (!why.empty()) break;
    why = run_gnuplot(write_albedo_script(dir, mi.name));
  }
  for (const threshold_row& t : r.thresholds.rows)
    if (why.empty() && !t.curve.empty()) why = run_gnuplot(write_threshold_script(dir, t.model));
  for (const std::string& script : scripts) {
    if (!why.empty()) break;
    why = run_gnuplot(script);
  }
  return why;
}

// "modified_schlick n* = 0.08984, ...": the thresholds found.
std::string threshold_summary(const threshold_section& s) {
  std::string text;
  for (const threshold_row& r : s.rows) {
    if (r.t.outcome != sb::threshold_outcome::found) continue;
    text += (text.empty() ? "" : ", ") + std::string(r.model) + " n* = " + fmt("%.4g", r.t.n);
  }
  return text.empty() ? "none" : text;
}

void print_summary(std::ostream& out, const fs::path& dir, const report_data& r) {
  out << "report: " << (dir / "report.md").string() << "\n"
      << "paper table: " << r.paper.reproduced << "/" << r.paper.rows.size() << " values reproduced by the exact coef\n"
      << "paper fit: max energy error on [2,1000] " << e3(r.curve.worst_fit) << " at n = " << r.curve.worst_fit_n
      << "; " << fmt("%+.4f", r.curve.at1) << " at n = 1\n"
      << "exact normalization vs quadrature: max " << e3(r.curve.worst_exact) << " on [1,1000]\n"
      << "energy violations (max albedo > 1 + " << e3(violation_tol) << "): " << r.max_albedo.violations.size() << "\n"
      << "reciprocity: max relative residual " << e3(r.reciprocity.worst) << "\n"
      << "sampling efficiency: max relative std per sample " << fmt("%.3f", r.efficiency.worst) << " ("
      << fmt("%.2f", r.efficiency.seconds) << " s)\n"
      << "energy thresholds: " << threshold_summary(r.thresholds) << " (" << fmt("%.2f", r.thresholds.seconds) << " s)\n";
  for (const fidelity_claim& c : r.fidelity.claims) out << "claim: " << c.claim << ": " << c.verdict << " (" << c.number << ")\n";
  out << "conversions: largest round-trip error " << e3(r.conversions.worst_round_trip) << "\n"
      << "energy forms: compensated conserving max |albedo - 1| " << e3(r.forms.worst_compensated) << " ("
      << fmt("%.2f", r.forms.seconds) << " s)\n";
}

// The output folder exists and, with plots, gnuplot is there; empty, or the reason.
std::string check_output(const fs::path& dir, bool plots) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create directory '" + dir.string() + "': " + ec.message();
  if (plots && !have_gnuplot()) return "gnuplot not found (install gnuplot-nox, or pass --no-plots)";
  return {};
}

// Measures, writes and summarizes; empty, or the reason it stopped.
std::string run_report(const report_options& options, std::ostream& out, std::ostream& progress) {
  const fs::path dir(options.out_dir);
  if (std::string why = check_output(dir, options.plots); !why.empty()) return why;
  const report_data r = measure_all(progress);
  std::vector<std::string> scripts;
  if (std::string why = write_files(dir, r, scripts); !why.empty()) return why;
  if (options.plots)
    if (std::string why = write_plots(dir, r, scripts); !why.empty()) return why;
  print_summary(out, dir, r);
  return {};
}

}  // namespace

int write_report(const report_options& options, std::ostream& out, std::ostream& progress,
                 std::ostream& err) {
  const std::string why = run_report(options, out, progress);
  if (why.empty()) return 0;
  err << "schlickbrdf: " << why << "\n";
  return exit_failure;
}

}  // namespace schlickbrdf_cli
