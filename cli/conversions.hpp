#pragma once
// Parameter conversions in the CLI (`schlickbrdf convert`) and the report's section 10: every
// model's Phong exponent and GGX alpha over n, with the round trips measured
// (include/schlickbrdf/conversion.hpp has the criterion).

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <schlickbrdf/conversion.hpp>

namespace schlickbrdf_cli {

// "ggx" (its alpha) or a model name (its specularity; `phong`: the Phong exponent).
std::optional<schlickbrdf::conversion_family> find_conversion_family(const std::string& name);
// Empty when x is a valid parameter of the family, else one line saying why not.
std::string check_conversion_parameter(schlickbrdf::conversion_family family, double x);

struct conversion_row {
  std::string model;
  double n = 0;
  double phong = 0, alpha = 0;                  // phong_exponent_equivalent, ggx_alpha_equivalent
  double phong_round_trip = 0, alpha_round_trip = 0;  // |n back / n - 1| through each inverse
  bool converged = true;
};
struct conversion_section {
  std::vector<double> table_n;      // the table's specularities
  std::vector<conversion_row> rows;  // model-major
  std::vector<double> curve_n;       // the plot's specularities
  std::vector<std::vector<conversion_row>> curves;  // per model, one per curve_n
  double worst_round_trip = 0;
};

conversion_section measure_conversions();
void print_conversions_markdown(std::ostream& md, const conversion_section& s);
// conversions.dat and conversions.gp in dir; returns the script's path.
std::string write_conversion_plot_files(const std::string& dir, const conversion_section& s);

}  // namespace schlickbrdf_cli
