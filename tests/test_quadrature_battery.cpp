// The quadrature battery (tests/quadrature_battery.hpp, from tools/quadrature_battery.py): 40
// standard test integrals with exact values, each integrated with relative and with absolute
// tolerances 1e-6, 1e-8, 1e-10, 1e-12 and 1000 intervals, in both modes of integrate().
// Checked per run of the default mode, quadrature_mode::extrapolate (docs/quadrature.md has the
// table and the comparison with scipy's QAGS):
//   - converged: the value is within the requested tolerance of the exact value;
//   - the estimate bounds the true error (honesty);
// both wherever the sampling resolved the integrand's features: a case with a narrow feature (a
// peak of width w at c, from the battery's table) is resolved in a run when some node the
// integrator evaluated lies within w of c; a peak no node has seen cannot be estimated by any
// rule (kahaner_21's third peak at 1e-6, the 4^-20 peak at its first panel). A run flagged
// `roundoff` (rounding limited the accuracy, e.g. 1e-14 relative asked of x^-0.9 log(1/x)) is
// never converged, and its estimate must bound the true error too. The plain mode
// (quadrature_mode::adaptive) is run and printed for the comparison, not checked here: its known
// limits are in quadrature.hpp. Evaluation counts are printed per run and summed per mode.
// SCHLICKBRDF_QUADRATURE_BATTERY_OUT=<file> writes every run as JSON lines for
// tools/compare_quadrature_scipy.py.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>

#include "schlickbrdf/quadrature.hpp"

namespace sb = schlickbrdf;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Kahaner's 17th and 18th integrands and the 21st's three peaks, too long for one table line.
double sinc_squared(double x) {
  const double t = 50.0 * kPi * x;
  const double s = std::sin(t) / t;
  return 50.0 * s * s;
}
double kahaner18(double x) {
  return std::cos(std::cos(x) + 3 * std::sin(x) + 2 * std::cos(2 * x) + 3 * std::sin(2 * x) + 3 * std::cos(3 * x));
}
double kahaner21(double x) {
  double s = 0;
  for (int i = 1; i <= 3; ++i) s += 1.0 / std::cosh(std::pow(20.0, i) * (x - 2.0 * i / 10.0));
  return s;
}

struct battery_case {
  const char* name;
  double (*f)(double);
  double a, b;
  long double exact;
  const char* provenance;
  double point;    // the user's breakpoint, when has_point
  bool has_point;
  double feature_centre;  // the narrowest feature (a peak): centre and width; width 0: none
  double feature_width;
};

#include "quadrature_battery.hpp"

constexpr double kTolerances[] = {1e-6, 1e-8, 1e-10, 1e-12};
constexpr int kMaxIntervals = 1000;

// The value of a converged run may exceed the tolerance by the rounding of the exact value's
// conversion and of the sum: 4 ulps of |exact| in double.
constexpr long double kRoundingUlps = 4;

struct run {
  const battery_case* c;
  bool relative;  // tolerance on rel_tol (abs_tol 0), else on abs_tol (rel_tol 0)
  double tol;
  sb::quadrature_mode mode;
  sb::integration_result<double> r;
  long double true_error;
  bool resolved;  // no feature, or a node within its width (see the top)
};

run integrate_case(const battery_case& c, bool relative, double tol, sb::quadrature_mode mode) {
  const double* pts = c.has_point ? &c.point : nullptr;
  double nearest = std::numeric_limits<double>::infinity();  // node distance to the feature
  auto f = [&c, &nearest](double x) {
    nearest = std::fmin(nearest, std::fabs(x - c.feature_centre));
    return c.f(x);
  };
  run out{&c, relative, tol, mode, sb::integrate(f, c.a, c.b, pts, c.has_point ? 1 : 0, relative ? 0.0 : tol,
                                                 relative ? tol : 0.0, kMaxIntervals, mode),
          0, true};
  out.true_error = std::fabs(static_cast<long double>(out.r.value) - c.exact);
  out.resolved = !(c.feature_width > 0) || nearest <= c.feature_width;
  return out;
}

long double slack(const battery_case& c) {
  return kRoundingUlps * static_cast<long double>(std::numeric_limits<double>::epsilon()) * std::fabs(c.exact);
}

long double requested(const run& x) {
  return x.relative ? x.tol * std::fabs(x.c->exact) : x.tol;
}

const char* mode_name(sb::quadrature_mode m) { return m == sb::quadrature_mode::adaptive ? "adaptive" : "extrapolate"; }

// A JSON number, or null for NaN and infinities (JSON has neither).
std::string json_number(long double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17Lg", v);
  return buf;
}

void write_json(std::ofstream& out, const run& x) {
  out << "{\"case\": \"" << x.c->name << "\", \"mode\": \"" << mode_name(x.mode) << "\", \"relative\": "
      << (x.relative ? "true" : "false") << ", \"tol\": " << json_number(x.tol) << ", \"value\": " << json_number(x.r.value)
      << ", \"error\": " << json_number(x.r.error) << ", \"true_error\": " << json_number(x.true_error)
      << ", \"evaluations\": " << x.r.evaluations << ", \"converged\": " << (x.r.converged ? "true" : "false")
      << ", \"roundoff\": " << (x.r.roundoff ? "true" : "false") << "}\n";
}

}  // namespace

TEST_CASE("quadrature battery: converged runs meet the tolerance and every estimate bounds the true error",
          "[quadrature][battery]") {
  const char* out_path = std::getenv("SCHLICKBRDF_QUADRATURE_BATTERY_OUT");
  std::ofstream json;
  if (out_path != nullptr && *out_path != '\0') json.open(out_path);
  for (sb::quadrature_mode mode : {sb::quadrature_mode::extrapolate, sb::quadrature_mode::adaptive}) {
    long evaluations = 0;
    int runs = 0, converged = 0, honest = 0, within = 0, unresolved = 0, roundoff = 0;
    for (const battery_case& c : kBattery)
      for (bool relative : {true, false})
        for (double tol : kTolerances) {
          const run x = integrate_case(c, relative, tol, mode);
          if (json.is_open()) write_json(json, x);
          ++runs;
          evaluations += x.r.evaluations;
          const bool is_honest = x.true_error <= static_cast<long double>(x.r.error) + slack(c);
          const bool is_within = x.true_error <= requested(x) + slack(c);
          honest += is_honest;
          converged += x.r.converged;
          within += x.r.converged && is_within;
          unresolved += !x.resolved;
          roundoff += x.r.roundoff;
          std::printf("quadrature battery: | %s | %s | %s %g | %s%s%s | error %.2e | true %.2Le | %d evaluations |%s%s\n",
                      mode_name(mode), c.name, relative ? "rel" : "abs", tol, x.r.converged ? "converged" : "not converged",
                      x.r.roundoff ? ", roundoff" : "", x.resolved ? "" : ", feature unseen", x.r.error, x.true_error,
                      x.r.evaluations, is_honest ? "" : " estimate below the true error",
                      x.r.converged && !is_within ? " outside the tolerance" : "");
          INFO(c.name << " (" << c.provenance << "), " << mode_name(mode) << ", " << (relative ? "relative" : "absolute")
                      << " tolerance " << tol << ": value " << x.r.value << ", exact " << static_cast<double>(c.exact)
                      << ", estimate " << x.r.error << ", true error " << static_cast<double>(x.true_error) << ", "
                      << x.r.evaluations << " evaluations, converged " << x.r.converged << ", roundoff "
                      << x.r.roundoff);
          if (mode == sb::quadrature_mode::extrapolate && x.resolved) {
            if (x.r.converged) CHECK(is_within);
            CHECK(is_honest);
          }
        }
    std::printf("quadrature battery: %s: %d runs, %d converged (%d within the tolerance), %d honest estimates, "
                "%d with an unseen feature, %d flagged roundoff, %ld evaluations\n",
                mode_name(mode), runs, converged, within, honest, unresolved, roundoff, evaluations);
  }
}
