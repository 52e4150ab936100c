// Fidelity to Phong (fidelity.hpp): the metrics of every approximating lobe against cos^n at the
// usual and at the best-matching parameter, the paper's claims judged on them, and their text,
// JSON, Markdown and plot forms.
#include "fidelity.hpp"
#include "format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include <schlickbrdf/schlickbrdf.hpp>
#include <schlickbrdf/conversion.hpp>

namespace schlickbrdf_cli {
namespace sb = schlickbrdf;

namespace {

// Phong's exponents of the table (the report's sphere grid).
const std::vector<double> fidelity_n = {2, 10, 50, 250, 1000};
// Steps of the theta grid on [0, theta at cos^n = 0.01] where the maximum errors are taken: the
// error ratio is smooth, so 4000 steps find its maximum to about 1e-6 of its value.
constexpr int error_grid_steps = 4000;
// Bisection steps for the half width at half maximum on [0, pi/2]: 2^-80 is below double rounding.
constexpr int hwhm_bisections = 80;
// Energies (normalization, fraction outside the contour) to 1e-12 relative, far below the
// 4 digits printed; intervals as many as the peaked lobes of n = 4000 need.
constexpr double energy_rel_tol = 1e-12;
constexpr int energy_max_intervals = 600;
// The two contours of cos^n: the highlight core (half maximum) and the visible highlight (1%).
constexpr double core_level = 0.5;
constexpr double visible_level = 0.01;
// Points per curve in the plots.
constexpr int plot_points = 400;

double same_n(double n) { return n; }
// Blinn-Phong's usual rule: cos^(4n)(theta/2) ~ cos^n(theta) to second order in theta.
double four_n(double n) { return 4 * n; }
// Walter et al. 2007's correspondence e = 2 / alpha^2 - 2 is for the exponent e of a Phong
// distribution of microfacet normals, i.e. of N.H: Blinn-Phong's, 4n for Phong's n.
double walter_alpha(double n) { return std::sqrt(2 / (4 * n + 2)); }
// Widths in 1 - mu of the highlight: 1 / n for the lobes, alpha^2 for GGX (conversion.hpp).
double inverse_width(double p) { return 1 / p; }
double alpha_width(double a) { return a * a; }

double half_u(double mu) { return sb::half_cosine(1.0, mu, mu); }

// The rows. Each approximating lobe is one entry: name, shape at normal incidence, usual
// parameter for Phong's n, width, search range, and how it is normalized.
const std::vector<fidelity_lobe> lobe_rows = {
    {"modified_schlick", [](double mu, double p) { return sb::modified_schlick_lobe(mu, p); }, same_n, inverse_width,
     sb::specularity_min<double>, sb::specularity_max<double>, false, false},
    {"schlick", [](double mu, double p) { return sb::schlick_lobe(mu, p); }, same_n, inverse_width,
     sb::specularity_min<double>, sb::specularity_max<double>, false, false},
    {"lyon_g4", [](double mu, double p) { return sb::lyon_lobe<4>(mu, p); }, same_n, inverse_width,
     sb::specularity_min<double>, sb::specularity_max<double>, false, false},
    {"lyon_g8", [](double mu, double p) { return sb::lyon_lobe<8>(mu, p); }, same_n, inverse_width,
     sb::specularity_min<double>, sb::specularity_max<double>, false, false},
    {"lyon_g16", [](double mu, double p) { return sb::lyon_lobe<16>(mu, p); }, same_n, inverse_width,
     sb::specularity_min<double>, sb::specularity_max<double>, false, false},
    {"kuijk_blake", [](double mu, double p) { return sb::kuijk_blake_lobe(mu, p); }, same_n, inverse_width,
     sb::specularity_min<double>, sb::specularity_max<double>, false, false},
    {"gaussian", [](double mu, double p) { return sb::gaussian_lobe(mu, p); }, same_n, inverse_width,
     sb::specularity_min<double>, sb::specularity_max<double>, false, false},
    {"blinn_phong_4n", [](double mu, double p) { return sb::cosine_power_lobe(half_u(mu), p); }, four_n, inverse_width,
     sb::specularity_min<double>, sb::specularity_max<double>, false, false},
    {"ggx_walter_alpha", [](double mu, double a) { return sb::ggx_brdf(1.0, mu, mu, a); }, walter_alpha, alpha_width,
     sb::ggx_alpha_min<double>, sb::ggx_alpha_max<double>, true, true},
};

double phong_shape(double mu, double n) { return sb::cosine_power_lobe(mu, n); }

// integral_a^b shape(mu, p) mu dmu, with breakpoints at the highlight scales 1 - w 4^j.
double moment(const fidelity_lobe& row, double p, double a, double b) {
  double pts[40];
  const int np = sb::detail::conversion_breakpoints(row.width(p), 1.0, pts);  // a width of 1 adds none
  auto f = [&](double mu) { return row.shape(mu, p) * mu; };
  return sb::integrate(f, a, b, pts, np, 0.0, energy_rel_tol, energy_max_intervals, sb::quadrature_mode::adaptive).value;
}

// The criterion's view of a row (conversion.hpp's family interface): the shape normalized by
// its energy at normal incidence, or as it is for a self-normalized BRDF.
struct row_family {
  const fidelity_lobe* row;
  double coef(double p) const { return row->self_normalized ? 1.0 : 1 / (2 * sb::pi_v<double> * moment(*row, p, 0, 1)); }
  double value(double p, double c, double mu) const { return c * row->shape(mu, p); }
  double width(double p) const { return row->width(p); }
};

// max |lobe / cos^n - 1| over the core and the visible highlight, on the theta grid.
void fill_errors(const fidelity_lobe& row, double p, double n, fidelity_metrics& m) {
  const double scale = row.peak_is_scale ? row.shape(1.0, p) : 1.0;
  const double theta_visible = std::acos(std::pow(visible_level, 1 / n));
  const double theta_core = std::acos(std::pow(core_level, 1 / n));
  auto error = [&](double theta) {
    const double mu = std::cos(theta);
    return std::fabs(row.shape(mu, p) / scale / phong_shape(mu, n) - 1);
  };
  m.core_error = error(theta_core);
  m.visible_error = std::max(m.core_error, error(theta_visible));
  m.accurate_to = visible_level;
  bool accurate = true;  // so far outward from theta = 0
  for (int k = 0; k <= error_grid_steps; ++k) {
    const double theta = theta_visible * k / error_grid_steps;
    const double e = error(theta);
    m.visible_error = std::max(m.visible_error, e);
    if (theta <= theta_core) m.core_error = std::max(m.core_error, e);
    if (accurate && e > claim_accuracy) m.accurate_to = phong_shape(std::cos(theta), n);
    accurate = accurate && e <= claim_accuracy;
  }
}

// The angle where the lobe falls to half its peak (bisection; infinity if it never does).
double half_width(const fidelity_lobe& row, double p) {
  const double half = 0.5 * row.shape(1.0, p);
  double lo = 0, hi = sb::pi_v<double> / 2;
  if (row.shape(std::cos(hi), p) > half) return std::numeric_limits<double>::infinity();
  for (int i = 0; i < hwhm_bisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (row.shape(std::cos(mid), p) > half ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

fidelity_metrics metrics(const fidelity_lobe& row, double p, double n) {
  fidelity_metrics m;
  m.p = p;
  fill_errors(row, p, n, m);
  m.hwhm_ratio = half_width(row, p) / std::acos(std::pow(core_level, 1 / n));
  const double mu_visible = std::pow(visible_level, 1 / n);
  m.outside = moment(row, p, 0, mu_visible) / moment(row, p, 0, 1);
  return m;
}

// The best-matching parameter: least squares of the normalized BRDFs at normal incidence
// against Phong's of exponent n (conversion.hpp's criterion, the row's parameter free).
fidelity_metrics best_metrics(const fidelity_lobe& row, double n) {
  const sb::detail::model_family<double> phong{sb::model::phong};
  const auto fit = sb::detail::best_fit(phong, n, row_family{&row}, row.usual(n), row.p_min, row.p_max);
  fidelity_metrics m = metrics(row, fit.value, n);
  m.found = fit.converged;
  return m;
}

std::string pct(double x) { return fmt("%.3g%%", 100 * x); }
std::string num(double x, const char* f = "%.4g") { return fmt(f, x); }

std::vector<const fidelity_row*> rows_named(const fidelity_section& s, const std::string& prefix) {
  std::vector<const fidelity_row*> v;
  for (const fidelity_row& r : s.rows)
    if (r.lobe.compare(0, prefix.size(), prefix) == 0) v.push_back(&r);
  return v;
}

fidelity_claim not_measured(const std::string& claim, const std::string& lobe) {
  return {claim, "not measured", "no " + lobe + " row in this build's fidelity table"};
}

// Claim 1: accurate (<= 10%) over the core, not over the visible highlight, for every g and n.
fidelity_claim claim_lyon(const fidelity_section& s) {
  const std::string claim = "Lyon: the chord replaces the angle accurately only for small angles";
  const auto rows = rows_named(s, "lyon");
  if (rows.empty()) return not_measured(claim, "lyon");
  double worst_core = 0, least_visible = std::numeric_limits<double>::infinity();
  for (const fidelity_row* r : rows) {
    worst_core = std::max(worst_core, r->usual.core_error);
    least_visible = std::min(least_visible, r->usual.visible_error);
  }
  const bool ok = worst_core <= claim_accuracy && least_visible > claim_accuracy;
  return {claim, ok ? "supported" : "not supported",
          "max relative error over the core (cos^n >= 0.5) at most " + pct(worst_core) +
              ", over cos^n >= 0.01 at least " + pct(least_visible) + " (every g and n; accurate: <= " +
              pct(claim_accuracy) + ")"};
}

// Claim 2: even at its best-matching n, not within 10% over the visible highlight at any n.
// Phong exponents the lobe cannot match at all (its shape saturates as n grows: no best fit)
// are counted apart, not as errors of a fit.
fidelity_claim claim_three_quadratic(const fidelity_section& s) {
  const std::string claim = "three quadratic sections (Kuijk-Blake): low accuracy";
  const auto rows = rows_named(s, "kuijk_blake");
  if (rows.empty()) return not_measured(claim, "kuijk_blake");
  double least = std::numeric_limits<double>::infinity(), most = 0;
  int unmatched = 0;
  for (const fidelity_row* r : rows) {
    if (!r->best.found) {
      ++unmatched;
      continue;
    }
    least = std::min(least, r->best.visible_error);
    most = std::max(most, r->best.visible_error);
  }
  if (unmatched == static_cast<int>(rows.size())) return not_measured(claim, "matched kuijk_blake");
  return {claim, least > claim_accuracy ? "supported" : "not supported",
          "at its best-matching n, max relative error over cos^n >= 0.01 from " + pct(least) + " to " + pct(most) +
              " (low: above " + pct(claim_accuracy) + " at every n); " + std::to_string(unmatched) + " of " +
              std::to_string(rows.size()) + " Phong exponents it cannot match at any n (its shape saturates)"};
}

// Claim 3a: Schlick's epicentre within 10% at every n (the usual n).
fidelity_claim claim_schlick_core(const fidelity_section& s) {
  const std::string claim = "Schlick: reproduces the highlight's epicentre with max relative error under 10%";
  const auto rows = rows_named(s, "schlick");
  if (rows.empty()) return not_measured(claim, "schlick");
  double worst = 0, at = 0, level = 0;
  for (const fidelity_row* r : rows) {
    level = std::max(level, r->usual.accurate_to);
    if (r->usual.core_error > worst) {
      worst = r->usual.core_error;
      at = r->n;
    }
  }
  return {claim, worst < claim_accuracy ? "supported" : "not supported",
          "max relative error over the core (cos^n >= 0.5): " + pct(worst) + " (largest, at n = " + num(at) +
              "); under " + pct(claim_accuracy) + " only where cos^n >= " + num(level, "%.3g") + " at every n"};
}

// Claim 3b: Schlick's tail carries more than twice cos^n's own energy outside the 1% contour.
fidelity_claim claim_schlick_tail(const fidelity_section& s) {
  const std::string claim = "Schlick: falls to zero unnaturally slowly";
  const auto rows = rows_named(s, "schlick");
  if (rows.empty()) return not_measured(claim, "schlick");
  double least = std::numeric_limits<double>::infinity(), frac = 0, own = 0, at = 0;
  for (const fidelity_row* r : rows) {
    const auto k = static_cast<std::size_t>(std::find(s.n_values.begin(), s.n_values.end(), r->n) - s.n_values.begin());
    const double ratio = r->usual.outside / s.phong_outside[k];
    if (ratio < least) {
      least = ratio;
      frac = r->usual.outside;
      own = s.phong_outside[k];
      at = r->n;
    }
  }
  return {claim, least > claim_slow_tail_factor ? "supported" : "not supported",
          "energy outside Phong's 1% contour at least " + num(least, "%.3g") + "x cos^n's own (" + pct(frac) + " vs " +
              pct(own) + " at n = " + num(at) + "; unnaturally slow: above " + num(claim_slow_tail_factor, "%g") + "x)"};
}

}  // namespace

const std::vector<fidelity_lobe>& fidelity_lobes() { return lobe_rows; }

std::vector<fidelity_claim> judge_claims(const fidelity_section& s) {
  return {claim_lyon(s), claim_three_quadratic(s), claim_schlick_core(s), claim_schlick_tail(s)};
}

fidelity_section measure_fidelity() {
  fidelity_section s;
  s.n_values = fidelity_n;
  // integral_0^{mu1} mu^(n+1) / integral_0^1 mu^(n+1) = mu1^(n+2), mu1 = 0.01^(1/n).
  for (double n : fidelity_n) s.phong_outside.push_back(std::pow(visible_level, (n + 2) / n));
  for (const fidelity_lobe& row : lobe_rows)
    for (double n : fidelity_n) s.rows.push_back({row.name, n, metrics(row, row.usual(n), n), best_metrics(row, n)});
  s.claims = judge_claims(s);
  return s;
}

namespace {

void print_metrics_text(std::ostream& out, const fidelity_metrics& m) {
  out << "  " << num(m.p, "%12.6g") << " " << num(100 * m.core_error, "%9.3f") << " " << num(100 * m.visible_error, "%9.3f")
      << " " << num(m.hwhm_ratio, "%7.4f") << " " << num(100 * m.outside, "%8.3f") << (m.found ? "" : " (no fit)");
}

nlohmann::json metrics_json(const fidelity_metrics& m) {
  return {{"parameter", m.p},
          {"core_max_rel_error", m.core_error},
          {"visible_max_rel_error", m.visible_error},
          {"hwhm_ratio", m.hwhm_ratio},
          {"energy_outside_phong_1pct", m.outside},
          {"accurate_down_to_level", m.accurate_to},
          {"found", m.found}};
}

void print_metrics_md(std::ostream& md, const fidelity_metrics& m) {
  md << " " << num(m.p, "%.6g") << " | " << pct(m.core_error) << " | " << pct(m.visible_error) << " | "
     << num(m.hwhm_ratio, "%.4f") << " | " << pct(m.outside) << " |";
}

}  // namespace

void print_fidelity_text(std::ostream& out, const fidelity_section& s) {
  out << "fidelity to Phong cos^n at normal incidence (errors and energies in %)\n"
      << "cos^n's own energy outside its 1% contour:";
  for (std::size_t k = 0; k < s.n_values.size(); ++k) out << " n=" << s.n_values[k] << ": " << pct(s.phong_outside[k]);
  out << "\nlobe                      n |      usual p      core   visible    hwhm  outside |       best p      core   visible"
         "    hwhm  outside\n";
  for (const fidelity_row& r : s.rows) {
    out << r.lobe << std::string(r.lobe.size() < 22 ? 22 - r.lobe.size() : 1, ' ') << num(r.n, "%5g") << " |";
    print_metrics_text(out, r.usual);
    out << " |";
    print_metrics_text(out, r.best);
    out << "\n";
  }
  out << "claims:\n";
  for (const fidelity_claim& c : s.claims) out << "  " << c.claim << ": " << c.verdict << " (" << c.number << ")\n";
}

std::string fidelity_json(const fidelity_section& s) {
  nlohmann::json j;
  j["n"] = s.n_values;
  j["phong_energy_outside_1pct"] = s.phong_outside;
  j["rows"] = nlohmann::json::array();
  for (const fidelity_row& r : s.rows)
    j["rows"].push_back({{"lobe", r.lobe}, {"n", r.n}, {"usual", metrics_json(r.usual)}, {"best", metrics_json(r.best)}});
  j["claims"] = nlohmann::json::array();
  for (const fidelity_claim& c : s.claims)
    j["claims"].push_back({{"claim", c.claim}, {"verdict", c.verdict}, {"number", c.number}});
  return j.dump();
}

void print_fidelity_markdown(std::ostream& md, const fidelity_section& s) {
  md << "## 9. Fidelity to Phong\n\n"
     << "Every approximating lobe against cos^n at normal incidence (L = N; theta = angle between V and R = N): maximum "
        "relative error of the lobe over the highlight core (cos^n >= 0.5) and over cos^n >= 0.01 (a "
     << error_grid_steps << "-step grid in theta), the ratio of half widths at half maximum (angles), and the fraction of "
        "the normalized lobe's energy (cos-weighted, at normal incidence) outside Phong's 1% contour. `usual`: the lobe at "
        "the usual parameter (n; 4n for Blinn-Phong; for GGX Walter's alpha = sqrt(2 / (e + 2)) of the half-vector "
        "exponent e = 4n, compared as D V over its peak); `best`: at the best-matching parameter, the least-squares fit of the normalized BRDFs at normal incidence "
        "(integral over the hemisphere of (f_lobe - f_phong)^2 cos(theta_v), the lobe's parameter free; conversion.hpp).\n\n"
     << "cos^n's own energy outside its 1% contour:";
  for (std::size_t k = 0; k < s.n_values.size(); ++k) md << " " << pct(s.phong_outside[k]) << " (n = " << s.n_values[k] << ")";
  md << ".\n\n| lobe | n | usual p | core | >= 1% | hwhm ratio | outside | best p | core | >= 1% | hwhm ratio | outside |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const fidelity_row& r : s.rows) {
    md << "| " << r.lobe << " | " << r.n << " |";
    print_metrics_md(md, r.usual);
    print_metrics_md(md, r.best);
    md << "\n";
  }
  md << "\n### The paper's claims\n\nAccurate: max relative error <= " << pct(claim_accuracy)
     << "; unnaturally slow: more than " << claim_slow_tail_factor << "x cos^n's own energy outside the 1% contour.\n\n"
     << "| claim | verdict | measured |\n|---|---|---|\n";
  for (const fidelity_claim& c : s.claims) md << "| " << c.claim << " | " << c.verdict << " | " << c.number << " |\n";
  md << "\n";
  for (double n : s.n_values) md << "![lobes at n = " << n << "](fidelity_n" << n << ".png)\n";
  md << "\n";
}

namespace {

// fidelity_n<N>.dat: theta in degrees, cos^n, then each lobe at its usual parameter (over its
// scale, as the metrics see it), up to 1.5 times the 1% contour's angle.
void write_fidelity_dat(const std::string& file, double n) {
  std::ofstream dat(file);
  dat << "theta_deg phong";
  for (const fidelity_lobe& row : lobe_rows) dat << " " << row.name;
  dat << "\n";
  const double theta_max = std::min(sb::pi_v<double> / 2, 1.5 * std::acos(std::pow(visible_level, 1 / n)));
  for (int k = 0; k <= plot_points; ++k) {
    const double theta = theta_max * k / plot_points, mu = std::cos(theta);
    dat << num(theta * 180 / sb::pi_v<double>, "%.8g") << " " << num(phong_shape(mu, n), "%.10g");
    for (const fidelity_lobe& row : lobe_rows) {
      const double p = row.usual(n), scale = row.peak_is_scale ? row.shape(1.0, p) : 1.0;
      dat << " " << num(row.shape(mu, p) / scale, "%.10g");
    }
    dat << "\n";
  }
}

std::string write_fidelity_script(const std::string& dir, double n) {
  const std::string base = dir + "/fidelity_n" + num(n, "%g");
  std::ofstream gp(base + ".gp");
  const std::size_t columns = lobe_rows.size() + 2;
  gp << "set terminal pngcairo size 1200,480\nset output '" << base << ".png'\n"
     << "set multiplot layout 1,2 title 'lobes against cos^n at n = " << n << " (usual parameters)' noenhanced\n"
     << "set xlabel 'theta (degrees)'\nset grid\nset key top right noenhanced\nset ylabel 'lobe'\n"
     << "plot for [k=2:" << columns << "] '" << base << ".dat' using 1:k with lines lw 2 title columnhead(k)\n"
     << "set logscale y\nset yrange [1e-4:2]\nset format y '10^{%L}'\nset ylabel 'lobe (log)'\n"
     << "plot for [k=2:" << columns << "] '" << base << ".dat' using 1:k with lines lw 2 title columnhead(k)\n"
     << "unset multiplot\n";
  return base + ".gp";
}

}  // namespace

std::vector<std::string> write_fidelity_plot_files(const std::string& dir, const fidelity_section& s) {
  std::vector<std::string> scripts;
  for (double n : s.n_values) {
    write_fidelity_dat(dir + "/fidelity_n" + num(n, "%g") + ".dat", n);
    scripts.push_back(write_fidelity_script(dir, n));
  }
  return scripts;
}

}  // namespace schlickbrdf_cli
