#pragma once
// Fidelity to Phong (`schlickbrdf fidelity`, the report's section 9): how faithfully every
// approximating lobe reproduces cos^n, measured at normal incidence (L = N, so the angle theta
// between V and the mirror direction R = N is the lobe angle of the reflect models and twice it
// for the half-vector ones), and the paper's three qualitative claims tested against the numbers.

#include <ostream>
#include <string>
#include <vector>

#include <schlickbrdf/models.hpp>

namespace schlickbrdf_cli {

// One approximating lobe: a row of fidelity_lobes (fidelity.cpp). shape(mu, p) is its value at
// normal incidence for V at cos(theta) = mu and parameter p, 1 at the peak for a cos^n stand-in
// (the modified Schlick lobe peaks at 1.024, as the paper writes it); usual(n) is the parameter
// that stands for Phong's n by the usual rule; width(p) the scale of 1 - mu of its highlight.
struct fidelity_lobe {
  const char* name;
  double (*shape)(double mu, double p);
  double (*usual)(double n);
  double (*width)(double p);
  double p_min, p_max;    // the parameter's range (the best fit is searched in it)
  bool self_normalized;   // true: shape is a BRDF normalized as it is (GGX's D V); false: divided by its energy
  bool peak_is_scale;     // true: the metrics compare shape / shape(1) (GGX); false: shape itself
};

// The rows, in table order.
const std::vector<fidelity_lobe>& fidelity_lobes();

// The metrics of one lobe at parameter p against cos^n.
struct fidelity_metrics {
  double p = 0;
  double core_error = 0;      // max |lobe / cos^n - 1| where cos^n >= 0.5 (the highlight core)
  double visible_error = 0;   // the same where cos^n >= 0.01
  double hwhm_ratio = 0;      // half width at half maximum of the lobe over Phong's (angles)
  double outside = 0;         // fraction of the normalized lobe's energy outside Phong's 1% contour
  double accurate_to = 0;     // the level of cos^n down to which the relative error stays <= claim_accuracy
                              // (0.01: all of the visible highlight)
  bool found = true;          // (best fit) a root of the criterion was found in [p_min, p_max]
};

struct fidelity_row {
  std::string lobe;
  double n = 0;
  fidelity_metrics usual;  // at the usual parameter
  fidelity_metrics best;   // at the best-matching parameter (least squares, fidelity.cpp)
};

struct fidelity_claim {
  std::string claim;    // the paper's words
  std::string verdict;  // "supported", "not supported" or "not measured"
  std::string number;   // the measured numbers that decide it
};

struct fidelity_section {
  std::vector<double> n_values;
  std::vector<double> phong_outside;  // cos^n's own energy fraction outside its 1% contour, per n
  std::vector<fidelity_row> rows;     // lobe-major, then n
  std::vector<fidelity_claim> claims;
};

// The thresholds of the claims, named: a lobe reproduces a region "accurately" when its maximum
// relative error there is at most 10% (the paper's own figure for Schlick's epicentre); it "falls
// to zero unnaturally slowly" when its normalized energy outside Phong's 1% contour is more than
// twice cos^n's own (a tail that carries twice the energy the reference leaves outside it).
constexpr double claim_accuracy = 0.10;
constexpr double claim_slow_tail_factor = 2.0;

fidelity_section measure_fidelity();
std::vector<fidelity_claim> judge_claims(const fidelity_section& s);

void print_fidelity_text(std::ostream& out, const fidelity_section& s);
std::string fidelity_json(const fidelity_section& s);
void print_fidelity_markdown(std::ostream& md, const fidelity_section& s);
// fidelity_n<N>.dat, .gp per n in dir; the scripts' names (to run through gnuplot).
std::vector<std::string> write_fidelity_plot_files(const std::string& dir, const fidelity_section& s);

}  // namespace schlickbrdf_cli
