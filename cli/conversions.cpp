// Parameter conversions in the CLI and the report (conversions.hpp).
#include "conversions.hpp"
#include "format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <schlickbrdf/schlickbrdf.hpp>

namespace schlickbrdf_cli {
namespace sb = schlickbrdf;

namespace {

// The table's specularities: the tested range [1, 1e4] by decades.
const std::vector<double> conversion_table_n = {1, 10, 100, 1000, 1e4};
// The plot: 8 points per decade on the same range.
constexpr int curve_points_per_decade = 8;
constexpr double curve_decades = 4;

conversion_row measure_row(const sb::model_info& mi, double n) {
  conversion_row r;
  r.model = mi.name;
  r.n = n;
  const auto phong = sb::phong_exponent_equivalent(mi.id, n);
  const auto alpha = sb::ggx_alpha_equivalent(mi.id, n);
  const auto from_phong = sb::specularity_from_phong_exponent(mi.id, phong.value);
  const auto from_alpha = sb::specularity_from_ggx_alpha(mi.id, alpha.value);
  r.phong = phong.value;
  r.alpha = alpha.value;
  r.phong_round_trip = std::fabs(from_phong.value / n - 1);
  r.alpha_round_trip = std::fabs(from_alpha.value / n - 1);
  r.converged = phong.converged && alpha.converged && from_phong.converged && from_alpha.converged;
  return r;
}

}  // namespace

std::optional<sb::conversion_family> find_conversion_family(const std::string& name) {
  if (name == "ggx") return sb::conversion_family{true, sb::model::phong};
  if (auto m = sb::find_model(name)) return sb::conversion_family{false, *m};
  return std::nullopt;
}

std::string check_conversion_parameter(sb::conversion_family family, double x) {
  if (!family.ggx) return sb::check_specularity(x);
  if (!(x >= sb::ggx_alpha_min<double> && x <= sb::ggx_alpha_max<double>))
    return "GGX alpha = " + sb::format_value(x) + " is outside [" + sb::format_value(sb::ggx_alpha_min<double>) + ", 1]";
  return {};
}

conversion_section measure_conversions() {
  conversion_section s;
  s.table_n = conversion_table_n;
  for (int k = 0; k <= curve_points_per_decade * curve_decades; ++k)
    s.curve_n.push_back(std::pow(10.0, double(k) / curve_points_per_decade));
  for (const sb::model_info& mi : sb::model_table) {
    for (double n : s.table_n) {
      s.rows.push_back(measure_row(mi, n));
      s.worst_round_trip = std::max({s.worst_round_trip, s.rows.back().phong_round_trip, s.rows.back().alpha_round_trip});
    }
    std::vector<conversion_row> curve;
    for (double n : s.curve_n) curve.push_back(measure_row(mi, n));
    s.curves.push_back(curve);
  }
  return s;
}

void print_conversions_markdown(std::ostream& md, const conversion_section& s) {
  md << "## 10. Parameter conversions\n\n"
     << "The Phong exponent and the GGX alpha equivalent to each model's n (include/schlickbrdf/conversion.hpp): the "
        "reference parameter whose least-squares best fit (normalized BRDFs at normal incidence, integral over the "
        "hemisphere of (f_model - f_ref)^2 cos(theta_v), the model's n free) is n. Round trip: n back through the "
        "inverse (specularity_from_phong_exponent, specularity_from_ggx_alpha), |n' / n - 1|.\n\n"
     << "| model | n | Phong exponent | exponent / n | round trip | GGX alpha | round trip | converged |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const conversion_row& r : s.rows)
    md << "| " << r.model << " | " << r.n << " | " << fmt("%.8g", r.phong) << " | " << fmt("%.5f", r.phong / r.n) << " | "
       << fmt("%.1e", r.phong_round_trip) << " | " << fmt("%.8g", r.alpha) << " | " << fmt("%.1e", r.alpha_round_trip)
       << " | " << (r.converged ? "yes" : "NO") << " |\n";
  md << "\nLargest round-trip error: " << fmt("%.2e", s.worst_round_trip) << ".\n\n![conversions](conversions.png)\n\n";
}

std::string write_conversion_plot_files(const std::string& dir, const conversion_section& s) {
  const std::string base = dir + "/conversions";
  std::ofstream dat(base + ".dat");
  for (const auto& curve : s.curves) {  // one gnuplot data block per model
    dat << "# " << curve.front().model << "\n";
    for (const conversion_row& r : curve) dat << fmt("%.10g", r.n) << " " << fmt("%.10g", r.phong / r.n) << " " << fmt("%.10g", r.alpha) << "\n";
    dat << "\n\n";
  }
  std::ofstream gp(base + ".gp");
  gp << "set terminal pngcairo size 1200,480\nset output '" << base << ".png'\n"
     << "set multiplot layout 1,2 title 'least-squares equivalents at normal incidence'\nset logscale x\nset grid\n"
     << "set xlabel 'model specularity n'\nset key outside bottom center horizontal noenhanced\n"
     << "set ylabel 'Phong exponent / n'\nplot";
  for (std::size_t k = 0; k < s.curves.size(); ++k)
    gp << (k ? ", " : " ") << "'" << base << ".dat' index " << k << " using 1:2 with lines lw 2 title '"
       << s.curves[k].front().model << "'";
  gp << "\nset logscale y\nset ylabel 'GGX alpha'\nplot";
  for (std::size_t k = 0; k < s.curves.size(); ++k)
    gp << (k ? ", " : " ") << "'" << base << ".dat' index " << k << " using 1:3 with lines lw 2 title '"
       << s.curves[k].front().model << "'";
  gp << "\nunset multiplot\n";
  return base + ".gp";
}

}  // namespace schlickbrdf_cli
