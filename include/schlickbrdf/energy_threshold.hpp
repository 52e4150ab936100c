#pragma once
// Energy thresholds (C++ only, no GLSL twin): the specularity n* at which a model, normalized by
// a method, starts to reflect more than it receives at some incidence, found by bisection on
// log n instead of being read off a grid.
//
// The quantity. rho_n(theta) is the directional albedo with coef = normalization(m, method, n).
// With the accurate method rho_n(0) = 1 for every n, so max rho - 1 is >= 0 everywhere and only
// touches 0: no sign to bisect on. The gain ratio
//     q_n(theta) = (rho_n(theta) - 1) / (1 - cos theta)
// has the sign of rho - 1 and a finite limit at theta = 0 (rho - 1 is of order theta^2 there:
// -1 + (pi/2) coef lobe(0+) for a reflect model, the rest of the lobe staying above the horizon),
// so G(n) = max over theta in [0, 90] degrees of q_n is continuous in n and changes sign where the
// model starts to gain, whether the new maximum appears away from normal incidence (G crosses 0 at
// an interior theta, modified_schlick) or grows out of it (the curvature at theta = 0 changes sign,
// modified_schlick_half). G(n) > 0 exactly when max rho_n > 1 somewhere (for a method that is not
// exact at normal incidence too: rho_n(0) > 1 makes q_n blow up to +infinity at 0).
//
// How it is evaluated.
//  * q_n near 0 cancels: rho is accurate to about 1e-13, so q_n(theta) carries 1e-13 / (1 - cos
//    theta) of noise (7e-10 at 1 degree, 3e-9 at 0.5). The limit q_n(0) is the cubic through q_n at
//    h = 0.5, 1, 1.5, 2 degrees, extrapolated: truncation q h^4 = 6e-9 q (h in radians),
//    rounding 15 x 3e-9. It needs q_n smooth on that stencil: at small n the rational lobes have
//    a feature of width ~n at u = 0 and it is off by up to 1.5e-2 at n = 0.05, where q_n(0) is
//    near -1 and its sign is not in doubt. On (0, 1) degree q_n is the straight line from q_n(0)
//    to q_n(1): structure finer than 1 degree next to normal incidence is not resolved (it would
//    change G by less than q'' (1 degree)^2 / 4 = 8e-5 q'').
//  * G(n): detail::maximize_over_incidence (energy.hpp), a 1-degree scan of [0, 90] and golden
//    section on the two cells beside the best grid point, with theta = 90 the grazing limit.
//  * n*: the gain's sign on a log grid of threshold_scan_per_decade points per decade from n_hi
//    down to n_lo brackets the highest crossing; bisection on log n (robust where G jumps, as it
//    does for a method that is not exact at normal incidence) narrows it to threshold_rel_width.
// Accuracy: use double or long double; in float the albedo's rounding (1e-6) swamps q_n near 0.

#include <cmath>

#include "energy.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

enum class threshold_outcome {
  found,             // the gain changes sign at n in [n_lo, n_hi]
  never_gains,       // max albedo <= 1 at every n of the scan
  gains_everywhere,  // max albedo > 1 at every n of the scan
};

template <class T>
struct energy_threshold_result {
  threshold_outcome outcome;
  T n;              // found: n*, to relative threshold_rel_width; otherwise 0
  T theta_deg;      // found: incidence of the maximum of the gain ratio on the gaining side of n*
                    // (where the albedo first exceeds 1); 0 is normal incidence, 90 grazing
  bool gains_below; // found: the model gains for n just below n* (true) or just above it (false)
  int crossings;    // sign changes of the gain on the scan; > 1: n is the highest of them
  T n_lo, n_hi;     // the range searched
  int integrals;    // albedo integrals evaluated
  bool converged;   // every integral met its tolerance
};

namespace detail {

// Albedo tolerance of the threshold search: 1e-13 (the numeric normalization's, met at every n)
// keeps the noise of q_n at 1 degree near 7e-10; never below 200 eps, which the integrator can
// meet in every type (its floor is 50 eps).
template <class T>
inline constexpr T threshold_albedo_rel_tol =
    T(1e-13) > T(200) * epsilon_v<T> ? T(1e-13) : T(200) * epsilon_v<T>;
// Points per decade of the bracketing scan on n: with its accurate method every model's gain
// changes sign at most once in [1e-2, 1e2] (tests/test_energy_threshold.cpp checks the crossing
// count; the report searches [1e-3, 1e4]). Two crossings inside one cell of the scan (a fitted
// normalization whose error changes sign twice within half a decade) would be missed; `crossings`
// counts the ones seen.
inline constexpr int threshold_scan_per_decade = 2;
// The bisection stops when n_hi / n_lo - 1 is below this: 1e-7, 7 digits of the search (4 are
// claimed and tested: the gain shows at n* (1 - 1e-4) and is gone at n* (1 + 1e-4));
// never below 4 eps, where the geometric mean of two neighbouring values is one of them (float).
template <class T>
inline constexpr T threshold_rel_width = T(1e-7) > T(4) * epsilon_v<T> ? T(1e-7) : T(4) * epsilon_v<T>;
// At most this many bisection steps: 1e-7 of the widest bracket (a decade) needs 25.
inline constexpr int threshold_max_bisections = 64;
// Step of the extrapolation of q_n to theta = 0, degrees (see the file comment).
template <class T>
inline constexpr T gain_limit_step_deg = T(0.5);

// Evaluates the gain ratio's maximum G(n) for one model and method; counts the integrals.
template <class T>
class gain_probe {
 public:
  gain_probe(model m, norm_method method) : m_(m), method_(method) {}

  // max over theta in [0, 90] degrees of q_n, with its angle.
  incidence_max<T> max_gain_ratio(T n) {
    const T coef = normalization(m_, method_, n);
    const T q0 = ratio_at_normal(n, coef);
    const T q1 = ratio(n, coef, T(1));
    auto q = [&](T theta_deg) {
      if (theta_deg < T(1)) return q0 + (q1 - q0) * theta_deg;
      return ratio(n, coef, theta_deg);
    };
    return maximize_over_incidence<T>(q);
  }

  // The limit of q_n at theta = 0: the cubic through q_n at 1, 2, 3, 4 steps, extrapolated.
  T ratio_at_normal(T n, T coef) {
    const T h = gain_limit_step_deg<T>;
    const T q1 = ratio(n, coef, h), q2 = ratio(n, coef, T(2) * h);
    const T q3 = ratio(n, coef, T(3) * h), q4 = ratio(n, coef, T(4) * h);
    return T(4) * q1 - T(6) * q2 + T(4) * q3 - q4;
  }

  int integrals() const { return integrals_; }
  bool converged() const { return converged_; }

 private:
  // q_n(theta) = (rho - 1) / (1 - cos theta), theta in (0, 90] degrees.
  T ratio(T n, T coef, T theta_deg) {
    albedo_result<T> r = albedo_at_deg(m_, n, coef, theta_deg, threshold_albedo_rel_tol<T>);
    ++integrals_;
    converged_ = converged_ && r.converged;
    const T half_sin = std::sin(theta_deg * pi_v<T> / T(360));
    const T one_minus_cos = T(2) * half_sin * half_sin;  // 1 - cos theta without cancellation
    return (r.value - T(1)) / one_minus_cos;
  }

  model m_;
  norm_method method_;
  int integrals_ = 0;
  bool converged_ = true;
};

// The scan's bracket: the highest pair of neighbouring grid values of n whose gains differ.
template <class T>
struct threshold_bracket {
  T below, above;    // n values, below < above
  bool gains_below;  // the gain at `below`
  bool found;
  bool any_gain, any_no_gain;
  int crossings;
};

// n_lo and n_hi are in the specularity domain (energy_threshold clamps them), so there are at
// most 16 decades; n_lo >= n_hi scans n_hi alone.
template <class T>
threshold_bracket<T> scan_for_threshold(gain_probe<T>& probe, T n_lo, T n_hi) {
  threshold_bracket<T> b{n_lo, n_hi, false, false, false, false, 0};
  const T decades = n_lo < n_hi ? std::log10(n_hi / n_lo) : T(0);
  const int steps = static_cast<int>(std::ceil(decades * T(threshold_scan_per_decade)));
  T upper_n = n_hi;
  bool upper_gain = probe.max_gain_ratio(n_hi).value > T(0);
  (upper_gain ? b.any_gain : b.any_no_gain) = true;
  for (int k = 1; k <= steps; ++k) {
    const T n = k == steps ? n_lo : n_hi * std::pow(T(10), -decades * T(k) / T(steps));
    const bool gain = probe.max_gain_ratio(n).value > T(0);
    (gain ? b.any_gain : b.any_no_gain) = true;
    if (gain != upper_gain) {
      ++b.crossings;
      if (!b.found) b.below = n, b.above = upper_n, b.gains_below = gain, b.found = true;
    }
    upper_n = n, upper_gain = gain;
  }
  return b;
}

}  // namespace detail

// The energy threshold of model m normalized by `method`, searched in [n_lo, n_hi] (0 < n_lo <
// n_hi; both are clamped into the specularity domain, n_lo >= n_hi tests n_hi alone, validate
// first; the result's n_lo, n_hi are the clamped ones): the highest n where max over incidence
// of the albedo crosses 1, to relative threshold_rel_width (the file comment says how). The
// angle is where the gain ratio peaks on the gaining side, so where the albedo first exceeds 1.
// Each evaluation of the gain costs about 100 albedo integrals; the search about 40 of those.
template <class T>
energy_threshold_result<T> energy_threshold(model m, norm_method method, T n_lo, T n_hi) {
  n_lo = clamp_specularity(n_lo);  // like every normalization; NaN becomes the minimum
  n_hi = clamp_specularity(n_hi);
  detail::gain_probe<T> probe(m, method);
  detail::threshold_bracket<T> b = detail::scan_for_threshold(probe, n_lo, n_hi);
  energy_threshold_result<T> r{threshold_outcome::found, T(0), T(0), b.gains_below, b.crossings,
                               n_lo, n_hi, 0, true};
  if (!b.found) {
    r.outcome = b.any_gain ? threshold_outcome::gains_everywhere : threshold_outcome::never_gains;
  } else {
    T lo = b.below, hi = b.above;
    for (int k = 0; k < detail::threshold_max_bisections; ++k) {
      if (!(hi / lo - T(1) > detail::threshold_rel_width<T>)) break;
      const T mid = std::sqrt(lo * hi);
      const bool gain = probe.max_gain_ratio(mid).value > T(0);
      (gain == b.gains_below ? lo : hi) = mid;
    }
    r.n = std::sqrt(lo * hi);
    r.theta_deg = probe.max_gain_ratio(b.gains_below ? lo : hi).theta_deg;
  }
  r.integrals = probe.integrals();
  r.converged = probe.converged();
  return r;
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
