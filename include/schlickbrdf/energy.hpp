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

// Azimuthal integral of the reflect parametrization (see the file comment).
template <class T>
T reflect_azimuthal(T u, T cos_i, T sin_i) {
  T a = u * cos_i;
  T b = std::sqrt(nonnegative(T(1) - u * u)) * sin_i;
  if (a >= b) return T(2) * pi_v<T> * a;
  if (a <= -b) return T(0);
  T t = -a / b;
  T phi_m = std::acos(t);
  return T(2) * (a * phi_m + b * std::sqrt(nonnegative(T(1) - t * t)));
}

// Azimuthal integral of the half-vector parametrization (see the file comment).
template <class T>
T half_azimuthal(T u, T cos_i, T sin_i) {
  if (!(u > T(0))) return T(0);
  T A = u * cos_i;
  T B = std::sqrt(nonnegative(T(1) - u * u)) * sin_i;
  T K = cos_i / (T(2) * u);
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
         T(4) * cos_i * (T(2) * A * p + T(2) * B * s);
}

// Breakpoints: the kinks of the azimuthal factor and the peak scales 1 - 4^j / n.
// Returns the count written into pts (capacity 40; at most 38, lobe_breakpoints adds 2).
template <class T>
int albedo_breakpoints(parametrization param, T n, T theta_i, T* pts) {
  int count = 0;
  if (param == parametrization::reflect) {
    pts[count++] = std::sin(theta_i);
  } else {
    pts[count++] = std::cos(T(0.5) * (T(0.5) * pi_v<T> - theta_i));
    pts[count++] = std::cos(T(0.5) * (T(0.5) * pi_v<T> + theta_i));
  }
  T scale = T(1) / clamp_specularity(n);
  while (scale < T(1) && count < 38) {
    pts[count++] = T(1) - scale;
    scale *= T(4);
  }
  return count;
}

// Lobe angles where a lobe is not analytic, as breakpoints in u: the three-quadratic lobe's join
// u = cos(a) and the end of its support u = cos(b) (its second derivative jumps there; without
// them the integrator's error estimate was optimistic across the kinks: 3.6e-9 instead of 1e-13
// at n = 30). Points outside (0, 1) are ignored by integrate(). Appends to pts (capacity 40).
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

// Directional albedo of model m with specularity n and coefficient coef at incidence theta_i
// (radians, [0, pi/2)), to relative tolerance rel_tol.
template <class T>
albedo_result<T> directional_albedo(model m, T n, T coef, T theta_i, T rel_tol) {
  const model_info& mi = info(m);
  const T cos_i = std::cos(theta_i);
  const T sin_i = std::sin(theta_i);
  auto integrand = [&](T u) {
    T az = mi.param == parametrization::reflect ? detail::reflect_azimuthal(u, cos_i, sin_i)
                                                : detail::half_azimuthal(u, cos_i, sin_i);
    return lobe(mi.lobe, u, n) * az;
  };
  T pts[40];
  int np = detail::albedo_breakpoints(mi.param, n, theta_i, pts);
  np = detail::lobe_breakpoints(mi.lobe, n, pts, np);
  integration_result<T> r =
      integrate(integrand, T(0), T(1), pts, np, T(0), rel_tol, detail::albedo_max_intervals);
  return {coef * r.value, coef * r.error, r.evaluations, r.converged};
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
  T theta_deg;  // incidence of the maximum, degrees
  T albedo;     // rho there
  int evaluations;
  bool converged;  // every albedo integral met its tolerance
};

// Maximum of rho(theta_i) over theta_i in [0, 90) degrees: albedo on a 1-degree grid (0..89
// and 89.9), then golden-section refinement around the best grid point to 1e-6 degrees.
// Deterministic. Do not assume normal incidence is the maximum: half-vector lobes peak elsewhere.
template <class T>
max_albedo_result<T> max_albedo(model m, T n, T coef, T rel_tol) {
  const T deg = pi_v<T> / T(180);
  int evals = 0;
  bool ok = true;
  auto rho = [&](T theta_deg) {
    albedo_result<T> r = directional_albedo(m, n, coef, theta_deg * deg, rel_tol);
    evals += r.evaluations;
    ok = ok && r.converged;
    return r.value;
  };
  // Grid: 0..89 in 1-degree steps, then 89.9 (the range is open at 90).
  constexpr int grid = 91;
  T best_theta = T(0);
  T best = -detail::infinity_v<T>;
  for (int i = 0; i < grid; ++i) {
    T th = i < 90 ? T(i) : T(89.9);
    T v = rho(th);
    if (v > best) {
      best = v;
      best_theta = th;
    }
  }
  T lo = best_theta - T(1) > T(0) ? best_theta - T(1) : T(0);
  T hi = best_theta + T(1) < T(89.9) ? best_theta + T(1) : T(89.9);
  const T golden = T(0.618033988749894848205);
  T x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
  T f1 = rho(x1), f2 = rho(x2);
  while (hi - lo > T(1e-6)) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + golden * (hi - lo);
      f2 = rho(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - golden * (hi - lo);
      f1 = rho(x1);
    }
  }
  T xm = T(0.5) * (lo + hi);
  T fm = rho(xm);
  if (fm > best) {
    best = fm;
    best_theta = xm;
  }
  return {best_theta, best, evals, ok};
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
