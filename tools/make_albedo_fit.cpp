// Makes the fitted directional albedo of every model and energy form (albedo_fit.hpp) from the
// library's own quadrature, and writes it as include/schlickbrdf/albedo_fit_data.inc. Run it
// after a lobe or a normalization changes:
//     cmake --build build --target make_albedo_fit && build/bin/make_albedo_fit
// (from the repository root; a few minutes on 2 cores; tests/test_compensation.cpp checks the result).
//
// For each (model, form) the table holds, on a tensor grid of x = log10(n) and y (the incidence
// coordinate of detail/albedo_fit_math.hpp):
//   E(x, y)     the directional albedo with the model's exact normalization, by
//               directional_albedo at 1e-11 relative;
//   (E_avg is not stored: albedo_fit.hpp integrates the fit at the material's own n, which keeps
//   the compensation exact to the fit; interpolated node averages were off by up to 3e-4 where
//   1 - E_avg is small. The tool reports the node averages' minimum.)
//   conserving(x) the conserving scale min(1, 1 / max over incidence of E), lowered until the
//               interpolated scale times the true maximum is at most 1 between the nodes.
// The grid starts at 17 x 9 nodes and every interval whose midpoint misses the exact value by
// more than refine_target (fit_error, at any node of the other coordinate; cell centres: more
// than centre_target; incidences up to refine_max_deg) is halved, until none does. Values are
// stored as float and the errors are measured on the stored floats.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <future>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <schlickbrdf/detail/albedo_fit_math.hpp>
#include <schlickbrdf/energy.hpp>

namespace sb = schlickbrdf;

namespace {

// Refinement stops when no interval midpoint is off by more than this: half the goal of 1e-4
// for the compensated albedo, whose error is the fit's (docs/energy-forms.md).
constexpr double refine_target = 4e-5;
// Cell centres are held to the goal itself: where E has a kink the centres converge slowly, and
// holding them to refine_target needed more than albedo_fit_max_nodes nodes.
constexpr double centre_target = 1e-4;
// The fit's domain: its error is measured for incidences up to this angle; beyond it, narrow
// lobes change within less than the grid spacing, and the error there is reported separately.
constexpr double fit_check_max_deg = 89.0;
// Refinement looks half a degree further, so that the intervals that straddle the domain's edge
// are refined too (for n < 1e-4 the half-vector Neumann albedo climbs from 8.5 at 89 degrees to
// 24 at 90, and a last cell from 88.9 to 90 degrees missed 89 by 1.4%).
constexpr double refine_max_deg = fit_check_max_deg + 0.5;
// Accuracy of each exact albedo: far below the fit's error.
constexpr double truth_rel_tol = 1e-11;
// The conserving scale is stored this much below the exact one, so that rounding the scale to
// float and evaluating it in float cannot lift a maximum albedo above 1 + 1e-9.
constexpr double conserving_margin = 1e-6;
// Sub-points per x interval where the interpolated conserving scale is checked.
constexpr int conserving_subpoints = 8;
constexpr double x_min = -6, x_max = 10;
constexpr double half_pi = 1.57079632679489661923;

struct fit_grid {
  std::vector<double> x, y;  // nodes, as stored (float-rounded)
  std::vector<double> value;  // E at (x[i], y[k]) = value[i * y.size() + k], float-rounded
  std::vector<double> average, conserving;
};

struct fit_report {
  double centre_error = 0, random_error = 0, grazing_error = 0;
  double worst_n = 0, worst_deg = 0;
  double max_gain = 0, max_gain_n = 0, min_average = 1;
};

struct fit_job {
  sb::model m;
  sb::energy_form form;
  fit_grid grid;
  fit_report report;
};

double stored(double v) { return double(float(v)); }

double incidence_deg(double x, double y) {
  const double w = sb::detail::albedo_fit_width(std::pow(10.0, x));
  const double g = w * std::sinh(y * sb::detail::asinh_nonnegative(half_pi / w));
  return std::max(0.0, 90.0 - g * (180.0 / M_PI));
}

double exact_albedo(const fit_job& job, double x, double deg) {
  const double n = std::pow(10.0, x);
  return sb::detail::albedo_at_deg(job.m, job.form, n, sb::norm(job.m, n), deg, truth_rel_tol).value;
}

double exact_at(const fit_job& job, double x, double y) { return exact_albedo(job, x, incidence_deg(x, y)); }

double fitted_at(const fit_grid& g, double x, double y) {
  const int nx = int(g.x.size()), ny = int(g.y.size());
  const auto sx = sb::detail::hermite_weights(g.x.data(), nx, x);
  const auto sy = sb::detail::hermite_weights(g.y.data(), ny, y);
  double sum = 0;
  for (int a = 0; a < 4; ++a) {
    const int i = sx.first + a;
    if (i < 0 || i >= nx || sx.w[a] == 0) continue;
    for (int b = 0; b < 4; ++b) {
      const int k = sy.first + b;
      if (k < 0 || k >= ny) continue;
      sum += sx.w[a] * sy.w[b] * g.value[std::size_t(i) * std::size_t(ny) + std::size_t(k)];
    }
  }
  return sum;
}

void fill_values(fit_job& job) {
  fit_grid& g = job.grid;
  g.value.assign(g.x.size() * g.y.size(), 0);
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t k = 0; k < g.y.size(); ++k) g.value[i * g.y.size() + k] = stored(exact_at(job, g.x[i], g.y[k]));
}

bool checked(double x, double y) { return incidence_deg(x, y) <= fit_check_max_deg; }
bool refined(double x, double y) { return incidence_deg(x, y) <= refine_max_deg; }

// The error that counts: |E_fit - E| relative to max(1, E). Where E > 1 only a scaled-down E is
// used (the conserving scale is at most 1 / E there), and this bounds the error of that E.
double fit_error(double fitted, double exact) { return std::abs(fitted - exact) / std::max(1.0, exact); }

// Midpoints of the intervals of one coordinate (x when along_x, else y) whose interpolation error
// exceeds the target at some node of the other coordinate.
std::vector<double> axis_splits(const fit_job& job, bool along_x) {
  const fit_grid& g = job.grid;
  const std::vector<double>& nodes = along_x ? g.x : g.y;
  const std::vector<double>& others = along_x ? g.y : g.x;
  std::vector<double> splits;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    const double mid = stored(0.5 * (nodes[i] + nodes[i + 1]));
    for (double other : others) {
      const double x = along_x ? mid : other, y = along_x ? other : mid;
      if (refined(x, y) && fit_error(fitted_at(g, x, y), exact_at(job, x, y)) > refine_target) {
        splits.push_back(mid);
        break;
      }
    }
  }
  return splits;
}

// Interpolation error along one coordinate alone at (x, y): the 1-D Hermite interpolant of the
// exact values on the x nodes (along_x) or y nodes around the point, against the exact value.
double one_axis_error(const fit_job& job, double x, double y, bool along_x) {
  const std::vector<double>& nodes = along_x ? job.grid.x : job.grid.y;
  const auto st = sb::detail::hermite_weights(nodes.data(), int(nodes.size()), along_x ? x : y);
  double sum = 0;
  for (int a = 0; a < 4; ++a) {
    const int i = st.first + a;
    if (i < 0 || i >= int(nodes.size()) || st.w[a] == 0) continue;
    const double node = nodes[std::size_t(i)];
    sum += st.w[a] * stored(along_x ? exact_at(job, node, y) : exact_at(job, x, node));
  }
  return fit_error(sum, exact_at(job, x, y));
}

// Splits for every cell whose centre misses the exact value by more than centre_target: the axis
// checks above see a cell's error only along its edges, which misses a corner where E changes
// along both coordinates at once (modified_schlick_half, neumann, n < 1e-4 near grazing) and a
// kink that crosses the grid diagonally (kuijk_blake near n = 0.6, where its lobe changes shape).
// The coordinate whose 1-D interpolation alone misses by half the target is split, or both when
// neither does (the error is in the cross term). Only cells wholly inside refine_max_deg (their
// grazing edge y[k] too): beside a steep grazing layer beyond it the splits would chase it
// without end.
void centre_splits(const fit_job& job, std::vector<double>& sx, std::vector<double>& sy) {
  const fit_grid& g = job.grid;
  for (std::size_t i = 0; i + 1 < g.x.size(); ++i)
    for (std::size_t k = 0; k + 1 < g.y.size(); ++k) {
      const double x = stored(0.5 * (g.x[i] + g.x[i + 1])), y = stored(0.5 * (g.y[k] + g.y[k + 1]));
      if (!refined(g.x[i], g.y[k]) || !refined(g.x[i + 1], g.y[k])) continue;
      if (fit_error(fitted_at(g, x, y), exact_at(job, x, y)) <= centre_target) continue;
      const bool bad_x = one_axis_error(job, x, y, true) > 0.5 * centre_target;
      const bool bad_y = one_axis_error(job, x, y, false) > 0.5 * centre_target;
      if (bad_x || !bad_y) sx.push_back(x);
      if (bad_y || !bad_x) sy.push_back(y);
    }
}

void insert_sorted(std::vector<double>& nodes, const std::vector<double>& more) {
  nodes.insert(nodes.end(), more.begin(), more.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
}

void refine(fit_job& job) {
  fit_grid& g = job.grid;
  for (int i = 0; i <= 16; ++i) g.x.push_back(x_min + i);
  for (int k = 0; k <= 8; ++k) g.y.push_back(k / 8.0);
  fill_values(job);
  for (;;) {
    std::vector<double> sx = axis_splits(job, true), sy = axis_splits(job, false);
    centre_splits(job, sx, sy);
    if (sx.empty() && sy.empty()) break;
    insert_sorted(g.x, sx);
    insert_sorted(g.y, sy);
    if (int(g.x.size()) > sb::detail::albedo_fit_max_nodes || int(g.y.size()) > sb::detail::albedo_fit_max_nodes) {
      std::fprintf(stderr, "%s %s: more than %d nodes needed\n", sb::info(job.m).name, sb::energy_form_name(job.form),
                   sb::detail::albedo_fit_max_nodes);
      std::exit(1);
    }
    fill_values(job);
  }
}

// E_avg at x node i: 2 integral of E_fit(mu) mu over mu in [0, 1], with the node incidences as
// breakpoints (the fit is a cubic in y between them).
double fitted_average(const fit_grid& g, double x) {
  const double w = sb::detail::albedo_fit_width(std::pow(10.0, x));
  auto integrand = [&](double mu) {
    const double gelev = half_pi - std::acos(std::min(1.0, mu));
    return 2 * mu * fitted_at(g, x, sb::detail::albedo_fit_y(gelev, w));
  };
  std::vector<double> pts;
  for (double y : g.y) pts.push_back(std::sin(w * std::sinh(y * sb::detail::asinh_nonnegative(half_pi / w))));
  const auto r = sb::integrate(integrand, 0.0, 1.0, pts.data(), int(pts.size()), 0.0, 1e-10, 1000,
                               sb::quadrature_mode::adaptive);
  return r.value;
}

double max_albedo_at(const fit_job& job, double x) {
  const double n = std::pow(10.0, x);
  return sb::max_albedo(job.m, job.form, n, sb::norm(job.m, n), truth_rel_tol).albedo;
}

// Linear interpolation in x of the conserving scale (as albedo_fit.hpp reads it).
double conserving_between(const fit_grid& g, std::size_t i, double t) {
  return g.conserving[i] + t * (g.conserving[i + 1] - g.conserving[i]);
}

void fit_conserving(fit_job& job) {
  fit_grid& g = job.grid;
  std::vector<double> peak(g.x.size());
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    peak[i] = max_albedo_at(job, g.x[i]);
    g.conserving.push_back(stored(std::min(1.0, 1.0 / peak[i]) * (1 - conserving_margin)));
  }
  for (std::size_t i = 0; i + 1 < g.x.size(); ++i) {
    for (int s = 1; s < conserving_subpoints; ++s) {
      const double t = double(s) / conserving_subpoints;
      const double albedo = conserving_between(g, i, t) * max_albedo_at(job, g.x[i] + t * (g.x[i + 1] - g.x[i]));
      if (albedo <= 1 - 0.5 * conserving_margin) continue;
      const double lower = (1 - conserving_margin) / albedo;  // both ends, so the chord drops everywhere
      g.conserving[i] = stored(g.conserving[i] * lower);
      g.conserving[i + 1] = stored(g.conserving[i + 1] * lower);
    }
  }
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    if (peak[i] > job.report.max_gain) job.report.max_gain = peak[i], job.report.max_gain_n = std::pow(10.0, g.x[i]);
  }
}

void fit_averages(fit_job& job) {
  for (double x : job.grid.x) {
    job.grid.average.push_back(stored(fitted_average(job.grid, x)));
    job.report.min_average = std::min(job.report.min_average, job.grid.average.back());
  }
}

// The largest error at the random points inside the domain, and where it is.
void note_random_error(fit_report& r, double err, double x, double deg) {
  if (err <= r.random_error) return;
  r.random_error = err;
  r.worst_n = std::pow(10.0, x);
  r.worst_deg = deg;
}

// Errors at the cell centres and at 2000 seeded random points (incidence in [0, 89] degrees),
// and at random points beyond 89 degrees.
void measure(fit_job& job) {
  const fit_grid& g = job.grid;
  fit_report& r = job.report;
  for (std::size_t i = 0; i + 1 < g.x.size(); ++i)
    for (std::size_t k = 0; k + 1 < g.y.size(); ++k) {
      const double x = 0.5 * (g.x[i] + g.x[i + 1]), y = 0.5 * (g.y[k] + g.y[k + 1]);
      if (!checked(x, y)) continue;
      r.centre_error = std::max(r.centre_error, fit_error(fitted_at(g, x, y), exact_at(job, x, y)));
    }
  std::mt19937_64 rng(0x5eedu + std::uint64_t(job.m) * 2 + std::uint64_t(job.form));
  std::uniform_real_distribution<double> ux(x_min, x_max), udeg(0, fit_check_max_deg), ugraze(fit_check_max_deg, 90);
  for (int s = 0; s < 2000; ++s) {
    const double x = ux(rng), deg = s % 10 == 9 ? ugraze(rng) : udeg(rng);
    const double w = sb::detail::albedo_fit_width(std::pow(10.0, x));
    const double y = sb::detail::albedo_fit_y((90 - deg) * (M_PI / 180), w);
    const double err = fit_error(fitted_at(g, x, y), exact_albedo(job, x, deg));
    if (deg > fit_check_max_deg)
      r.grazing_error = std::max(r.grazing_error, err);
    else
      note_random_error(r, err, x, deg);
  }
}

fit_job make_fit(sb::model m, sb::energy_form form) {
  fit_job job{m, form, {}, {}};
  refine(job);
  fit_averages(job);
  fit_conserving(job);
  measure(job);
  return job;
}

std::string name_of(const fit_job& job) {
  return std::string(sb::info(job.m).name) + "_" + sb::energy_form_name(job.form);
}

// A float literal that reads back as the stored float: 9 significant digits, always with a
// point or an exponent, and the suffix "f".
std::string float_literal(double v, const char* suffix) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + suffix;
}

void write_floats(std::ostream& out, const std::vector<double>& v, const char* suffix) {
  for (std::size_t i = 0; i < v.size(); ++i)
    out << (i % 8 == 0 ? "\n    " : " ") << float_literal(v[i], suffix) << (i + 1 < v.size() ? "," : "");
}

void write_cpp(const std::vector<fit_job>& jobs, const char* path) {
  std::ofstream out(path);
  out << "// Generated by tools/make_albedo_fit.cpp; do not edit. The fitted directional albedo of every\n"
         "// model and energy form (albedo_fit.hpp reads it; detail/albedo_fit_math.hpp has its coordinates).\n"
         "// Per (model, form): x nodes (log10 n), y nodes (incidence coordinate), E on the x-by-y grid\n"
         "// (row per x node) and the conserving scale per x node.\n"
         "\n";
  for (const fit_job& job : jobs) {
    const std::string nm = name_of(job);
    const fit_grid& g = job.grid;
    out << "// " << nm << ": " << g.x.size() << " x " << g.y.size() << " nodes, fit error " << job.report.random_error
        << " (random incidences up to 89 degrees)\n";
    auto arr = [&](const char* what, const std::vector<double>& v) {
      out << "inline constexpr float albedo_fit_" << nm << "_" << what << "[" << v.size() << "] = {";
      write_floats(out, v, "f");
      out << "};\n";
    };
    arr("x", g.x);
    arr("y", g.y);
    arr("value", g.value);
    arr("conserving", g.conserving);
    out << "\n";
  }
  out << "// One entry per (model, form) in model_list.inc order (albedo_fit.hpp checks it).\n"
         "inline constexpr albedo_fit_entry albedo_fit_table[] = {\n";
  for (const fit_job& job : jobs) {
    const std::string nm = "albedo_fit_" + name_of(job);
    out << "    {model::" << sb::info(job.m).name << ", energy_form::" << sb::energy_form_name(job.form) << ", " << nm
        << "_x, " << job.grid.x.size() << ", " << nm << "_y, " << job.grid.y.size() << ", " << nm << "_value, " << nm
        << "_conserving},\n";
  }
  out << "};\n";
}

void print_summary(const std::vector<fit_job>& jobs) {
  std::printf("| model | form | nodes (x by y) | bytes | max error, random theta <= 89 | at cell centres | beyond 89 |"
              " worst at (n, theta) | max E (exact coef) | min E_avg |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const fit_job& j : jobs) {
    const fit_grid& g = j.grid;
    const std::size_t bytes = 4 * (g.x.size() + g.y.size() + g.value.size() + 2 * g.x.size());
    std::printf("| %s | %s | %zu x %zu | %zu | %.2e | %.2e | %.2e | %.3g, %.2f | %.4f (n = %.3g) | %.4f |\n",
                sb::info(j.m).name, sb::energy_form_name(j.form), g.x.size(), g.y.size(), bytes, j.report.random_error,
                j.report.centre_error, j.report.grazing_error, j.report.worst_n, j.report.worst_deg, j.report.max_gain,
                j.report.max_gain_n, j.report.min_average);
  }
}

}  // namespace

int main() {
  std::vector<std::future<fit_job>> futures;
  for (const sb::model_info& mi : sb::model_table)
    for (int f = 0; f < sb::energy_form_count; ++f)
      futures.push_back(std::async(std::launch::async, make_fit, mi.id, sb::energy_form(f)));
  std::vector<fit_job> jobs;
  for (auto& fu : futures) jobs.push_back(fu.get());
  write_cpp(jobs, "include/schlickbrdf/albedo_fit_data.inc");
  print_summary(jobs);
  return 0;
}
