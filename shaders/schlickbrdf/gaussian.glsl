// Gaussian lobe in the lobe angle.
//
//     lobe(u, n) = exp(-n alpha^2),   alpha = acos(u)
//     BRDF       = coef(n) lobe(u, n),   coef(n) E(n) = 1 at normal incidence
//
// Citation: Ward 1992, "Measuring and Modeling Anisotropic Reflection" (isotropic Gaussian lobe
// exp(-tan^2 / m^2)); the form in the lobe angle is the one the paper compares against.
// GLSL twin of include/schlickbrdf/gaussian.hpp
//
// Parameters: u in [0, 1]; n > 0 (n ~ 1/m^2 for a slope width m), stated accuracy on [1e-3, 1e8].
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1; n < 0 or NaN behaves like n = 0
// (lobe 1 for u > 0). The float twin uses acos_poly (error 2.2e-8 absolute, see common.glsl), so
// float lobes differ from double by up to 2 n alpha * 2.2e-8 relative.
// Normalization: no elementary closed form. With alpha the lobe angle,
//     reflect: E(n) = pi integral_0^{pi/2} exp(-n a^2) sin(2a) da
//     half:    E(n) = 2 pi integral_0^{pi/4} exp(-n b^2) sin(4b) db   (u = cos b = N.H, L = N)
// For large n the range can be extended to infinity (error exp(-n pi^2/4), exp(-n pi^2/16)),
// where the integral is the convergent series of Dawson's function:
//     reflect: E = (pi/n) sum_k t_k, t_0 = 1, t_{k+1} = t_k * (-2 / ((2k + 3) n))
//     half:    E = (4 pi/n) sum_k t_k, t_0 = 1, t_{k+1} = t_k * (-8 / ((2k + 3) n))
// Below the thresholds a fixed composite 15-point Kronrod rule integrates the smooth integrand
// (no adaptivity, so this GLSL twin can do the same). Both branches are checked against mpmath
// to 1e-14 relative in double (tests/test_known_values.cpp).
// Fast normalizations: a branch-free fit for shaders, relative error <= 4.5e-5 / 3.2e-5 on
// [1, 1e4] (end of file).
// GPU note: GLSL exp and sin carry the driver's error (lavapipe: exp up to 64 ULP, sin 1.3 ULP
// on [-pi, pi], docs/gpu-precision.md); the lobe's acos is acos_poly in both twins because the
// driver's acos is worse still (1.56e-4 absolute near 1).

#ifndef SBRDF_GAUSSIAN_GLSL
#define SBRDF_GAUSSIAN_GLSL

#include "common.glsl"
#include "fast_norm.glsl"
#include "sampling_math.glsl"

SBRDF_HIGHP float sbrdf_gaussian_lobe(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float alpha = sbrdf_lobe_acos(uc);
  SBRDF_PRECISE SBRDF_HIGHP float value = exp(-sbrdf_lobe_specularity(n) * alpha * alpha);
  return uc > 0.0 ? value : 0.0;
}

// ---- detail (C++ namespace schlickbrdf::detail) ----

// Series thresholds: the horizon truncation exp(-n pi^2/4) at n = 16 is 6e-18 and
// exp(-n pi^2/16) at n = 64 is 7e-18, below double rounding of E.
SBRDF_CONST SBRDF_HIGHP float sbrdf_gaussian_series_min_n = 16.0;
SBRDF_CONST SBRDF_HIGHP float sbrdf_gaussian_half_series_min_n = 64.0;
// Panels of the composite rule below the thresholds: the integrand's width is 1/sqrt(2n) >= 0.18
// (reflect) and >= 0.09 (half); panels of 0.39 and 0.098 resolve it to double rounding.
SBRDF_CONST SBRDF_HIGHP int sbrdf_gaussian_panels = 4;
SBRDF_CONST SBRDF_HIGHP int sbrdf_gaussian_half_panels = 8;
// Series terms: the ratio is at most 2/(3n) <= 1/24 (reflect) and 8/(3n) <= 1/24 (half), so
// 14 terms reach 1e-19; 32 is a safe cap.
SBRDF_CONST SBRDF_HIGHP int sbrdf_gaussian_series_max_terms = 32;

// Gauss-Kronrod G7/K15 tables on [-1, 1], symmetric: a node x is used as +x and -x; copied
// digit for digit from detail::gk15_table in include/schlickbrdf/quadrature.hpp (which has no
// GLSL twin of its own). Source: Piessens et al. 1983, QUADPACK dqk15 (arrays xgk, wgk),
// rounded to 21 significant digits. Only the Kronrod value is computed here, so the Gauss
// weights wg (used by quadrature.hpp's error estimate only) are not needed.
// Kronrod abscissae, QUADPACK dqk15 xgk: xgk[1], xgk[3], xgk[5] are the Gauss abscissae,
// the others the Kronrod additions; xgk[7] = 0 is the centre.
SBRDF_CONST SBRDF_HIGHP float sbrdf_gk15_xgk[8] = SBRDF_ARRAY_BEGIN(float, 8)
    0.991455371120812639207,
    0.949107912342758524526,
    0.864864423359769072790,
    0.741531185599394439864,
    0.586087235467691130294,
    0.405845151377397166907,
    0.207784955007898467601,
    0.0 SBRDF_ARRAY_END;
// Kronrod weights, QUADPACK dqk15 wgk, one per entry of xgk (wgk[7] belongs to the centre).
SBRDF_CONST SBRDF_HIGHP float sbrdf_gk15_wgk[8] = SBRDF_ARRAY_BEGIN(float, 8)
    0.0229353220105292249637,
    0.0630920926299785532907,
    0.104790010322250183840,
    0.140653259715525918745,
    0.169004726639267902827,
    0.190350578064785409913,
    0.204432940075298892414,
    0.209482141084727828013 SBRDF_ARRAY_END;

SBRDF_HIGHP float sbrdf_gaussian_dawson_series(SBRDF_HIGHP float n, SBRDF_HIGHP float ratio_numerator) {
  SBRDF_PRECISE SBRDF_HIGHP float sum = 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float term = 1.0;
  for (SBRDF_HIGHP int k = 0; k < sbrdf_gaussian_series_max_terms; ++k) {
    term *= -ratio_numerator / (float(2 * k + 3) * n);
    sum += term;
    if (abs(term) < sbrdf_float_epsilon * 0.125) break;
  }
  return sum;
}

// The integrand f(a) = exp(-n a^2) sin(freq a) of gaussian_panel_integral: in C++ it is the
// lambda `f` inside detail::gaussian_panel_integral; GLSL has no lambdas, so it is named here.
SBRDF_HIGHP float sbrdf_gaussian_panel_integrand(SBRDF_HIGHP float n, SBRDF_HIGHP float freq, SBRDF_HIGHP float a) {
  SBRDF_PRECISE SBRDF_HIGHP float fa = exp(-n * a * a) * sin(freq * a);
  return fa;
}

// integral_0^{upper} exp(-n a^2) sin(freq a) da by `panels` fixed 15-point Kronrod panels.
// Each panel is gauss_kronrod15(f, h i, h (i + 1)).value of quadrature.hpp, inlined with the
// same operation order (centre, then the Gauss abscissae j = 1, 3, 5, then the Kronrod-only
// ones j = 0, 2, 4, 6, each as the sum f(centr - absc) + f(centr + absc)).
SBRDF_HIGHP float sbrdf_gaussian_panel_integral(SBRDF_HIGHP float n, SBRDF_HIGHP float freq, SBRDF_HIGHP float upper, SBRDF_HIGHP int panels) {
  SBRDF_PRECISE SBRDF_HIGHP float h = upper / float(panels);
  SBRDF_PRECISE SBRDF_HIGHP float sum = 0.0;
  for (SBRDF_HIGHP int i = 0; i < panels; ++i) {
    SBRDF_PRECISE SBRDF_HIGHP float a = h * float(i);
    SBRDF_PRECISE SBRDF_HIGHP float b = h * float(i + 1);
    // Written as half-sums, so a = -max, b = max does not overflow.
    SBRDF_PRECISE SBRDF_HIGHP float centr = 0.5 * a + 0.5 * b;
    SBRDF_PRECISE SBRDF_HIGHP float hlgth = 0.5 * b - 0.5 * a;
    SBRDF_PRECISE SBRDF_HIGHP float fc = sbrdf_gaussian_panel_integrand(n, freq, centr);
    SBRDF_PRECISE SBRDF_HIGHP float resk = fc * sbrdf_gk15_wgk[7];
    for (SBRDF_HIGHP int j = 0; j < 3; ++j) {  // Gauss abscissae, shared by both rules
      SBRDF_HIGHP int jtw = 2 * j + 1;
      SBRDF_PRECISE SBRDF_HIGHP float absc = hlgth * sbrdf_gk15_xgk[jtw];
      SBRDF_PRECISE SBRDF_HIGHP float fval1 = sbrdf_gaussian_panel_integrand(n, freq, centr - absc);
      SBRDF_PRECISE SBRDF_HIGHP float fval2 = sbrdf_gaussian_panel_integrand(n, freq, centr + absc);
      SBRDF_PRECISE SBRDF_HIGHP float fsum = fval1 + fval2;
      resk += sbrdf_gk15_wgk[jtw] * fsum;
    }
    for (SBRDF_HIGHP int j = 0; j < 4; ++j) {  // Kronrod-only abscissae
      SBRDF_HIGHP int jtwm1 = 2 * j;
      SBRDF_PRECISE SBRDF_HIGHP float absc = hlgth * sbrdf_gk15_xgk[jtwm1];
      SBRDF_PRECISE SBRDF_HIGHP float fval1 = sbrdf_gaussian_panel_integrand(n, freq, centr - absc);
      SBRDF_PRECISE SBRDF_HIGHP float fval2 = sbrdf_gaussian_panel_integrand(n, freq, centr + absc);
      SBRDF_PRECISE SBRDF_HIGHP float fsum = fval1 + fval2;
      resk += sbrdf_gk15_wgk[jtwm1] * fsum;
    }
    sum += resk * hlgth;  // gk15_result::value
  }
  return sum;
}

// ---- end of detail ----

// Normal-incidence energy of `gaussian` (coef = 1).
SBRDF_HIGHP float sbrdf_gaussian_energy(SBRDF_HIGHP float n) {
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  if (nc >= sbrdf_gaussian_series_min_n) {
    SBRDF_PRECISE SBRDF_HIGHP float series = sbrdf_pi_v / nc * sbrdf_gaussian_dawson_series(nc, 2.0);
    return series;
  }
  SBRDF_PRECISE SBRDF_HIGHP float panel =
      sbrdf_pi_v * sbrdf_gaussian_panel_integral(nc, 2.0, 0.5 * sbrdf_pi_v, sbrdf_gaussian_panels);
  return panel;
}

// Normal-incidence energy of `gaussian_half` (coef = 1).
SBRDF_HIGHP float sbrdf_gaussian_half_energy(SBRDF_HIGHP float n) {
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  if (nc >= sbrdf_gaussian_half_series_min_n) {
    SBRDF_PRECISE SBRDF_HIGHP float series = 4.0 * sbrdf_pi_v / nc * sbrdf_gaussian_dawson_series(nc, 8.0);
    return series;
  }
  SBRDF_PRECISE SBRDF_HIGHP float panel = 2.0 * sbrdf_pi_v *
      sbrdf_gaussian_panel_integral(nc, 4.0, 0.25 * sbrdf_pi_v, sbrdf_gaussian_half_panels);
  return panel;
}

// Normalization of `gaussian`: 1 / E(n), series for n >= 16, composite Kronrod below.
SBRDF_HIGHP float sbrdf_gaussian_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / sbrdf_gaussian_energy(n);
  return coef;
}

// Normalization of `gaussian_half`: 1 / E(n), series for n >= 64, composite Kronrod below.
SBRDF_HIGHP float sbrdf_gaussian_half_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / sbrdf_gaussian_half_energy(n);
  return coef;
}

// pi^2 / 4: the Gaussian lobe's alpha_max^2.
SBRDF_CONST SBRDF_HIGHP float sbrdf_quarter_pi_squared_v = 2.46740110027233965471;

// Importance sampling of the lobe cosine (C++: the same functions in the lobe's header).
// alpha^2 = -ln(1 - x K) / n, K = 1 - exp(-n pi^2/4); alpha held at pi/2.
sbrdf_lobe_sample sbrdf_gaussian_sample_lobe(SBRDF_HIGHP float xi, SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float q = sbrdf_quarter_pi_squared_v;
  SBRDF_HIGHP float x = sbrdf_saturate(xi);
  SBRDF_PRECISE SBRDF_HIGHP float omx = 1.0 - x;
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_PRECISE SBRDF_HIGHP float x0 = nc * q;
  SBRDF_PRECISE SBRDF_HIGHP float G = q * sbrdf_exprel(-x0);
  SBRDF_PRECISE SBRDF_HIGHP float K = nc * G;
  SBRDF_PRECISE SBRDF_HIGHP float y = x * K;
  SBRDF_PRECISE SBRDF_HIGHP float e = omx + x * exp(-x0);
  SBRDF_PRECISE SBRDF_HIGHP float z = -y / (2.0 - y);
  SBRDF_HIGHP float az = z < 0.0 ? -z : z;
  SBRDF_PRECISE SBRDF_HIGHP float lne_series = 2.0 * z * sbrdf_atanh_series(z);
  SBRDF_PRECISE SBRDF_HIGHP float lne_direct = log(e);
  SBRDF_HIGHP float lne = az < sbrdf_sampling_series_limit ? lne_series : lne_direct;
  SBRDF_PRECISE SBRDF_HIGHP float a2 = -lne / nc;
  SBRDF_PRECISE SBRDF_HIGHP float alpha = sqrt(sbrdf_nonnegative(a2));
  const SBRDF_HIGHP float half_pi = 0.5 * sbrdf_pi_v;
  alpha = alpha < half_pi ? alpha : half_pi;
  SBRDF_PRECISE SBRDF_HIGHP float cu = cos(alpha);
  SBRDF_HIGHP float u = sbrdf_saturate(cu);  // cos(float(pi/2)) = -4.4e-8 (xi -> 1): held at 0
  SBRDF_PRECISE SBRDF_HIGHP float s = sin(alpha);
  SBRDF_PRECISE SBRDF_HIGHP float rq = alpha / s;
  SBRDF_HIGHP float r = s > 0.0 ? rq : 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float density = 2.0 * r * e / G;
  SBRDF_PRECISE SBRDF_HIGHP float ratio = G / (2.0 * r);
  return sbrdf_make_lobe_sample(u, s, density, ratio);
}

SBRDF_HIGHP float sbrdf_gaussian_lobe_pdf(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float q = sbrdf_quarter_pi_squared_v;
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_HIGHP float alpha = sbrdf_lobe_acos(uc);
  SBRDF_PRECISE SBRDF_HIGHP float s = sqrt((1.0 - uc) * (1.0 + uc));
  SBRDF_PRECISE SBRDF_HIGHP float rq = alpha / s;
  SBRDF_HIGHP float r = s > 0.0 ? rq : 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float G = q * sbrdf_exprel(-nc * q);
  SBRDF_PRECISE SBRDF_HIGHP float density = 2.0 * r * sbrdf_gaussian_lobe(uc, nc) / G;
  return uc > 0.0 ? density : 0.0;
}

// Fast normalizations (fast_norm.glsl has the forms and how they were fitted).

// Fast sbrdf_gaussian_norm: m P(x), m = n + 3.
// P(0) = 1/pi: coef ~ (n + 2/3 + 8/(45 n)) / pi.
// Relative error <= 4.5e-5 on [1, 1e4] (measured 4.25e-5, at n ~ 53).
SBRDF_HIGHP float sbrdf_gaussian_norm_fast(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float p[7] = SBRDF_ARRAY_BEGIN(float, 7) 3.9498652889953236, -0.64763460281794583, 0.12460310448394060,
                              -0.74441767028140338, 0.31830988618379069, 0.0, 0.0 SBRDF_ARRAY_END;
  return sbrdf_fast_norm_poly_form(n, 3.0, p, 5);
}

// Fast sbrdf_gaussian_half_norm: m P(x), m = n + 6.
// P(0) = 1/(4 pi): coef ~ (n + 8/3) / (4 pi).
// Relative error <= 3.2e-5 on [1, 1e4] (measured 2.96e-5, at n ~ 190).
SBRDF_HIGHP float sbrdf_gaussian_half_norm_fast(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float p[7] = SBRDF_ARRAY_BEGIN(float, 7) 1604.7982533326328, -804.55266029975235, 129.90655331681123,
                              -5.1081119870798126, 0.37282294098145868, -0.26630254071623088,
                              0.079577471545947673 SBRDF_ARRAY_END;
  return sbrdf_fast_norm_poly_form(n, 6.0, p, 7);
}

#endif  // SBRDF_GAUSSIAN_GLSL
