#pragma once
// The fitted directional albedo E(mu, n) of every model and energy form, with the model's
// accurate normalization (<model>_norm), its hemispherical average E_avg(n) (by quadrature of the
// fit) and the conserving scale: cheap enough for a renderer's inner loop, for the Kulla-Conty
// compensation and the conserving normalization of compensation.hpp.
//
//   E(mu, n)     = integral over V of f(L, V) (N.V) dV, f = <model>_norm(n) * lobe in the form,
//                  mu = N.L (the directional albedo of energy.hpp);
//   E_avg(n)     = 2 integral_0^1 E(mu, n) mu dmu (fitted_average: once per material);
//   conserving(n) = min(1, 1 / max over mu of E(mu, n)), slightly lowered (below), so that
//                  conserving(n) * <model>_norm(n) never lets an albedo exceed 1.
// Made by tools/make_albedo_fit.cpp from energy.hpp's quadrature; the numbers live in
// albedo_fit_data.inc. Coordinates and interpolation: detail/albedo_fit_math.hpp (cubic Hermite in
// log10(n) and an incidence coordinate; 16 table reads per E).
// Accuracy (docs/energy-forms.md has the table per model and form), for n in [1e-6, 1e10]:
//   |E_fit - E| / max(1, E) <= 1.04e-4 for incidences up to 89 degrees (the tool measured it at
//   every cell centre and 2000 random points per model and form; tests/test_compensation.cpp
//   checks 2e-4 at 150 fresh points each); beyond 89 degrees, where a narrow lobe's or a broad
//   half-vector Neumann lobe's albedo changes within less than a grid cell, it is larger.
//   conserving(n) times the true maximum albedo is at most 1 - 5e-7 at the tool's check points
//   (8 per interval of n) and 1 + 1e-9 at the test's.
// Edges: n is clamped into [specularity_min, specularity_max] and mu into [0, 1] (NaN reads as 0,
// i.e. grazing); every result is finite. Host code only (the tables are host data; CUDA device
// code would need them in __constant__ memory).
// GLSL twin of the per-material column (albedo_column, column_albedo): shaders/schlickbrdf/albedo_fit.glsl;
// the table itself stays host data.

#include <cmath>
#include <cstddef>

#include "common.hpp"
#include "detail/albedo_fit_math.hpp"
#include "energy_form.hpp"
#include "models.hpp"
#include "quadrature.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// The most y nodes of one (model, form): the size of a material's albedo column (below) and of its
// GLSL twin's arrays. The shipped table has at most 78 (asserted below, so a regenerated table
// that needs more fails to compile instead of being cut).
inline constexpr int albedo_column_capacity = 80;

namespace detail {

// One (model, form) of the fit: the x nodes (log10 n), the y nodes (incidence coordinate), the
// values (x_count rows of y_count), and per x node the conserving scale.
struct albedo_fit_entry {
  model m;
  energy_form form;
  const float* x;
  int x_count;
  const float* y;
  int y_count;
  const float* value;
  const float* conserving;
};

#include "albedo_fit_data.inc"

constexpr bool albedo_fit_table_in_list_order() {
  if (sizeof(albedo_fit_table) / sizeof(albedo_fit_table[0]) != std::size_t(model_count * energy_form_count))
    return false;
  for (int i = 0; i < model_count * energy_form_count; ++i) {
    if (int(albedo_fit_table[i].m) != i / energy_form_count) return false;
    if (int(albedo_fit_table[i].form) != i % energy_form_count) return false;
    if (albedo_fit_table[i].x_count > albedo_fit_max_nodes || albedo_fit_table[i].y_count > albedo_fit_max_nodes)
      return false;
    if (albedo_fit_table[i].y_count > albedo_column_capacity) return false;
  }
  return true;
}
static_assert(albedo_fit_table_in_list_order(),
              "albedo_fit_data.inc must have one entry per (model, energy form) in model_list.inc order, with at "
              "most albedo_column_capacity y nodes: rerun tools/make_albedo_fit.cpp after adding a model or a form");

// A model or form outside the list reads as the last row, as visit_model does.
inline const albedo_fit_entry& albedo_fit_entry_of(model m, energy_form form) {
  int mi = int(m), fi = int(form);
  mi = mi >= 0 && mi < model_count ? mi : model_count - 1;
  fi = fi >= 0 && fi < energy_form_count ? fi : 0;
  return albedo_fit_table[mi * energy_form_count + fi];
}

inline int clamp_index(int i, int count) { return i < 0 ? 0 : (i >= count ? count - 1 : i); }

// Sum of w[a] * values[first + a] over the stencil, indices clamped (their weights are 0).
template <class T, class V>
T stencil_sum(const hermite_stencil<T>& st, const V* values, int count, int stride) {
  T sum = T(0);
  for (int a = 0; a < 4; ++a) sum += st.w[a] * T(values[clamp_index(st.first + a, count) * stride]);
  return sum;
}

}  // namespace detail

// The fit of one (model, form, n): made once per material, then read per direction.
template <class T>
struct albedo_fit {
  const detail::albedo_fit_entry* entry;
  detail::hermite_stencil<T> x;  // weights of the four x rows around log10(n)
  T width;                       // w(n) of the incidence coordinate
  T y_scale;                     // 1 / asinh((pi/2) / w)
  T conserving;                  // the conserving scale, in (0, 1]
};

template <class T>
albedo_fit<T> make_albedo_fit(model m, energy_form form, T n) {
  check_floating<T>();
  const detail::albedo_fit_entry& e = detail::albedo_fit_entry_of(m, form);
  const T nc = clamp_specularity(n);
  albedo_fit<T> fit{&e, detail::hermite_weights(e.x, e.x_count, std::log10(nc)), detail::albedo_fit_width(nc), T(0),
                    T(0)};
  fit.y_scale = T(1) / detail::asinh_nonnegative(T(0.5) * pi_v<T> / fit.width);
  // The conserving scale is linear in x between nodes (the tool checks that chord): the two
  // nodes of the interval and its fraction, read back from the stencil's interval.
  const int j = fit.x.first + 1;
  const T t = (std::log10(nc) - T(e.x[j])) / (T(e.x[j + 1]) - T(e.x[j]));
  const T tc = t < T(0) ? T(0) : (t > T(1) ? T(1) : t);
  fit.conserving = T(e.conserving[j]) + tc * (T(e.conserving[j + 1]) - T(e.conserving[j]));
  return fit;
}

namespace detail {

// The incidence coordinate y of N.L = mu at lobe width `width` (y_scale = 1 / asinh((pi/2) / w)):
// mu clamped into [0, 1] (NaN reads as 0, i.e. grazing), g = pi/2 - acos(mu) >= 0.
template <class T>
T albedo_fit_y_of(T mu, T width, T y_scale) {
  const T muc = saturate(mu);
  const T g = T(0.5) * pi_v<T> - lobe_acos(muc);
  const T gc = g > T(0) ? g : T(0);
  return asinh_nonnegative(gc / width) * y_scale;
}

}  // namespace detail

// E(mu) of the fit: the directional albedo at N.L = mu with the model's accurate normalization.
template <class T>
T fitted_albedo(const albedo_fit<T>& fit, T mu) {
  const detail::albedo_fit_entry& e = *fit.entry;
  const T y = detail::albedo_fit_y_of(mu, fit.width, fit.y_scale);
  const detail::hermite_stencil<T> sy = detail::hermite_weights(e.y, e.y_count, y);
  T sum = T(0);
  for (int a = 0; a < 4; ++a) {
    const int row = detail::clamp_index(fit.x.first + a, e.x_count);
    sum += fit.x.w[a] * detail::stencil_sum(sy, e.value + row * e.y_count, e.y_count, 1);
  }
  // An albedo is >= 0; the cubic can undershoot by a fraction of the fit's error where E is near 0
  // (the half-vector lobes at grazing incidence and n = 1e10).
  return nonnegative(sum);
}

// The fit at one material's n, reduced to the incidence coordinate: the table's y nodes and, at
// each, the x stencil already applied (e[j] = the fit at (log10 n, y_j)), so that E(mu) reads 4
// values of one column instead of 16 of the table. This is how a shader gets E without the
// table: the host makes the column once per material and passes it in a buffer (GLSL twin
// albedo_fit.glsl: sbrdf_albedo_column, sbrdf_column_albedo; compensation.hpp's
// gpu_energy_material carries it). column_albedo is fitted_albedo with the sums in the other order
// (y after x): equal up to rounding (tests/test_compensation.cpp bounds the difference).
template <class T>
struct albedo_column {
  int count;  // y nodes used, at most albedo_column_capacity
  T width;    // w(n) of the incidence coordinate
  T y_scale;  // 1 / asinh((pi/2) / w)
  T y[albedo_column_capacity];
  T e[albedo_column_capacity];
};

template <class T>
albedo_column<T> make_albedo_column(const albedo_fit<T>& fit) {
  const detail::albedo_fit_entry& en = *fit.entry;
  albedo_column<T> c{en.y_count, fit.width, fit.y_scale, {}, {}};
  for (int j = 0; j < en.y_count; ++j) {
    c.y[j] = T(en.y[j]);
    c.e[j] = detail::stencil_sum(fit.x, en.value + j, en.x_count, en.y_count);
  }
  return c;
}

// E(mu) from the column: the directional albedo at N.L = mu (>= 0, finite for any mu; NaN reads as
// 0, i.e. grazing, as in fitted_albedo).
template <class T>
T column_albedo(const albedo_column<T>& c, T mu) {
  const T y = detail::albedo_fit_y_of(mu, c.width, c.y_scale);
  const detail::hermite_stencil<T> sy = detail::hermite_weights(c.y, c.count, y);
  return nonnegative(detail::stencil_sum(sy, c.e, c.count, 1));
}

// Accuracy of fitted_average: far below the fit's own error, and reachable in float.
template <class T>
inline constexpr T fitted_average_rel_tol =
    T(1e-8) > T(64) * detail::epsilon_v<T> ? T(1e-8) : T(64) * detail::epsilon_v<T>;

// E_avg = 2 integral_0^1 E(mu) mu dmu of the fit itself, by quadrature (about 100 to 300 fitted
// albedos: once per material, not per direction). The compensation's furnace albedo is exact to the
// fit only when E_avg is the fit's own integral: averages tabulated per node and interpolated in n
// were off by up to 3e-4 of the furnace where 1 - E_avg is small (narrow lobes in the Neumann form).
namespace detail {

// E_avg = 2 integral_0^1 E(mu) mu dmu of an albedo e_of(mu), by quadrature.
template <class T, class E>
T hemispherical_average(E&& e_of) {
  auto e_mu = [&](T mu) { return T(2) * mu * e_of(mu); };
  return integrate(e_mu, T(0), T(1), T(0), fitted_average_rel_tol<T>, 400, quadrature_mode::adaptive).value;
}

}  // namespace detail

template <class T>
T fitted_average(const albedo_fit<T>& fit) {
  return detail::hemispherical_average<T>([&](T mu) { return fitted_albedo(fit, mu); });
}

// The same of the column (what a material built on it uses).
template <class T>
T column_average(const albedo_column<T>& c) {
  return detail::hemispherical_average<T>([&](T mu) { return column_albedo(c, mu); });
}

// The conserving normalization of a model in a form: <model>_norm(n) times the largest scale
// that keeps every directional albedo at most 1; equal to <model>_norm(n) where the form
// already conserves energy (up to the 1e-6 margin of the fit).
template <class T>
T conserving_norm(model m, energy_form form, T n) {
  return norm(m, clamp_specularity(n)) * make_albedo_fit(m, form, n).conserving;
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
