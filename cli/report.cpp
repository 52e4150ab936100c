// `schlickbrdf report`: the paper's table and error curve next to the exact normalization,
// then energy, albedo, maximum albedo, reciprocity and sampling efficiency of every model.
// Markdown + gnuplot PNGs.
#include "report.hpp"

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

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}
std::string g17(double x) { return fmt("%.17g", x); }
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

}  // namespace

int write_report(const report_options& options, std::ostream& out, std::ostream& progress,
                 std::ostream& err) {
  const fs::path dir(options.out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    err << "schlickbrdf: cannot create directory '" << dir.string() << "': " << ec.message() << "\n";
    return exit_failure;
  }
  if (options.plots && !have_gnuplot()) {
    err << "schlickbrdf: gnuplot not found (install gnuplot-nox, or pass --no-plots)\n";
    return exit_failure;
  }
  std::ostringstream md;
  int step = 0;
  const int steps = 7;
  auto stage = [&](const std::string& what) { progress << "[" << ++step << "/" << steps << "] " << what << "\n" << std::flush; };

  md << "# schlickbrdf report\n\n"
     << "Generated by `schlickbrdf report`. Albedo integrals to " << e3(albedo_rel_tol)
     << " relative (adaptive Gauss-Kronrod G7/K15). Energy violation: maximum albedo over incidence above 1 + "
     << e3(violation_tol) << ".\n\n";

  // 1. The paper's table.
  stage("paper table");
  md << "## 1. The paper's coefficient table (its Fig. 2) and fit\n\n"
     << "| n | paper table | exact coef (ours) | exact rounds to table | paper fit | fit energy error coef_fit/coef_exact - 1 |\n"
     << "|---|---|---|---|---|---|\n";
  int reproduced = 0;
  for (const paper_row& row : paper_table) {
    double exact = sb::modified_schlick_norm(row.n);
    double fit = sb::modified_schlick_norm_paper(row.n);
    bool ok = std::fabs(std::round(exact * 1000) / 1000 - row.coef) < 1e-9;
    reproduced += ok;
    md << "| " << row.n << " | " << fmt("%.3f", row.coef) << " | " << g17(exact) << " | " << (ok ? "yes" : "NO")
       << " | " << fmt("%.6f", fit) << " | " << fmt("%+.4e", fit / exact - 1) << " |\n";
  }
  md << "\n" << reproduced << " of " << std::size(paper_table) << " table values reproduced.\n\n";

  // 2. The error curve: fit vs exact, and the exact normalization checked by quadrature.
  stage("error curve of the fit and of the exact normalization");
  // 40 points per decade on [1, 1000], plus n = 2 where the paper locates its maximum.
  std::vector<double> curve_n = log_grid(1, 1000, 40);
  curve_n.push_back(2);
  std::sort(curve_n.begin(), curve_n.end());
  std::ofstream curve(dir / "coef_error.dat");
  curve << "# n  |fit energy error|  |exact energy error vs quadrature|\n";
  double worst_fit = 0, worst_fit_n = 0, worst_exact = 0;
  for (double n : curve_n) {
    double fit_err = sb::energy_error(sb::model::modified_schlick, sb::norm_method::paper, n);
    long double e_num = sb::numeric_energy<long double>(sb::model::modified_schlick, n).value;
    double exact_err = std::fabs(static_cast<double>(sb::modified_schlick_norm(n) * e_num - 1));
    curve << g17(n) << " " << g17(std::fabs(fit_err)) << " " << g17(std::max(exact_err, 1e-17)) << "\n";
    if (n >= 2 && std::fabs(fit_err) > worst_fit) {
      worst_fit = std::fabs(fit_err);
      worst_fit_n = n;
    }
    worst_exact = std::max(worst_exact, exact_err);
  }
  curve.close();
  double at1 = sb::energy_error(sb::model::modified_schlick, sb::norm_method::paper, 1.0);
  double at125 = sb::energy_error(sb::model::modified_schlick, sb::norm_method::paper, 1.25);
  double limit = sb::energy_error(sb::model::modified_schlick, sb::norm_method::paper, 1e8);
  md << "## 2. Energy error of the fit (the paper's Fig. 6) and of the exact normalization\n\n"
     << "Energy error = coef * 2 pi * Int(n) - 1 at normal incidence.\n\n"
     << "| quantity | measured | paper |\n|---|---|---|\n"
     << "| max abs error of the fit on [2, 1000] | " << e3(worst_fit) << " at n = " << worst_fit_n << " | 4.2e-2 |\n"
     << "| fit error at n = 1 | " << fmt("%+.4e", at1) << " | 14.7% |\n"
     << "| fit error at n = 1.25 | " << fmt("%+.4e", at125) << " | |\n"
     << "| fit error at n = 1e8 (slope 0.125 vs 1/(2.56 pi)) | " << fmt("%+.4e", limit) << " | |\n"
     << "| exact normalization vs quadrature, max on [1, 1000] | " << e3(worst_exact) << " | |\n\n"
     << "Where the fit's error is positive it reflects more energy than it receives.\n\n"
     << "![coef error](coef_error.png)\n\n";

  // 3. Energy per method.
  stage("energy of every model and method");
  md << "## 3. Normal-incidence energy per model and method\n\n"
     << "Signed error coef_method * E(n) - 1 with E(n) by adaptive quadrature in long double (tolerance 1e-13), "
        "so the closed forms are checked, not assumed.\n\n"
     << "| model | method |";
  for (double n : table_n) md << " n=" << n << " |";
  md << "\n|---|---|";
  for (size_t i = 0; i < table_n.size(); ++i) md << "---|";
  md << "\n";
  for (const sb::model_info& mi : sb::model_table) {
    for (int k = 0; k < sb::norm_method_count; ++k) {
      auto meth = static_cast<sb::norm_method>(k);
      if (!sb::supports(mi.id, meth)) continue;
      md << "| " << mi.name << " | " << sb::norm_method_name(meth) << " |";
      for (double n : table_n) {
        long double coef = meth == sb::norm_method::numeric ? sb::normalization<long double>(mi.id, meth, n)
                                                             : sb::normalization<double>(mi.id, meth, n);
        double e = static_cast<double>(coef * sb::numeric_energy<long double>(mi.id, n).value - 1);
        md << " " << fmt("%+.2e", e) << " |";
      }
      md << "\n";
    }
  }
  md << "\n";

  // 4. Directional albedo over incidence.
  stage("directional albedo over incidence");
  md << "## 4. Directional albedo rho(theta_i) of the normalized models\n\n";
  // n = 0.1 shows the small-n energy gain of the modified Schlick lobes (section 5).
  const std::vector<double> albedo_n = {0.1, 1, 10, 100, 1000};
  for (const sb::model_info& mi : sb::model_table) {
    md << "### " << mi.name << "\n\n| n |";
    for (double t : albedo_angles) md << " " << t << " deg |";
    md << "\n|---|";
    for (size_t i = 0; i < albedo_angles.size(); ++i) md << "---|";
    md << "\n";
    std::ofstream dat(dir / ("albedo_" + std::string(mi.name) + ".dat"));
    dat << "theta_deg";
    for (double n : albedo_n) dat << " n=" << n;
    dat << "\n";
    for (double n : albedo_n) {
      double coef = sb::norm(mi.id, n);
      md << "| " << n << " |";
      for (double t : albedo_angles) {
        auto r = sb::directional_albedo(mi.id, n, coef, t * sb::pi_v<double> / 180, albedo_rel_tol);
        md << " " << fmt("%.6f", r.value) << " |";
      }
      md << "\n";
    }
    for (int i = 0; i <= 179; ++i) {
      double t = 0.5 * i;
      dat << t;
      for (double n : albedo_n) {
        double coef = sb::norm(mi.id, n);
        dat << " " << g17(sb::directional_albedo(mi.id, n, coef, t * sb::pi_v<double> / 180, 1e-8).value);
      }
      dat << "\n";
    }
    md << "\n![albedo " << mi.name << "](albedo_" << mi.name << ".png)\n\n";
  }

  // 5. Maximum albedo over incidence, n across [0.01, 1e4]; energy violations.
  stage("maximum albedo over incidence for n in [0.01, 1e4]");
  std::vector<double> sweep = log_grid(0.01, 1e4, 4);
  md << "## 5. Maximum albedo over incidence, n in [0.01, 1e4] (" << sweep.size() << " values, 4 per decade)\n\n"
     << "Maximum over theta_i in [0, 90) degrees (1-degree grid, then golden-section to 1e-6 degree) of rho with the "
        "model's accurate normalization; other methods scale it by coef_method / coef.\n\n"
     << "| model | max rho (accurate coef) | at n | at theta_i (deg) | incidence of max != 0 for n in |\n|---|---|---|---|---|\n";
  struct violation {
    std::string model, method;
    double n, theta, rho;
  };
  std::vector<violation> violations;
  int sweep_done = 0;
  for (const sb::model_info& mi : sb::model_table) {
    double best = 0, best_n = 0, best_theta = 0;
    double off_lo = 0, off_hi = 0;
    for (double n : sweep) {
      double coef = sb::norm(mi.id, n);
      auto r = sb::max_albedo(mi.id, n, coef, albedo_rel_tol);
      if (r.albedo > best) {
        best = r.albedo;
        best_n = n;
        best_theta = r.theta_deg;
      }
      if (r.theta_deg > 1e-3) {
        if (off_lo == 0) off_lo = n;
        off_hi = n;
      }
      for (int k = 0; k < sb::norm_method_count; ++k) {
        auto meth = static_cast<sb::norm_method>(k);
        if (!sb::supports(mi.id, meth) || meth == sb::norm_method::numeric) continue;
        double rho = r.albedo * sb::normalization(mi.id, meth, n) / coef;
        if (rho > 1 + violation_tol) violations.push_back({mi.name, sb::norm_method_name(meth), n, r.theta_deg, rho});
      }
    }
    progress << "  " << mi.name << " (" << ++sweep_done << "/" << sb::model_count << ")\n" << std::flush;
    md << "| " << mi.name << " | " << fmt("%.12f", best) << " | " << best_n << " | " << fmt("%.4f", best_theta)
       << " | " << (off_hi > 0 ? fmt("%g", off_lo) + " .. " + fmt("%g", off_hi) : std::string("never")) << " |\n";
  }
  md << "\n### Energy violations (" << violations.size() << ")\n\n";
  if (violations.empty()) {
    md << "None.\n\n";
  } else {
    md << "| model | method | n | theta_i of max (deg) | max rho |\n|---|---|---|---|---|\n";
    for (const violation& v : violations)
      md << "| " << v.model << " | " << v.method << " | " << fmt("%g", v.n) << " | " << fmt("%.3f", v.theta) << " | "
         << fmt("%.6f", v.rho) << " |\n";
    md << "\n";
  }

  // 6. Reciprocity.
  stage("reciprocity");
  md << "## 6. Reciprocity f(L, V) = f(V, L)\n\n"
     << reciprocity_pairs << " seeded random direction pairs per model and n; max relative residual.\n\n"
     << "| model | n=1 | n=100 | n=1e4 |\n|---|---|---|---|\n";
  double worst_recip = 0;
  for (const sb::model_info& mi : sb::model_table) {
    md << "| " << mi.name << " |";
    for (double n : {1.0, 100.0, 1e4}) {
      double r = reciprocity_residual(mi.id, n, sb::norm(mi.id, n));
      worst_recip = std::max(worst_recip, r);
      md << " " << e3(r) << " |";
    }
    md << "\n";
  }
  md << "\n";

  // 7. Sampling efficiency.
  stage("sampling efficiency");
  const auto efficiency_start = std::chrono::steady_clock::now();
  md << "## 7. Sampling efficiency\n\n"
     << "Relative standard deviation per sample (std / mean of one sample's weight f N.L / pdf) of the white-furnace "
        "estimate of rho(theta_i), "
     << efficiency_samples << " seeded samples each: `brdf` is the library's sampling (sampling.hpp), `cos` cosine-"
        "weighted hemisphere sampling. A value s means (100 s)^2 samples for a 1% estimate; the exact inversion of the "
        "lobe would leave only the N.L factor (docs/sampling.md).\n\n"
     << "| model | theta_i |";
  for (double n : efficiency_n) md << " n=" << n << " brdf | n=" << n << " cos |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < efficiency_n.size(); ++k) md << "---|---|";
  md << "\n";
  double worst_efficiency = 0;
  std::uint64_t seed = efficiency_seed;
  for (const sb::model_info& mi : sb::model_table) {
    for (double deg : efficiency_angles) {
      const double ti = deg * sb::pi_v<double> / 180;
      md << "| " << mi.name << " | " << deg << " |";
      for (double n : efficiency_n) {
        auto e = sb::sampling_efficiency(mi.id, n, ti, efficiency_samples, seed++);
        double c = cosine_relative_std(mi.id, n, ti, efficiency_samples, seed++);
        worst_efficiency = std::max(worst_efficiency, e.relative_std);
        md << " " << fmt("%.3f", e.relative_std) << " | " << fmt("%.3f", c) << " |";
      }
      md << "\n";
    }
  }
  const double efficiency_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - efficiency_start).count();
  md << "\nLargest relative standard deviation with the library's sampling: " << fmt("%.3f", worst_efficiency)
     << ".\n\n";

  std::ofstream report(dir / "report.md");
  report << md.str();
  report.close();
  if (!report) {
    err << "schlickbrdf: cannot write " << (dir / "report.md").string() << "\n";
    return exit_failure;
  }

  if (options.plots) {
    {
      std::ofstream gp(dir / "coef_error.gp");
      gp << "set terminal pngcairo size 900,560\nset output '" << (dir / "coef_error.png").string() << "'\n"
         << "set logscale xy\nset format y '10^{%L}'\nset xlabel 'n'\nset ylabel '|coef * E(n) - 1|'\n"
         << "set title 'Normal-incidence energy error of the modified Schlick normalization'\nset grid\n"
         << "set key top right\n"
         << "plot '" << (dir / "coef_error.dat").string() << "' using 1:2 with lines lw 2 title 'paper fit', \\\n"
         << "     '' using 1:3 with points pt 7 ps 0.5 title 'exact closed form vs quadrature'\n";
    }
    std::string why = run_gnuplot(dir / "coef_error.gp");
    for (const sb::model_info& mi : sb::model_table) {
      if (!why.empty()) break;
      std::string name = mi.name;
      fs::path gpfile = dir / ("albedo_" + name + ".gp");
      std::ofstream gp(gpfile);
      gp << "set terminal pngcairo size 720,480\nset output '" << (dir / ("albedo_" + name + ".png")).string() << "'\n"
         << "set xlabel 'theta_i (degrees)'\nset ylabel 'directional albedo'\nset xrange [0:90]\nset yrange [0:*]\n"
         << "set title '" << name << " (normalized at normal incidence)' noenhanced\nset grid\nset key bottom left\n"
         << "plot for [k=2:" << albedo_n.size() + 1 << "] '" << (dir / ("albedo_" + name + ".dat")).string()
         << "' using 1:k with lines lw 2 title columnhead(k)\n";
      gp.close();
      why = run_gnuplot(gpfile);
    }
    if (!why.empty()) {
      err << "schlickbrdf: " << why << "\n";
      return exit_failure;
    }
  }

  out << "report: " << (dir / "report.md").string() << "\n"
      << "paper table: " << reproduced << "/" << std::size(paper_table) << " values reproduced by the exact coef\n"
      << "paper fit: max energy error on [2,1000] " << e3(worst_fit) << " at n = " << worst_fit_n
      << "; " << fmt("%+.4f", at1) << " at n = 1\n"
      << "exact normalization vs quadrature: max " << e3(worst_exact) << " on [1,1000]\n"
      << "energy violations (max albedo > 1 + " << e3(violation_tol) << "): " << violations.size() << "\n"
      << "reciprocity: max relative residual " << e3(worst_recip) << "\n"
      << "sampling efficiency: max relative std per sample " << fmt("%.3f", worst_efficiency) << " ("
      << fmt("%.2f", efficiency_seconds) << " s)\n";
  return 0;
}

}  // namespace schlickbrdf_cli
