// Known values of the fast normalizations (<model>_norm_fast beside each lobe): their relative error against the
// exact <model>_norm on [1, 1e4] and outside it, finiteness and positivity for every n, and the
// float instantiation (the GLSL twin's arithmetic) against the double one.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <schlickbrdf/models.hpp>

namespace sb = schlickbrdf;

namespace {

// The accuracy every fast normalization must reach on [1, 1e4] (the requirement).
constexpr double required_rel_error = 1e-4;
// Log-grid sizes: 12001 points on [1, 1e4] (3000 per decade, the fit's own grid density, so
// the maximum between two points exceeds the grid maximum by far less than the 5% margin of
// the bounds); 3001 on [1e-3, 1), 4001 on (1e4, 1e8], 16001 on [1e-6, 1e10].
constexpr int grid_in = 12001;
constexpr int grid_lo = 3001;
constexpr int grid_hi = 4001;
constexpr int grid_all = 16001;
// Float vs double of the same fast form: every one of its ~16 roundings (coefficients rounded to
// float included) is at most eps/2 relative to its own term, and the terms add up to at most
// `condition` times the result; measured at most 1.0 FLT_EPSILON times the condition, so 4
// leaves room for a different libm logf.
constexpr double float_tracking_eps = 4;

struct fast_case {
  const char* name;
  double (*fast_double)(double);
  float (*fast_float)(float);
  double (*exact)(double);
  // Stated bounds of the relative error and the condition number of the final sum
  // (<model>_norm_fast_accuracy beside each lobe; docs/fast_norm.md).
  sb::fast_norm_accuracy stated;
};

// Every model of the list that has a fast normalization.
std::vector<fast_case> fast_cases() {
  std::vector<fast_case> v;
  sb::for_each_model([&](auto tag) {
    using traits = sb::model_traits<decltype(tag)::value>;
    if constexpr (traits::has_fast_norm)
      v.push_back({sb::info(traits::id).name, traits::template norm_fast<double>, traits::template norm_fast<float>,
                   traits::template norm<double>, traits::fast_accuracy});
  });
  return v;
}

// i-th of `count` points spaced evenly in log10 from lo to hi (both included).
double log_point(double lo, double hi, int i, int count) {
  double t = double(i) / double(count - 1);
  return std::pow(10.0, std::log10(lo) + (std::log10(hi) - std::log10(lo)) * t);
}

// Worst relative error of the fast form against the exact double normalization on a log grid,
// in double (the fast form evaluated at n) and in float (at float(n), compared with the exact
// value at the same, rounded, n). Points equal to an excluded end are skipped.
struct worst_point {
  double err = 0, n = 0, fast = 0, exact = 0;
};

worst_point worst_error(const fast_case& fc, bool in_float, double lo, double hi, int count, bool skip_lo,
                        bool skip_hi) {
  worst_point w;
  for (int i = 0; i < count; ++i) {
    if ((skip_lo && i == 0) || (skip_hi && i == count - 1)) continue;
    double n = log_point(lo, hi, i, count);
    double fast = fc.fast_double(n);
    if (in_float) {
      n = double(float(n));
      fast = double(fc.fast_float(float(n)));
    }
    double exact = fc.exact(n);
    double err = std::abs(fast / exact - 1);
    if (!(err <= w.err)) w = {err, n, fast, exact};  // NaN counts as the worst
  }
  return w;
}

// "<type> <range>: worst at n = ..., fast = ..., exact = ..., rel. error = ..." for INFO.
std::string describe(bool in_float, const char* range, const worst_point& w) {
  std::ostringstream os;
  os << std::setprecision(10) << (in_float ? "float" : "double") << range << ": worst at n = " << w.n
     << ", fast = " << w.fast << ", exact = " << w.exact << ", rel. error = " << w.err;
  return os.str();
}

}  // namespace

TEST_CASE("fast_norm: relative error against the exact normalization on 1 to 1e4 is below the stated bound",
          "[known_values][fast_norm]") {
  for (const fast_case& fc : fast_cases()) {
    CAPTURE(fc.name, fc.stated.in_range);
    CHECK(fc.stated.in_range < required_rel_error);
    for (bool in_float : {false, true}) {
      worst_point w = worst_error(fc, in_float, 1, 1e4, grid_in, false, false);
      INFO(describe(in_float, "", w));
      CHECK(w.err <= fc.stated.in_range);
    }
  }
}

TEST_CASE("fast_norm: documented accuracy outside 1 to 1e4", "[known_values][fast_norm]") {
  for (const fast_case& fc : fast_cases()) {
    CAPTURE(fc.name, fc.stated.below, fc.stated.above);
    for (bool in_float : {false, true}) {
      worst_point lo = worst_error(fc, in_float, 1e-3, 1, grid_lo, false, true);
      INFO(describe(in_float, " on [1e-3, 1)", lo));
      CHECK(lo.err <= fc.stated.below);
      worst_point hi = worst_error(fc, in_float, 1e4, 1e8, grid_hi, true, false);
      INFO(describe(in_float, " on (1e4, 1e8]", hi));
      CHECK(hi.err <= fc.stated.above);
    }
  }
}

TEST_CASE("fast_norm: finite and positive for every n, in double and float", "[known_values][fast_norm]") {
  // Outside the clamp domain [1e-6, 1e10] and special values: clamped like the exact ones. The
  // float list holds only float values (converting 1e300 to float would be undefined).
  using dlim = std::numeric_limits<double>;
  using flim = std::numeric_limits<float>;
  const double double_specials[] = {0.0, -0.0, -1.0, -dlim::infinity(), dlim::infinity(), dlim::quiet_NaN(),
                                    dlim::denorm_min(), 1e-300, 1e-7, 1e11, 1e300, dlim::max()};
  const float float_specials[] = {0.0f, -0.0f, -1.0f, -flim::infinity(), flim::infinity(), flim::quiet_NaN(),
                                  flim::denorm_min(), flim::min(), 1e-7f, 1e11f, 1e30f, flim::max()};
  for (const fast_case& fc : fast_cases()) {
    CAPTURE(fc.name);
    int bad = 0;
    double first_bad_n = 0, first_bad_value = 0;
    const char* first_bad_type = "";
    auto check = [&](double n, double value, const char* type) {
      if (std::isfinite(value) && value > 0) return;
      if (bad++ == 0) {
        first_bad_n = n;
        first_bad_value = value;
        first_bad_type = type;
      }
    };
    for (int i = 0; i < grid_all; ++i) {
      double n = log_point(1e-6, 1e10, i, grid_all);
      check(n, fc.fast_double(n), "double");
      float nf = float(n);
      check(double(nf), double(fc.fast_float(nf)), "float");
    }
    for (double n : double_specials) check(n, fc.fast_double(n), "double");
    for (float nf : float_specials) check(double(nf), double(fc.fast_float(nf)), "float");
    INFO(std::setprecision(10) << "first failure (" << first_bad_type << ") at n = " << first_bad_n << ": "
                               << first_bad_value);
    CHECK(bad == 0);
  }
}

TEST_CASE("fast_norm: float tracks double within a few eps times the condition number",
          "[known_values][fast_norm]") {
  for (const fast_case& fc : fast_cases()) {
    CAPTURE(fc.name, fc.stated.condition);
    const double tol = float_tracking_eps * double(FLT_EPSILON) * fc.stated.condition;
    worst_point w;
    for (int i = 0; i < grid_all; ++i) {
      float nf = float(log_point(1e-6, 1e10, i, grid_all));
      double d = fc.fast_double(double(nf));
      double f = double(fc.fast_float(nf));
      double err = std::abs(f / d - 1);
      if (!(err <= w.err)) w = {err, double(nf), f, d};
    }
    INFO(std::setprecision(10) << "worst at n = " << w.n << ": float " << w.fast << ", double " << w.exact
                               << ", rel. difference " << w.err << " = " << w.err / double(FLT_EPSILON)
                               << " FLT_EPSILON, tolerance " << tol);
    CHECK(w.err <= tol);
  }
}
