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

  // sampling.glsl
  s += sbrdf_exprel(u) + sbrdf_atanh_series(0.25 * u) + sbrdf_log_ratio(u + 1.0, 2.0) + sbrdf_dot3(N, L);
  vec3 b1, b2;
  sbrdf_orthonormal_basis(N, b1, b2);
  s += dot(b1, b2);
  sbrdf_unit_draw ud = sbrdf_linear_warp(u, 0.5);
  s += ud.v + ud.omv + sbrdf_linear_warp_density(u, 0.5);
  sbrdf_proposal_draw pd = sbrdf_inverse_square_draw(ud.v, ud.omv, n, 1.25);
  s += pd.u + pd.omu + pd.w + pd.k;
  pd = sbrdf_inverse_linear_draw(ud.v, ud.omv, n, 1.0, sbrdf_log_ratio(1.0, n));
  s += pd.u + sbrdf_modified_schlick_warp_lambda(n) + sbrdf_schlick_warp_lambda(n, log(n));
  sbrdf_lobe_sample ls = sbrdf_finish_lobe_sample(u, 1.0 - u, 1.0, 1.0);
  s += ls.cos_theta + ls.sin_theta + ls.density + ls.ratio;
  ls = sbrdf_modified_schlick_sample_lobe(u, n);
  s += ls.cos_theta + sbrdf_modified_schlick_lobe_pdf(u, n);
  ls = sbrdf_schlick_sample_lobe(u, n);
  s += ls.cos_theta + sbrdf_schlick_lobe_pdf(u, n);
  ls = sbrdf_cosine_power_sample_lobe(u, n);
  s += ls.cos_theta + sbrdf_cosine_power_lobe_pdf(u, n);
  ls = sbrdf_gaussian_sample_lobe(u, n);
  s += ls.cos_theta + sbrdf_gaussian_lobe_pdf(u, n);
  sbrdf_sample_result sr = sbrdf_sample_reflect(N, V, ls, 1.0, u);
  s += sr.pdf + sbrdf_sample_half(N, V, ls, 1.0, u).weight;
  s += sbrdf_reflect_pdf(u) + sbrdf_half_vh(LoV) + sbrdf_half_abs_cosine(NoL, NoV, LoV) + sbrdf_half_pdf(u, LoV);
  s += sbrdf_modified_schlick_sample(N, V, n, 1.0, u, u).weight + sbrdf_modified_schlick_half_sample(N, V, n, 1.0, u, u).weight;
  s += sbrdf_schlick_sample(N, V, n, 1.0, u, u).weight + sbrdf_schlick_half_sample(N, V, n, 1.0, u, u).weight;
  s += sbrdf_phong_sample(N, V, n, 1.0, u, u).weight + sbrdf_blinn_phong_sample(N, V, n, 1.0, u, u).weight;
  s += sbrdf_gaussian_sample(N, V, n, 1.0, u, u).weight + sbrdf_gaussian_half_sample(N, V, n, 1.0, u, u).weight;
  s += sbrdf_modified_schlick_pdf(NoL, NoV, LoV, n) + sbrdf_modified_schlick_half_pdf(NoL, NoV, LoV, n);
  s += sbrdf_schlick_pdf(NoL, NoV, LoV, n) + sbrdf_schlick_half_pdf(NoL, NoV, LoV, n);
  s += sbrdf_phong_pdf(NoL, NoV, LoV, n) + sbrdf_blinn_phong_pdf(NoL, NoV, LoV, n);
  s += sbrdf_gaussian_pdf(NoL, NoV, LoV, n) + sbrdf_gaussian_half_pdf(NoL, NoV, LoV, n);
  for (int m = 0; m < SBRDF_MODEL_COUNT; ++m) {
    sr = sbrdf_sample(m, N, V, n, 1.0, u, u);
    s += sr.weight + (sr.valid ? 1.0 : 0.0) + dot(sr.L, N) + sbrdf_pdf(m, NoL, NoV, LoV, n);
    s += sbrdf_pdf_vec(m, N, V, L, n) + sbrdf_half_pdf_vec(m, N, V, L, n) + sbrdf_lobe_pdf(m, u, n);
    s += sbrdf_sample_lobe(m, u, n).ratio + float(sbrdf_model_lobe(m) + sbrdf_model_parametrization(m));
  }
  s += sbrdf_half_pdf_vh_floor + sbrdf_quarter_pi_squared_v;
  return s;
}

#endif  // SBRDF_TEST_CALL_ALL_GLSL
