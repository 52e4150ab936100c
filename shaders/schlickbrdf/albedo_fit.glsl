// The fitted directional albedo E(mu) of one material, read from its albedo column. GLSL twin of
// the column part of include/schlickbrdf/albedo_fit.hpp (albedo_column, column_albedo) and of
// include/schlickbrdf/detail/albedo_fit_math.hpp (asinh_nonnegative, locate_interval,
// hermite_weights).
//
// The fit itself (every model and energy form over n in [1e-6, 1e10], 277 KiB of floats) stays
// host data: as shader constants it would take glslang half a minute per shader. A material
// needs only the fit at its own n, one column of at most SBRDF_ALBEDO_COLUMN_CAPACITY values over
// the incidence coordinate: the host makes it (C++ make_albedo_column, or make_energy_material
// and gpu_material for the whole compensated material, compensation.hpp) and passes it in a
// buffer; no texture is needed.
//
// E(mu), mu = N.L: y = asinh(g / w) / asinh((pi/2) / w) with g = pi/2 - acos(mu) the elevation and
// w = 1 / sqrt(1 + n) (the lobe width; width and y_scale = 1 / asinh((pi/2) / w) come with the
// column), then the cubic Hermite interpolant of the column at y (three-point slopes, one-sided
// second-order ones at the ends). Accuracy: the fit's, |E_fit - E| / max(1, E) <= 1.04e-4 for
// incidences up to 89 degrees (docs/energy-forms.md). NaN or negative mu reads as grazing (0),
// mu > 1 as 1; the result is finite and >= 0.

#ifndef SBRDF_ALBEDO_FIT_GLSL
#define SBRDF_ALBEDO_FIT_GLSL

#include "common.glsl"

// C++ albedo_column_capacity: the most y nodes of one (model, form) of the fit.
#define SBRDF_ALBEDO_COLUMN_CAPACITY 80

// C++ albedo_column<float>: the fit at one n (count nodes y[0..count) and values e[0..count)).
struct sbrdf_albedo_column {
  SBRDF_HIGHP int count;
  SBRDF_HIGHP float width;
  SBRDF_HIGHP float y_scale;
  SBRDF_HIGHP float y[SBRDF_ALBEDO_COLUMN_CAPACITY];
  SBRDF_HIGHP float e[SBRDF_ALBEDO_COLUMN_CAPACITY];
};

// asinh(t) for t >= 0 as log(t + sqrt(t^2 + 1)): no cancellation there, the same operations as C++.
SBRDF_HIGHP float sbrdf_asinh_nonnegative(SBRDF_HIGHP float t) {
  SBRDF_PRECISE SBRDF_HIGHP float r = log(t + sqrt(t * t + 1.0));
  return r;
}

// Index of the interval [a[j], a[j+1]] of the sorted nodes a[0..count) that holds t, clamped to
// [0, count - 2]; a binary search of at most eight halvings (C++: up to 257 nodes).
SBRDF_HIGHP int sbrdf_locate_interval(SBRDF_HIGHP float a[SBRDF_ALBEDO_COLUMN_CAPACITY], SBRDF_HIGHP int count, SBRDF_HIGHP float t) {
  SBRDF_HIGHP int lo = 0;
  SBRDF_HIGHP int hi = count - 1;
  for (SBRDF_HIGHP int step = 0; step < 8 && hi - lo > 1; ++step) {
    SBRDF_HIGHP int mid = (lo + hi) / 2;
    if (t < a[mid]) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return lo;
}

// C++ detail::hermite_stencil<float>: the weights of nodes first .. first + 3 (weights of indices
// outside [0, count) are 0).
struct sbrdf_hermite_stencil {
  SBRDF_HIGHP int first;
  SBRDF_HIGHP float w[4];
};

// The cubic Hermite weights at t (C++ detail::hermite_weights; the same operations in the same
// order). Needs count >= 3.
sbrdf_hermite_stencil sbrdf_hermite_weights(SBRDF_HIGHP float a[SBRDF_ALBEDO_COLUMN_CAPACITY], SBRDF_HIGHP int count, SBRDF_HIGHP float t) {
  SBRDF_HIGHP int j = sbrdf_locate_interval(a, count, t);
  SBRDF_HIGHP float aj = a[j];
  SBRDF_HIGHP float aj1 = a[j + 1];
  SBRDF_PRECISE SBRDF_HIGHP float h = aj1 - aj;
  SBRDF_PRECISE SBRDF_HIGHP float s = (t - aj) / h;
  SBRDF_PRECISE SBRDF_HIGHP float s2 = s * s;
  SBRDF_PRECISE SBRDF_HIGHP float s3 = s2 * s;
  SBRDF_PRECISE SBRDF_HIGHP float h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float h10 = s3 - 2.0 * s2 + s;
  SBRDF_PRECISE SBRDF_HIGHP float h01 = 3.0 * s2 - 2.0 * s3;
  SBRDF_PRECISE SBRDF_HIGHP float h11 = s3 - s2;
  sbrdf_hermite_stencil st;
  st.first = j - 1;
  st.w[0] = 0.0;
  st.w[1] = h00;
  st.w[2] = h01;
  st.w[3] = 0.0;
  // Slope at node j, times h: weights on nodes j-1, j, j+1.
  if (j == 0) {  // one-sided, second order: ((2 h + h1) d0 - h d1) / (h + h1)
    SBRDF_PRECISE SBRDF_HIGHP float h1 = a[2] - aj1;
    SBRDF_PRECISE SBRDF_HIGHP float c = h10 * h / (h + h1);
    st.w[1] = st.w[1] - c * (2.0 * h + h1) / h;
    st.w[2] = st.w[2] + c * ((2.0 * h + h1) / h + h / h1);
    st.w[3] = st.w[3] - c * h / h1;
  } else {
    SBRDF_PRECISE SBRDF_HIGHP float h0 = aj - a[j - 1];
    SBRDF_PRECISE SBRDF_HIGHP float c = h10 * h / (h0 + h);
    st.w[0] = st.w[0] - c * h / h0;
    st.w[1] = st.w[1] + c * (h / h0 - h0 / h);
    st.w[2] = st.w[2] + c * h0 / h;
  }
  // Slope at node j + 1, times h: weights on nodes j, j+1, j+2.
  if (j + 2 == count) {  // one-sided, second order, mirrored
    SBRDF_PRECISE SBRDF_HIGHP float h0 = aj - a[j - 1];
    SBRDF_PRECISE SBRDF_HIGHP float c = h11 * h / (h + h0);
    st.w[2] = st.w[2] + c * (2.0 * h + h0) / h;
    st.w[1] = st.w[1] - c * ((2.0 * h + h0) / h + h / h0);
    st.w[0] = st.w[0] + c * h / h0;
  } else {
    SBRDF_PRECISE SBRDF_HIGHP float h1 = a[j + 2] - aj1;
    SBRDF_PRECISE SBRDF_HIGHP float c = h11 * h / (h + h1);
    st.w[1] = st.w[1] - c * h1 / h;
    st.w[2] = st.w[2] + c * (h1 / h - h / h1);
    st.w[3] = st.w[3] + c * h / h1;
  }
  return st;
}

// E(mu) of the column (C++ column_albedo).
SBRDF_HIGHP float sbrdf_column_albedo(sbrdf_albedo_column c, SBRDF_HIGHP float mu) {
  SBRDF_HIGHP float muc = sbrdf_saturate(mu);  // NaN reads as 0
  SBRDF_PRECISE SBRDF_HIGHP float g = 0.5 * sbrdf_pi_v - sbrdf_lobe_acos(muc);
  SBRDF_HIGHP float gc = g > 0.0 ? g : 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float y = sbrdf_asinh_nonnegative(gc / c.width) * c.y_scale;
  sbrdf_hermite_stencil sy = sbrdf_hermite_weights(c.y, c.count, y);
  SBRDF_PRECISE SBRDF_HIGHP float sum = 0.0;
  for (SBRDF_HIGHP int b = 0; b < 4; ++b) {
    SBRDF_HIGHP int k = sy.first + b;
    k = k < 0 ? 0 : (k >= c.count ? c.count - 1 : k);  // C++ clamp_index: those weights are 0
    sum = sum + sy.w[b] * c.e[k];
  }
  return sbrdf_nonnegative(sum);
}

#endif  // SBRDF_ALBEDO_FIT_GLSL
