// Calls every public function of the schlickbrdf GLSL twins once, so that the compile tests
// (tests/glsl/CMakeLists.txt) type-check each signature in every stage and GLSL version.
// Included after schlickbrdf.glsl (Vulkan) or pasted after schlickbrdf_all.glsl (OpenGL).
// Adding a public GLSL function means adding its call here.

#ifndef SBRDF_TEST_CALL_ALL_GLSL
#define SBRDF_TEST_CALL_ALL_GLSL

float sbrdf_test_call_all(vec3 N, vec3 L, vec3 V, float n) {
  float NoL = dot(N, L);
  float NoV = dot(N, V);
  float LoV = dot(L, V);
  float u = NoL;
  float s = 0.0;

  // common.glsl
  s += sbrdf_pi_v + sbrdf_float_min + sbrdf_float_epsilon + sbrdf_inv_sqrt2_v;
  s += sbrdf_specularity_min + sbrdf_specularity_max;
  s += sbrdf_saturate(u) + sbrdf_nonnegative(u) + sbrdf_lobe_specularity(n) + sbrdf_clamp_specularity(n);
  s += sbrdf_floor_denominator(u) + sbrdf_acos_poly(u) + sbrdf_lobe_acos(u);
  s += sbrdf_reflect_cosine(NoL, NoV, LoV) + sbrdf_half_cosine(NoL, NoV, LoV);
  s += sbrdf_above_horizon(NoL, NoV) ? 1.0 : 0.0;
  s += sbrdf_integer_power(u, 3) + sbrdf_rational_moment_series_limit;
  s += float(sbrdf_rational_moment_max_terms);
  float p3[3] = float[3](0.0, 0.0, 1.0);
  float p5[5] = float[5](0.0, 0.0, -1.0, 0.0, 2.0);
  s += sbrdf_rational_moment_2(p3, n, 1.0, 1, 0.0);
  s += sbrdf_rational_moment_4(p5, n, 1.0, 1, sbrdf_inv_sqrt2_v);

  // modified_schlick.glsl
  s += sbrdf_modified_schlick_c;
  s += sbrdf_modified_schlick_lobe(u, n) + sbrdf_modified_schlick_moment(n);
  s += sbrdf_modified_schlick_norm(n) + sbrdf_modified_schlick_norm_paper(n);
  s += sbrdf_modified_schlick_half_moment(n) + sbrdf_modified_schlick_half_norm(n);
  s += sbrdf_modified_schlick_brdf(NoL, NoV, LoV, n, 1.0);
  s += sbrdf_modified_schlick_half_brdf(NoL, NoV, LoV, n, 1.0);

  // schlick.glsl
  s += sbrdf_schlick_lobe(u, n) + sbrdf_schlick_moment(n) + sbrdf_schlick_norm(n);
  s += sbrdf_schlick_half_moment(n) + sbrdf_schlick_half_norm(n);
  s += sbrdf_schlick_brdf(NoL, NoV, LoV, n, 1.0) + sbrdf_schlick_half_brdf(NoL, NoV, LoV, n, 1.0);

  // cosine_power.glsl
  s += sbrdf_cosine_power_lobe(u, n) + sbrdf_phong_norm(n) + sbrdf_blinn_phong_norm(n);
  s += sbrdf_blinn_phong_norm_blinn8(n);
  s += sbrdf_phong_brdf(NoL, NoV, LoV, n, 1.0) + sbrdf_blinn_phong_brdf(NoL, NoV, LoV, n, 1.0);

  // gaussian.glsl
  s += sbrdf_gaussian_lobe(u, n);
  s += sbrdf_gaussian_series_min_n + sbrdf_gaussian_half_series_min_n;
  s += float(sbrdf_gaussian_panels + sbrdf_gaussian_half_panels + sbrdf_gaussian_series_max_terms);
  s += sbrdf_gk15_xgk[0] + sbrdf_gk15_wgk[7];
  s += sbrdf_gaussian_dawson_series(n, 2.0) + sbrdf_gaussian_panel_integrand(n, 2.0, u);
  s += sbrdf_gaussian_panel_integral(n, 2.0, 0.5 * sbrdf_pi_v, sbrdf_gaussian_panels);
  s += sbrdf_gaussian_energy(n) + sbrdf_gaussian_half_energy(n);
  s += sbrdf_gaussian_norm(n) + sbrdf_gaussian_half_norm(n);
  s += sbrdf_gaussian_brdf(NoL, NoV, LoV, n, 1.0) + sbrdf_gaussian_half_brdf(NoL, NoV, LoV, n, 1.0);

  // fast_norm.glsl
  s += sbrdf_modified_schlick_norm_fast(n) + sbrdf_modified_schlick_half_norm_fast(n);
  s += sbrdf_schlick_norm_fast(n) + sbrdf_schlick_half_norm_fast(n);
  s += sbrdf_gaussian_norm_fast(n) + sbrdf_gaussian_half_norm_fast(n);

  // models.glsl
  s += float(SBRDF_MODEL_COUNT + SBRDF_NORM_METHOD_COUNT + SBRDF_LOBE_GAUSSIAN + SBRDF_PARAMETRIZATION_HALF);
  s += float(sbrdf_method_bit(SBRDF_NORM_METHOD_BLINN8));
  s += sbrdf_supports(SBRDF_MODEL_BLINN_PHONG, SBRDF_NORM_METHOD_BLINN8) ? 1.0 : 0.0;
  for (int l = SBRDF_LOBE_MODIFIED_SCHLICK; l <= SBRDF_LOBE_GAUSSIAN; ++l) s += sbrdf_lobe(l, u, n);
  s += sbrdf_lobe_cosine(SBRDF_PARAMETRIZATION_REFLECT, NoL, NoV, LoV);
  for (int m = 0; m < SBRDF_MODEL_COUNT; ++m) {
    float coef = sbrdf_norm(m, n) + sbrdf_norm_fast(m, n);
    s += sbrdf_brdf(m, NoL, NoV, LoV, n, coef) + sbrdf_brdf_vec(m, N, L, V, n, coef);
    for (int method = 0; method < SBRDF_NORM_METHOD_COUNT; ++method) s += sbrdf_norm_analytic(m, method, n);
  }
  s += sbrdf_modified_schlick_brdf_vec(N, L, V, n, 1.0) + sbrdf_modified_schlick_half_brdf_vec(N, L, V, n, 1.0);
  s += sbrdf_schlick_brdf_vec(N, L, V, n, 1.0) + sbrdf_schlick_half_brdf_vec(N, L, V, n, 1.0);
  s += sbrdf_phong_brdf_vec(N, L, V, n, 1.0) + sbrdf_blinn_phong_brdf_vec(N, L, V, n, 1.0);
  s += sbrdf_gaussian_brdf_vec(N, L, V, n, 1.0) + sbrdf_gaussian_half_brdf_vec(N, L, V, n, 1.0);
  s += dot(sbrdf_mirror(N, L), V);
  return s;
}

#endif  // SBRDF_TEST_CALL_ALL_GLSL
