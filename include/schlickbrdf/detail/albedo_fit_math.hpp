#pragma once
// The coordinates and the interpolation of the fitted directional albedo (albedo_fit.hpp), shared
// by the header and by the tool that makes the fit (tools/make_albedo_fit.cpp), so both read the
// table the same way.
//
// Coordinates of a table node:
//   x = log10(n), n in [specularity_min, specularity_max] = [1e-6, 1e10], so x in [-6, 10];
//   y in [0, 1] from the incidence: g = pi/2 - theta_i (the elevation of L above the horizon),
//     w = 1 / sqrt(1 + n) (the angular width of a lobe of specularity n, about 1 rad for broad
//     lobes), y = asinh(g / w) / asinh((pi/2) / w).
// Why y: a narrow lobe's albedo changes where its cone reaches the horizon, g ~ w, which moves
// with n; asinh(g / w) is linear for g << w and logarithmic beyond, so that change sits at the
// same y for every n and one tensor grid serves all of them. theta_i itself (not cos(theta_i))
// because the broad rational lobes' albedo goes like |theta_i| at normal incidence, a square
// root in cos(theta_i), which no polynomial follows.
// Interpolation: cubic Hermite in each coordinate with three-point slopes (one-sided at the
// ends), so the value at a point is a fixed linear combination of the 4 x 4 nodes around it:
// hermite_weights gives the four weights of each coordinate.

#include "../common.hpp"

#include "fp_push.hpp"

namespace schlickbrdf {
namespace detail {

// asinh(t) for t >= 0, as log(t + sqrt(t^2 + 1)): no cancellation for t >= 0, and the same
// operations in both twins.
template <class T>
SBRDF_FUNC T asinh_nonnegative(T t) {
  return std::log(t + std::sqrt(t * t + T(1)));
}

// Lobe width w(n) of the y coordinate.
template <class T>
SBRDF_FUNC T albedo_fit_width(T n) {
  return T(1) / std::sqrt(T(1) + n);
}

// y of the elevation g = pi/2 - theta_i in [0, pi/2] at lobe width w.
template <class T>
SBRDF_FUNC T albedo_fit_y(T g, T w) {
  return asinh_nonnegative(g / w) / asinh_nonnegative(T(0.5) * pi_v<T> / w);
}

// The most nodes per coordinate that locate_interval's eight halvings can search.
inline constexpr int albedo_fit_max_nodes = 257;

// Index of the interval [a[j], a[j+1]] of the sorted nodes a[0..count) that holds t, clamped to
// [0, count - 2] (t outside the nodes extrapolates the end interval's cubic; callers clamp t).
// Binary search; at most albedo_fit_max_nodes nodes.
template <class T, class Node>
SBRDF_FUNC int locate_interval(const Node* a, int count, T t) {
  int lo = 0, hi = count - 1;  // invariant: a[lo] <= t < a[hi], or t outside
  for (int step = 0; step < 8 && hi - lo > 1; ++step) {
    const int mid = (lo + hi) / 2;
    if (t < T(a[mid])) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return lo;
}

// Weights of the nodes first, first + 1, first + 2, first + 3 (first = j - 1; indices outside
// [0, count) have weight 0) of the cubic Hermite interpolant at t in interval j, with the slope at
// node i the three-point (parabolic) one, (h1 d0 + h0 d1) / (h0 + h1), and at the two ends the
// one-sided three-point one (second order: a first-order end slope left an O(h^2) error in the
// end intervals, which took 200 halvings at normal incidence). Needs count >= 3.
template <class T>
struct hermite_stencil {
  int first;
  T w[4];
};

template <class T, class Node>
SBRDF_FUNC hermite_stencil<T> hermite_weights(const Node* a, int count, T t) {
  const int j = locate_interval(a, count, t);
  const T aj = T(a[j]), aj1 = T(a[j + 1]);
  const T h = aj1 - aj;
  const T s = (t - aj) / h;
  const T s2 = s * s, s3 = s2 * s;
  const T h00 = T(2) * s3 - T(3) * s2 + T(1), h10 = s3 - T(2) * s2 + s;
  const T h01 = T(3) * s2 - T(2) * s3, h11 = s3 - s2;
  hermite_stencil<T> st{j - 1, {T(0), h00, h01, T(0)}};
  // Slope at node j, times h: weights on nodes j-1, j, j+1.
  if (j == 0) {  // one-sided, second order: ((2 h + h1) d0 - h d1) / (h + h1)
    const T h1 = T(a[2]) - aj1;
    const T c = h10 * h / (h + h1);
    st.w[1] -= c * (T(2) * h + h1) / h;
    st.w[2] += c * ((T(2) * h + h1) / h + h / h1);
    st.w[3] -= c * h / h1;
  } else {
    const T h0 = aj - T(a[j - 1]);
    const T c = h10 * h / (h0 + h);
    st.w[0] -= c * h / h0;
    st.w[1] += c * (h / h0 - h0 / h);
    st.w[2] += c * h0 / h;
  }
  // Slope at node j + 1, times h: weights on nodes j, j+1, j+2.
  if (j + 2 == count) {  // one-sided, second order, mirrored
    const T h0 = aj - T(a[j - 1]);
    const T c = h11 * h / (h + h0);
    st.w[2] += c * (T(2) * h + h0) / h;
    st.w[1] -= c * ((T(2) * h + h0) / h + h / h0);
    st.w[0] += c * h / h0;
  } else {
    const T h1 = T(a[j + 2]) - aj1;
    const T c = h11 * h / (h + h1);
    st.w[1] -= c * h1 / h;
    st.w[2] += c * (h1 / h - h / h1);
    st.w[3] += c * h / h1;
  }
  return st;
}

}  // namespace detail
}  // namespace schlickbrdf

#include "fp_pop.hpp"
