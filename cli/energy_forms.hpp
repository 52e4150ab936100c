#pragma once
// Energy forms side by side (the report's section 11; docs/energy-forms.md): for every model, form
// and coefficient choice, the worst gain and the worst loss of the directional albedo over
// incidence for n across the supported range, the compensated material's deviation from 1, and
// albedo-against-incidence curves for the plots.

#include <string>
#include <vector>

#include <schlickbrdf/compensation.hpp>

namespace schlickbrdf_cli {

// One way to make a material: form, conserving or not, compensated or not.
struct energy_variant {
  const char* label;
  schlickbrdf::energy_options options;
};

// The variants of the table, in column order.
const std::vector<energy_variant>& energy_variants();

// Worst values of one (model, variant) over the n sweep.
struct energy_extreme {
  double value = 0;  // the albedo
  double n = 0;      // where
  double theta_deg = 0;
};

struct energy_form_row {
  std::string model;
  std::string variant;
  energy_extreme gain;  // the largest albedo over n and theta_i in [0, 89] degrees
  energy_extreme loss;  // the smallest
  double compensation_share = 0;  // mean over n of 1 - E_avg of the base: the light the Kulla-Conty lobe carries
  double deviation = 0;           // max |albedo - 1| over n and theta_i (compensated variants: the fit's error)
};

struct energy_curve {
  std::string model;
  std::vector<std::string> columns;       // "<variant> n=<n>"
  std::vector<std::vector<double>> rows;  // [theta index][column]
};

struct energy_forms_section {
  std::vector<double> n_values;
  std::vector<double> theta_deg;
  std::vector<energy_form_row> rows;  // model-major, then variant
  std::vector<energy_curve> curves;   // one per model
  double worst_compensated = 0;       // max |albedo - 1| of the compensated conserving variants
  double seconds = 0;
};

energy_forms_section measure_energy_forms();
void print_energy_forms_markdown(std::ostream& md, const energy_forms_section& s);
// The .dat and .gp files of the curves in dir; returns the gnuplot scripts to run.
std::vector<std::string> write_energy_forms_plot_files(const std::string& dir, const energy_forms_section& s);

}  // namespace schlickbrdf_cli
