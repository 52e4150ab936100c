#pragma once
// Gaussian lobe in the lobe angle.
//
//     lobe(u, n) = exp(-n alpha^2),   alpha = acos(u)
//     BRDF       = coef(n) lobe(u, n),   coef(n) E(n) = 1 at normal incidence
//
// Citation: Ward 1992, "Measuring and Modeling Anisotropic Reflection" (isotropic Gaussian lobe
// exp(-tan^2 / m^2)); the form in the lobe angle is the one the paper compares against.
// GLSL twin: shaders/schlickbrdf/gaussian.glsl
//
// Parameters: u in [0, 1]; n > 0 (n ~ 1/m^2 for a slope width m), stated accuracy on [1e-3, 1e8].
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1; n = +infinity like the largest finite n
// (1 at u = 1, 0 below; it was NaN before lobe_specularity); n < 0 or NaN behaves like n = 0
// (lobe 1 for u > 0). The float twin uses acos_poly (error 2.2e-8 absolute, see common.hpp), so
// float lobes differ from double by up to 2 n alpha * 2.2e-8 relative.
// Normalization: no elementary closed form. With alpha the lobe angle,
//     reflect: E(n) = pi integral_0^{pi/2} exp(-n a^2) sin(2a) da
//     half:    E(n) = 2 pi integral_0^{pi/4} exp(-n b^2) sin(4b) db   (u = cos b = N.H, L = N)
// For large n the range can be extended to infinity (error exp(-n pi^2/4), exp(-n pi^2/16)),
// where the integral is the convergent series of Dawson's function:
//     reflect: E = (pi/n) sum_k t_k, t_0 = 1, t_{k+1} = t_k * (-2 / ((2k + 3) n))
//     half:    E = (4 pi/n) sum_k t_k, t_0 = 1, t_{k+1} = t_k * (-8 / ((2k + 3) n))
// Below the thresholds a fixed composite 15-point Kronrod rule integrates the smooth integrand
// (no adaptivity, so the GLSL twin can do the same). Both branches are checked against mpmath
// to 1e-14 relative in double (tests/test_known_values.cpp).
// Fast normalizations: a branch-free fit for shaders, relative error <= 4.5e-5 / 3.2e-5 on
// [1, 1e4] (end of file).

#include <cmath>
#include <limits>

#include "common.hpp"
#include "fast_norm.hpp"
#include "detail/sampling_math.hpp"
#include "quadrature.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

template <class T>
SBRDF_FUNC T gaussian_lobe(T u, T n) {
  check_floating<T>();
  T uc = saturate(u);
  T alpha = lobe_acos(uc);
  T value = std::exp(-lobe_specularity(n) * alpha * alpha);
  return uc > T(0) ? value : T(0);
}

namespace detail {

// Series thresholds: the horizon truncation exp(-n pi^2/4) at n = 16 is 6e-18 and
// exp(-n pi^2/16) at n = 64 is 7e-18, below double rounding of E.
template <class T>
inline constexpr T gaussian_series_min_n = T(16);
template <class T>
inline constexpr T gaussian_half_series_min_n = T(64);
// Panels of the composite rule below the thresholds: the integrand's width is 1/sqrt(2n) >= 0.18
// (reflect) and >= 0.09 (half); panels of 0.39 and 0.098 resolve it to double rounding.
inline constexpr int gaussian_panels = 4;
inline constexpr int gaussian_half_panels = 8;
// Series terms: the ratio is at most 2/(3n) <= 1/24 (reflect) and 8/(3n) <= 1/24 (half), so
// 14 terms reach 1e-19; 32 is a safe cap.
inline constexpr int gaussian_series_max_terms = 32;

template <class T>
SBRDF_FUNC T gaussian_dawson_series(T n, T ratio_numerator) {
  T sum = T(1);
  T term = T(1);
  for (int k = 0; k < gaussian_series_max_terms; ++k) {
    term *= -ratio_numerator / (T(2 * k + 3) * n);
    sum += term;
    if (std::abs(term) < detail::epsilon_v<T> * T(0.125)) break;
  }
  return sum;
}

// integral_0^{upper} exp(-n a^2) sin(freq a) da by `panels` fixed 15-point Kronrod panels.
template <class T>
SBRDF_FUNC T gaussian_panel_integral(T n, T freq, T upper, int panels) {
  auto f = [n, freq](T a) { return std::exp(-n * a * a) * std::sin(freq * a); };
  T h = upper / T(panels);
  T sum = T(0);
  for (int i = 0; i < panels; ++i) sum += gauss_kronrod15(f, h * T(i), h * T(i + 1)).value;
  return sum;
}

}  // namespace detail

// Normal-incidence energy of `gaussian` (coef = 1).
template <class T>
SBRDF_FUNC T gaussian_energy(T n) {
  check_floating<T>();
  T nc = clamp_specularity(n);
  if (nc >= detail::gaussian_series_min_n<T>)
    return pi_v<T> / nc * detail::gaussian_dawson_series(nc, T(2));
  return pi_v<T> * detail::gaussian_panel_integral(nc, T(2), T(0.5) * pi_v<T>, detail::gaussian_panels);
}

// Normal-incidence energy of `gaussian_half` (coef = 1).
template <class T>
SBRDF_FUNC T gaussian_half_energy(T n) {
  check_floating<T>();
  T nc = clamp_specularity(n);
  if (nc >= detail::gaussian_half_series_min_n<T>)
    return T(4) * pi_v<T> / nc * detail::gaussian_dawson_series(nc, T(8));
  return T(2) * pi_v<T> *
         detail::gaussian_panel_integral(nc, T(4), T(0.25) * pi_v<T>, detail::gaussian_half_panels);
}

// Normalization of `gaussian`: 1 / E(n), series for n >= 16, composite Kronrod below.
template <class T>
SBRDF_FUNC T gaussian_norm(T n) {
  check_floating<T>();
  return T(1) / gaussian_energy(n);
}

// Normalization of `gaussian_half`: 1 / E(n), series for n >= 64, composite Kronrod below.
template <class T>
SBRDF_FUNC T gaussian_half_norm(T n) {
  check_floating<T>();
  return T(1) / gaussian_half_energy(n);
}

namespace detail {

// pi^2 / 4 to 21 digits: the Gaussian lobe's alpha_max^2 (alpha_max = pi / 2, the horizon of u).
template <class T>
inline constexpr T quarter_pi_squared_v = T(2.46740110027233965471);

}  // namespace detail

// Importance sampling of the lobe cosine (sampling.hpp says how a sample is made): draw u from xi
// and the density of u per du on [0, 1] (0 for u <= 0, u > 1 read as 1).
// gaussian lobe exp(-n alpha^2): alpha^2 = -ln(e) / n with e = exp(-n alpha^2) = 1 - x K,
// K = 1 - exp(-n pi^2/4) = n G, G = (pi^2/4) exprel(-n pi^2/4). e is formed as
// (1 - x) + x exp(-n pi^2/4) (no cancellation), and ln(e) = 2 z atanh_series(z) with
// z = (e - 1) / (e + 1) = -x K / (2 - x K) while |z| < 1/2, log(e) below. alpha is held at pi/2.
// p = 2 (alpha / sin alpha) e / G, lobe / p = G / (2 alpha / sin alpha); alpha / sin alpha -> 1.
template <class T>
SBRDF_FUNC lobe_sample<T> gaussian_sample_lobe(T xi, T n) {
  check_floating<T>();
  const T q = detail::quarter_pi_squared_v<T>;
  T x = saturate(xi);
  T omx = T(1) - x;
  T nc = clamp_specularity(n);
  T x0 = nc * q;
  T G = q * detail::exprel(-x0);
  T K = nc * G;
  T y = x * K;
  T e = omx + x * std::exp(-x0);
  T z = -y / (T(2) - y);
  T az = z < T(0) ? -z : z;
  T lne = az < detail::sampling_series_limit<T> ? T(2) * z * detail::atanh_series(z) : std::log(e);
  T a2 = -lne / nc;
  T alpha = std::sqrt(nonnegative(a2));
  const T half_pi = T(0.5) * pi_v<T>;
  alpha = alpha < half_pi ? alpha : half_pi;
  T s = std::sin(alpha);
  T r = s > T(0) ? alpha / s : T(1);
  T density = T(2) * r * e / G;
  T ratio = G / (T(2) * r);
  T u = saturate(std::cos(alpha));  // cos(float(pi/2)) = -4.4e-8 (float, xi -> 1): held at 0
  return {u, s, density, ratio};
}

template <class T>
SBRDF_FUNC T gaussian_lobe_pdf(T u, T n) {
  check_floating<T>();
  const T q = detail::quarter_pi_squared_v<T>;
  T uc = saturate(u);
  T nc = clamp_specularity(n);
  T alpha = lobe_acos(uc);
  T s = std::sqrt((T(1) - uc) * (T(1) + uc));
  T r = s > T(0) ? alpha / s : T(1);
  T G = q * detail::exprel(-nc * q);
  T density = T(2) * r * gaussian_lobe(uc, nc) / G;
  return uc > T(0) ? density : T(0);
}

// Fast normalizations (fast_norm.hpp has the forms and how they were fitted).

// Fast `gaussian_norm`: m P(x), m = n + 3.
// P(0) = 1/pi: coef ~ (n + 2/3 + 8/(45 n)) / pi.
// Relative error <= 4.5e-5 on [1, 1e4] (measured 4.25e-5, at n ~ 53).
// Accuracy: gaussian_norm_fast_accuracy, below (form, fit and table: fast_norm.hpp, docs/fast_norm.md).
template <class T>
SBRDF_FUNC T gaussian_norm_fast(T n) {
  check_floating<T>();
  const T p[7] = {T(3.9498652889953236), -T(0.64763460281794583), T(0.12460310448394060),
                  -T(0.74441767028140338), T(0.31830988618379069), T(0), T(0)};
  return detail::fast_norm_poly_form(n, T(3), p, 5);
}
inline constexpr fast_norm_accuracy gaussian_norm_fast_accuracy{4.5e-5, 2.7e-2, 6.5e-7, 7};

// Fast `gaussian_half_norm`: m P(x), m = n + 6.
// P(0) = 1/(4 pi): coef ~ (n + 8/3) / (4 pi).
// Relative error <= 3.2e-5 on [1, 1e4] (measured 2.96e-5, at n ~ 190).
// Accuracy: gaussian_half_norm_fast_accuracy, below (form, fit and table: fast_norm.hpp, docs/fast_norm.md).
template <class T>
SBRDF_FUNC T gaussian_half_norm_fast(T n) {
  check_floating<T>();
  const T p[7] = {T(1604.7982533326328), -T(804.55266029975235), T(129.90655331681123),
                  -T(5.1081119870798126), T(0.37282294098145868), -T(0.26630254071623088),
                  T(0.079577471545947673)};
  return detail::fast_norm_poly_form(n, T(6), p, 7);
}
inline constexpr fast_norm_accuracy gaussian_half_norm_fast_accuracy{3.2e-5, 3.3e-4, 1.5e-6, 8};

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
