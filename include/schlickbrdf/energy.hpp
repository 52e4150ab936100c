#pragma once
// Energy checks (C++ only, no GLSL twin): directional albedo of every model by the adaptive
// Gauss-Kronrod integrator, the numeric normalization, the maximum albedo over incidence and
// the normal-incidence energy error of each normalization method.
//
// Directional albedo rho(theta_i) = integral over the upper hemisphere of f(L, V) cos(theta_v) dV.
// Both parametrizations reduce to a 1-D integral over the lobe cosine u with an analytic inner
// integral over the azimuth (docs/normalization.md derives both):
//  * reflect (u = R.V): V in polar coordinates (alpha, phi) around R, u = cos(alpha);
//    cos(theta_v) = a + b cos(phi), a = u cos(theta_i), b = sqrt(1-u^2) sin(theta_i), and
//        rho = coef integral_0^1 lobe(u) Phi(u) du,
//        Phi = 2 pi a (a >= b),  0 (a <= -b),  2 (a phi_m + b sin(phi_m)), phi_m = acos(-a/b).
//    Kink at u = sin(theta_i), where the lobe cone touches the horizon.
//  * half (u = N.H): change of variables V -> H, dV = 4 (V.H) dH, N.V = 2 (L.H) u - cos(theta_i);
//    L.H = A + B cos(phi), A = u cos(theta_i), B = sqrt(1-u^2) sin(theta_i); V is above the
//    horizon where L.H > K = cos(theta_i) / (2u), i.e. cos(phi) > t = (K - A) / B, so
//        rho = coef integral_0^1 lobe(u) Psi(u) du,
//        Psi = 8u [2 A^2 p + 4 A B s + B^2 (p + s cos(p))] - 4 cos(theta_i) [2 A p + 2 B s],
//    p = phi_m = acos(t) clamped to [0, pi], s = sin(p). Kinks at u = cos((pi/2 -+ theta_i)/2).
// The peak of a lobe of specularity n has width ~1/n in 1 - u; breakpoints at u = 1 - 4^j / n
// let the bisection start at the right scale, so n up to 1e8 needs no substitution.
// Accuracy: the integrand is evaluated in T; 1 - u near the peak carries a relative rounding of
// eps/(1 - u) ~ eps n, so ask for T = long double when n > 1e5 and 1e-10 matters.

#include <cmath>
#include <limits>

#include "energy_form.hpp"
#include "models.hpp"
#include "quadrature.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

template <class T>
struct albedo_result {
  T value;      // rho(theta_i) (or E(n) for coef = 1, theta_i = 0)
  T error;      // the integrator's error estimate, scaled like value
  int evaluations;
  bool converged;
};

namespace detail {

// Relative tolerance of the numeric normalization: 100x above double rounding, so the
// integrator meets it at every n (it reports converged = false where it cannot).
template <class T>
inline constexpr T numeric_norm_rel_tol = T(1e-13);
// Intervals allowed per integral: peaked lobes at n = 1e8 converge in about 60.
inline constexpr int albedo_max_intervals = 400;

// Integral over phi in [-pi, pi] of max(a + b cos(phi), 0), b >= 0.
template <class T>
T clamped_cosine_integral(T a, T b) {
  if (a >= b) return T(2) * pi_v<T> * a;
  if (a <= -b) return T(0);
  T t = -a / b;
  T phi_m = std::acos(t);
  return T(2) * (a * phi_m + b * std::sqrt(nonnegative(T(1) - t * t)));
}

// Measure of the phi in [-pi, pi] where a + b cos(phi) > 0, b >= 0.
template <class T>
T positive_cosine_measure(T a, T b) {
  if (a >= b) return T(2) * pi_v<T>;
  if (a <= -b) return T(0);
  return T(2) * std::acos(-a / b);
}

// Azimuthal integral of the reflect parametrization (see the file comment): cos(theta_v) =
// a + b cos(phi) clamped at the horizon.
template <class T>
T reflect_azimuthal(T u, T cos_i, T sin_i) {
  T a = u * cos_i;
  T b = std::sqrt(nonnegative(T(1) - u * u)) * sin_i;
  return clamped_cosine_integral(a, b);
}

// The same for the Neumann form: the integrand cos(theta_v) / max(cos_i, cos(theta_v)) is
// min(x, c) / c for x = a + b cos(phi) > 0, c = cos_i, i.e. (F(a) - F(a - c)) / c with
// F = clamped_cosine_integral; at grazing incidence (c = 0) its limit, the measure where x > 0.
// The difference cancels by about eps F / c: below 1e-12 for c >= 1e-3 (89.94 degrees) in double.
template <class T>
T reflect_neumann_azimuthal(T u, T cos_i, T sin_i) {
  T a = u * cos_i;
  T b = std::sqrt(nonnegative(T(1) - u * u)) * sin_i;
  if (!(cos_i > T(0))) return positive_cosine_measure(a, b);
  return (clamped_cosine_integral(a, b) - clamped_cosine_integral(a - cos_i, b)) / cos_i;
}

// G(k) = integral over phi of 4 x max(2 u x - k, 0), x = L.H = A + B cos(phi): the half-vector
// azimuthal integral with the threshold N.V > k - cos_i (the file comment's Psi is G(cos_i)).
template <class T>
T half_threshold_integral(T u, T A, T B, T k) {
  T K = k / (T(2) * u);
  T p;
  if (A - B >= K) {
    p = pi_v<T>;
  } else if (A + B <= K) {
    return T(0);
  } else {
    T t = (K - A) / B;
    t = t < T(1) ? (t > T(-1) ? t : T(-1)) : T(1);
    p = std::acos(t);
  }
  T s = std::sin(p);
  T c = std::cos(p);
  return T(8) * u * (T(2) * A * A * p + T(4) * A * B * s + B * B * (p + s * c)) -
         T(4) * k * (T(2) * A * p + T(2) * B * s);
}

// Azimuthal integral of the half-vector parametrization (see the file comment).
template <class T>
T half_azimuthal(T u, T cos_i, T sin_i) {
  if (!(u > T(0))) return T(0);
  T A = u * cos_i;
  T B = std::sqrt(nonnegative(T(1) - u * u)) * sin_i;
  return half_threshold_integral(u, A, B, cos_i);
}

// The same for the Neumann form: N.V = 2 u x - c, and 4 x N.V / max(c, N.V) integrates to
// (G(c) - G(2c)) / c; at grazing incidence its limit -dG/dk(0) = 8 (A phi_0 + B sin(phi_0)),
// phi_0 where x = 0.
template <class T>
T half_neumann_azimuthal(T u, T cos_i, T sin_i) {
  if (!(u > T(0))) return T(0);
  T A = u * cos_i;
  T B = std::sqrt(nonnegative(T(1) - u * u)) * sin_i;
  if (!(cos_i > T(0))) {
    if (!(B > T(0))) return A > T(0) ? T(8) * pi_v<T> * A : T(0);
    T t = -A / B;
    t = t < T(1) ? (t > T(-1) ? t : T(-1)) : T(1);
    T p = std::acos(t);
    return T(8) * (A * p + B * std::sin(p));
  }
  return (half_threshold_integral(u, A, B, cos_i) - half_threshold_integral(u, A, B, T(2) * cos_i)) / cos_i;
}

// Breakpoints: the kinks of the azimuthal factor and the peak scales 1 - 4^j / n; the Neumann
// form adds the kink where N.V = cos_i starts to cut the cone: u = cos(2 theta_i) (reflect, when
// theta_i < 45 degrees) or u = cos(theta_i) (half).
// Returns the count written into pts (capacity albedo_breakpoint_capacity; lobe_breakpoints adds 2).
inline constexpr int albedo_breakpoint_capacity = 44;
template <class T>
int albedo_breakpoints(parametrization param, energy_form form, T n, T theta_i, T* pts) {
  int count = 0;
  const bool neumann = form == energy_form::neumann;
  if (param == parametrization::reflect) {
    pts[count++] = std::sin(theta_i);
    if (neumann) pts[count++] = std::cos(T(2) * theta_i);  // outside (0, 1) is ignored by integrate()
  } else {
    pts[count++] = std::cos(T(0.5) * (T(0.5) * pi_v<T> - theta_i));
    pts[count++] = std::cos(T(0.5) * (T(0.5) * pi_v<T> + theta_i));
    if (neumann) pts[count++] = std::cos(theta_i);
  }
  T scale = T(1) / clamp_specularity(n);
  while (scale < T(1) && count < albedo_breakpoint_capacity - 2) {
    pts[count++] = T(1) - scale;
    scale *= T(4);
  }
  return count;
}

// Lobe angles where a lobe is not analytic, as breakpoints in u: the three-quadratic lobe's join
// u = cos(a) and the end of its support u = cos(b) (its second derivative jumps there; without
// them the integrator's error estimate was optimistic across the kinks: 3.6e-9 instead of 1e-13
// at n = 30). Points outside (0, 1) are ignored by integrate(). Appends to pts.
template <class T>
int lobe_breakpoints(lobe_kind l, T n, T* pts, int count) {
  if (l == lobe_kind::kuijk_blake) {
    const kuijk_blake_breaks<T> br = kuijk_blake_ab(n);
    pts[count++] = std::cos(br.a);
    pts[count++] = std::cos(br.b);
  }
  return count;
}

}  // namespace detail

namespace detail {

// The azimuthal factor of a parametrization and form (see the file comment).
template <class T>
T azimuthal_factor(parametrization param, energy_form form, T u, T cos_i, T sin_i) {
  const bool neumann = form == energy_form::neumann;
  if (param == parametrization::reflect)
    return neumann ? reflect_neumann_azimuthal(u, cos_i, sin_i) : reflect_azimuthal(u, cos_i, sin_i);
  return neumann ? half_neumann_azimuthal(u, cos_i, sin_i) : half_azimuthal(u, cos_i, sin_i);
}

// Directional albedo from the cosine and sine of the incidence (theta_i only places the
// breakpoints): max_albedo passes cos = 0, sin = 1 exactly at 90 degrees, the grazing limit.
template <class T>
albedo_result<T> albedo_from_incidence(model m, energy_form form, T n, T coef, T theta_i, T cos_i, T sin_i,
                                       T rel_tol) {
  const model_info& mi = info(m);
  auto integrand = [&](T u) { return lobe(mi.lobe, u, n) * azimuthal_factor(mi.param, form, u, cos_i, sin_i); };
  T pts[albedo_breakpoint_capacity];
  int np = albedo_breakpoints(mi.param, form, n, theta_i, pts);
  np = lobe_breakpoints(mi.lobe, n, pts, np);
  // Plain bisection (QAG): the integrand is smooth between the breakpoints, which put the peak's
  // scale in the initial partition; extrapolation has nothing to add, and the albedos stay as
  // they were measured against mpmath (docs/quadrature.md).
  integration_result<T> r =
      integrate(integrand, T(0), T(1), pts, np, T(0), rel_tol, albedo_max_intervals, quadrature_mode::adaptive);
  return {coef * r.value, coef * r.error, r.evaluations, r.converged};
}

// Albedo at theta_deg in [0, 90] degrees; at 90 the limit theta_i -> pi/2 (cos 0, sin 1), which
// exists and is not 0: half the reflect lobe stays above the horizon (integrand lobe * 2 sin(alpha)),
// the half-vector lobe keeps L.H > 0 (integrand lobe * 4 pi u (1 - u^2)).
template <class T>
albedo_result<T> albedo_at_deg(model m, energy_form form, T n, T coef, T theta_deg, T rel_tol) {
  const T theta_i = theta_deg * pi_v<T> / T(180);
  if (!(theta_deg < T(90))) return albedo_from_incidence(m, form, n, coef, T(0.5) * pi_v<T>, T(0), T(1), rel_tol);
  return albedo_from_incidence(m, form, n, coef, theta_i, std::cos(theta_i), std::sin(theta_i), rel_tol);
}

template <class T>
albedo_result<T> albedo_at_deg(model m, T n, T coef, T theta_deg, T rel_tol) {
  return albedo_at_deg(m, energy_form::plain, n, coef, theta_deg, rel_tol);
}

}  // namespace detail

// Directional albedo of model m with specularity n and coefficient coef at incidence theta_i
// (radians, [0, pi/2)), to relative tolerance rel_tol.
template <class T>
albedo_result<T> directional_albedo(model m, T n, T coef, T theta_i, T rel_tol) {
  return detail::albedo_from_incidence(m, energy_form::plain, n, coef, theta_i, std::cos(theta_i), std::sin(theta_i),
                                       rel_tol);
}

// The same in an energy form (energy_form.hpp).
template <class T>
albedo_result<T> directional_albedo(model m, energy_form form, T n, T coef, T theta_i, T rel_tol) {
  return detail::albedo_from_incidence(m, form, n, coef, theta_i, std::cos(theta_i), std::sin(theta_i), rel_tol);
}

// Normal-incidence energy E(n) of the un-normalized lobe by quadrature (method `numeric`).
// n is clamped into [specularity_min, specularity_max] like every other normalization (without
// it n = +infinity gave E = 0, so coef = infinity in double and NaN in float).
template <class T>
albedo_result<T> numeric_energy(model m, T n) {
  return directional_albedo(m, clamp_specularity(n), T(1), T(0), detail::numeric_norm_rel_tol<T>);
}

// Normalization by any method, `numeric` included (1 / numeric_energy).
template <class T>
T normalization(model m, norm_method method, T n) {
  if (method == norm_method::numeric) return supports(m, method) ? T(1) / numeric_energy(m, n).value : T(0);
  return norm_analytic(m, method, n);
}

// Signed normal-incidence energy error of a method, coef_method(n) E(n) - 1 (the paper's Fig. 6
// quantity is its absolute value), with E(n) measured by quadrature (numeric_energy), so the
// closed forms are checked rather than assumed.
template <class T>
T energy_error(model m, norm_method method, T n) {
  return normalization(m, method, n) * numeric_energy(m, n).value - T(1);
}

template <class T>
struct max_albedo_result {
  T theta_deg;  // incidence of the maximum, degrees in [0, 90]; 90 is the grazing limit
  T albedo;     // rho there
  int evaluations;
  bool converged;  // every albedo integral met its tolerance
};

namespace detail {

template <class T>
struct incidence_max {
  T theta_deg;
  T value;
};

// Grid of the scan that brackets a maximum over incidence: 0, 1, ..., 90 degrees. The albedo of
// every model varies on a scale of tens of degrees where it can exceed 1 (n < 1, broad lobes)
// and is monotone in each 1-degree cell elsewhere, so its global maximum lies in the two cells
// beside the best grid point (docs/edges.md; tests/test_energy_threshold.cpp checks it against a
// 0.25-degree scan).
inline constexpr int incidence_grid_points = 91;
// Golden-section stopping width, degrees: 1e-6, far below any angle the report prints; never
// below 4 ulps of 90 degrees (4e-5 in float), which a bracket of representable angles can reach.
template <class T>
inline constexpr T incidence_golden_tol_deg =
    T(1e-6) > T(360) * epsilon_v<T> ? T(1e-6) : T(360) * epsilon_v<T>;
// At most this many golden-section steps: a 2-degree bracket reaches 1e-6 degrees in 31.
inline constexpr int incidence_golden_max_steps = 64;

// Maximum of f on [lo, hi] (a bracket, unimodal inside) by golden section; the two ends (with
// their known values) are candidates too, so a maximum at 0 or 90 degrees is found as such.
template <class T, class F>
incidence_max<T> golden_section_max(F& f, incidence_max<T> lo, incidence_max<T> hi) {
  const T g = T(0.618033988749894848205);  // 1 / golden ratio
  T a = lo.theta_deg, b = hi.theta_deg;
  T x1 = b - g * (b - a), x2 = a + g * (b - a);
  T f1 = f(x1), f2 = f(x2);
  for (int k = 0; k < incidence_golden_max_steps && b - a > incidence_golden_tol_deg<T>; ++k) {
    if (f1 < f2) {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + g * (b - a), f2 = f(x2);
    } else {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - g * (b - a), f1 = f(x1);
    }
  }
  incidence_max<T> best = f1 > f2 ? incidence_max<T>{x1, f1} : incidence_max<T>{x2, f2};
  if (lo.value > best.value) best = lo;
  if (hi.value > best.value) best = hi;
  return best;
}

// Maximum of f(theta_deg) over [0, 90] degrees, the ends included (f evaluates them as limits):
// the best point of the 1-degree grid, then golden section on the two cells beside it. Never below
// the grid's best value. Deterministic; no heap.
template <class T, class F>
incidence_max<T> maximize_over_incidence(F& f) {
  incidence_max<T> grid[incidence_grid_points];
  int best = 0;
  for (int k = 0; k < incidence_grid_points; ++k) {
    grid[k] = {T(k), f(T(k))};
    if (grid[k].value > grid[best].value) best = k;
  }
  const int lo = best > 0 ? best - 1 : 0;
  const int hi = best < incidence_grid_points - 1 ? best + 1 : incidence_grid_points - 1;
  incidence_max<T> refined = golden_section_max(f, grid[lo], grid[hi]);
  return refined.value > grid[best].value ? refined : grid[best];
}

}  // namespace detail

// Maximum of rho(theta_i) over theta_i in [0, 90] degrees, 90 as the grazing limit: a 1-degree
// scan brackets it, golden section refines it to 1e-6 degrees (detail::maximize_over_incidence).
// Deterministic. Do not assume normal incidence is the maximum: half-vector lobes peak elsewhere.
template <class T>
max_albedo_result<T> max_albedo(model m, energy_form form, T n, T coef, T rel_tol) {
  int evals = 0;
  bool ok = true;
  auto rho = [&](T theta_deg) {
    albedo_result<T> r = detail::albedo_at_deg(m, form, n, coef, theta_deg, rel_tol);
    evals += r.evaluations;
    ok = ok && r.converged;
    return r.value;
  };
  const detail::incidence_max<T> best = detail::maximize_over_incidence<T>(rho);
  return {best.theta_deg, best.value, evals, ok};
}

// The plain form's (the paper's).
template <class T>
max_albedo_result<T> max_albedo(model m, T n, T coef, T rel_tol) {
  return max_albedo(m, energy_form::plain, n, coef, rel_tol);
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
