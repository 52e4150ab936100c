// The report's section 11: energy forms side by side (energy_forms.hpp).
#include "energy_forms.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <ostream>

#include <schlickbrdf/energy.hpp>

#include "format.hpp"

namespace schlickbrdf_cli {
namespace sb = schlickbrdf;

namespace {

// n across the supported range [1e-6, 1e10], two per decade.
constexpr int sweep_per_decade = 2;
// theta_i = 0, 1, ..., 89 degrees: the range, beyond which narrow lobes change within a
// fraction of a degree (albedo_fit.hpp).
constexpr int theta_points = 90;
// Albedo integrals to 1e-8 relative: a table of 4 decimals and a plot need no more.
constexpr double forms_rel_tol = 1e-8;
// The curves: a broad and a narrow lobe.
const double curve_n[] = {0.05, 50};

double rad(double deg) { return deg * sb::pi_v<double> / 180; }

std::vector<double> sweep() {
  std::vector<double> n;
  for (int k = -6 * sweep_per_decade; k <= 10 * sweep_per_decade; ++k)
    n.push_back(std::pow(10.0, double(k) / sweep_per_decade));
  return n;
}

// The base form's albedo with the exact coefficient at every theta of the grid.
std::vector<double> base_albedos(sb::model m, sb::energy_form form, double n) {
  std::vector<double> a;
  for (int t = 0; t < theta_points; ++t)
    a.push_back(sb::directional_albedo(m, form, n, sb::norm(m, n), rad(t), forms_rel_tol).value);
  return a;
}

// The variant's albedo at theta from the exact-coefficient base albedo there.
double variant_albedo(const sb::energy_material<double>& mat, double exact_base, double theta_deg) {
  const double base = mat.albedo_scale * exact_base;
  return mat.options.compensated ? base + sb::compensation_albedo(mat, std::cos(rad(theta_deg))) : base;
}

void note_extremes(energy_form_row& row, double albedo, double n, double theta) {
  if (albedo > row.gain.value) row.gain = {albedo, n, theta};
  if (albedo < row.loss.value) row.loss = {albedo, n, theta};
  row.deviation = std::max(row.deviation, std::fabs(albedo - 1));
}

// The rows of one model: every variant over the sweep.
std::vector<energy_form_row> measure_model(const sb::model_info& mi, const std::vector<double>& ns, double& worst) {
  std::vector<energy_form_row> rows;
  for (const energy_variant& v : energy_variants()) {
    energy_form_row r{mi.name, v.label, {0, 0, 0}, {1e300, 0, 0}, 0, 0};
    rows.push_back(r);
  }
  for (int f = 0; f < sb::energy_form_count; ++f) {
    const auto form = static_cast<sb::energy_form>(f);
    for (double n : ns) {
      const std::vector<double> base = base_albedos(mi.id, form, n);
      for (std::size_t k = 0; k < energy_variants().size(); ++k) {
        const energy_variant& v = energy_variants()[k];
        if (v.options.form != form) continue;
        const auto mat = sb::make_energy_material(mi.id, n, v.options);
        for (int t = 0; t < theta_points; ++t) {
          const double a = variant_albedo(mat, base[std::size_t(t)], t);
          note_extremes(rows[k], a, n, t);
          if (v.options.compensated && v.options.conserving) worst = std::max(worst, std::fabs(a - 1));
        }
        if (v.options.compensated)
          rows[k].compensation_share += (1 - mat.albedo_scale * sb::column_average(mat.column)) / double(ns.size());
      }
    }
  }
  return rows;
}

// The curve variants: plain, neumann and neumann conserving compensated.
bool in_curves(const energy_variant& v) {
  return !v.options.conserving || (v.options.form == sb::energy_form::neumann && v.options.compensated);
}

energy_curve measure_curve(const sb::model_info& mi) {
  energy_curve c{mi.name, {}, std::vector<std::vector<double>>(std::size_t(theta_points))};
  for (const energy_variant& v : energy_variants()) {
    if (!in_curves(v)) continue;
    for (double n : curve_n) {
      c.columns.push_back(std::string(v.label) + " n=" + fmt("%g", n));
      const auto mat = sb::make_energy_material(mi.id, n, v.options);
      for (int t = 0; t < theta_points; ++t)
        c.rows[std::size_t(t)].push_back(sb::material_albedo(mat, rad(t), forms_rel_tol).value);
    }
  }
  return c;
}

std::string extreme_cell(const energy_extreme& e) {
  return fmt("%.4f", e.value) + " (n = " + fmt("%.3g", e.n) + ", " + fmt("%g", e.theta_deg) + " deg)";
}

}  // namespace

const std::vector<energy_variant>& energy_variants() {
  static const std::vector<energy_variant> v = {
      {"plain", {sb::energy_form::plain, false, false}},
      {"neumann", {sb::energy_form::neumann, false, false}},
      {"plain conserving", {sb::energy_form::plain, true, false}},
      {"neumann conserving", {sb::energy_form::neumann, true, false}},
      {"plain conserving compensated", {sb::energy_form::plain, true, true}},
      {"neumann conserving compensated", {sb::energy_form::neumann, true, true}},
  };
  return v;
}

energy_forms_section measure_energy_forms() {
  const auto start = std::chrono::steady_clock::now();
  energy_forms_section s;
  s.n_values = sweep();
  for (int t = 0; t < theta_points; ++t) s.theta_deg.push_back(t);
  for (const sb::model_info& mi : sb::model_table) {
    const std::vector<energy_form_row> rows = measure_model(mi, s.n_values, s.worst_compensated);
    s.rows.insert(s.rows.end(), rows.begin(), rows.end());
    s.curves.push_back(measure_curve(mi));
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

void print_energy_forms_markdown(std::ostream& md, const energy_forms_section& s) {
  md << "## 11. Energy forms: gain and loss at every incidence\n\n"
     << "Directional albedo over theta_i = 0, 1, ..., 89 degrees and n = 1e-6 ... 1e10 (" << s.n_values.size()
     << " values, " << sweep_per_decade << " per decade), albedo integrals to " << fmt("%.0e", forms_rel_tol)
     << " relative. plain: coef * lobe; neumann: coef * lobe / max(N.L, N.V); conserving: the coefficient scaled "
        "so that no albedo exceeds 1; compensated: plus the Kulla-Conty lobe from the fitted albedo "
        "(docs/energy-forms.md). "
        "Compensation share: the mean over n of 1 - E_avg, the light the compensation lobe carries instead of the "
        "model's own lobe.\n\n"
     << "| model | variant | worst gain | worst loss | max abs(albedo - 1) | compensation share |\n"
     << "|---|---|---|---|---|---|\n";
  for (const energy_form_row& r : s.rows)
    md << "| " << r.model << " | " << r.variant << " | " << extreme_cell(r.gain) << " | " << extreme_cell(r.loss)
       << " | " << fmt("%.2e", r.deviation) << " | "
       << (r.compensation_share > 0 ? fmt("%.4f", r.compensation_share) : std::string("-")) << " |\n";
  md << "\nCompensated conserving materials: max |albedo - 1| = " << fmt("%.2e", s.worst_compensated)
     << " over every model, form, n and incidence.\n\n";
  for (const energy_curve& c : s.curves) md << "![energy forms " << c.model << "](forms_" << c.model << ".png)\n";
  md << "\n";
}

std::vector<std::string> write_energy_forms_plot_files(const std::string& dir, const energy_forms_section& s) {
  std::vector<std::string> scripts;
  for (const energy_curve& c : s.curves) {
    const std::string base = dir + "/forms_" + c.model;
    std::ofstream dat(base + ".dat");
    dat << "theta_deg";
    for (const std::string& col : c.columns) dat << " \"" << col << "\"";
    dat << "\n";
    for (std::size_t t = 0; t < c.rows.size(); ++t) {
      dat << s.theta_deg[t];
      for (double a : c.rows[t]) dat << " " << format17(a);
      dat << "\n";
    }
    std::ofstream gp(base + ".gp");
    gp << "set terminal pngcairo size 720,480\nset output '" << base << ".png'\n"
       << "set xlabel 'theta_i (degrees)'\nset ylabel 'directional albedo'\nset xrange [0:90]\nset yrange [0:*]\n"
       << "set title '" << c.model << ": energy forms' noenhanced\nset grid\nset key outside right noenhanced\n"
       << "plot for [k=2:" << c.columns.size() + 1 << "] '" << base
       << ".dat' using 1:k with lines lw 2 title columnhead(k), 1 with lines dt 2 lc rgb 'black' title 'albedo 1'\n";
    scripts.push_back(base + ".gp");
  }
  return scripts;
}

}  // namespace schlickbrdf_cli
