// consumer_strict: every public function template of schlickbrdf instantiated for float, double
// and long double under the strict flags of CMakeLists.txt (a warning in an instantiation shows
// only when it happens). Run, it prints one sum so the calls are not optimized away.
#include <schlickbrdf/schlickbrdf.hpp>

#include <cstdio>

namespace sb = schlickbrdf;

namespace {

template <class T>
T per_model() {
  T acc = T(0);
  const T n = T(10), u = T(0.5);
  const glm::vec<3, T> N(T(0), T(0), T(1)), L(T(0), T(0.6), T(0.8)), V(T(0), T(-0.6), T(0.8));
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    acc += sb::model_traits<M>::brdf(T(0.8), T(0.8), T(0.28), n, T(1));
    acc += sb::model_traits<M>::lobe(u, n) + sb::model_traits<M>::norm(n) + sb::model_traits<M>::norm_fast(n);
    acc += sb::brdf<M>(N, L, V, n, T(1)) + sb::brdf<M>(sb::energy_form::neumann, T(0.8), T(0.8), T(0.28), n, T(1));
    sb::sample_result<T> s = sb::sample<M>(N, V, n, T(1), T(0.3), T(0.7));
    acc += s.pdf + s.weight + sb::pdf<M>(T(0.8), T(0.8), T(0.28), n) + sb::pdf<M>(N, V, L, n);
    acc += sb::sample_lobe<M>(T(0.3), n).density + sb::lobe_pdf<M>(u, n);
    T a[4] = {T(0.1), T(0.2), T(0.3), T(0.4)}, o[4] = {};
    sb::brdf_batch<M>(a, a, a, n, T(1), o, 4);
    sb::lobe_batch<M>(a, n, o, 4);
    sb::pdf_batch<M>(a, a, a, n, o, 4);
    glm::vec<3, T> Ns[2] = {N, N}, Vs[2] = {V, V};
    sb::sample_result<T> out[2];
    sb::sample_batch<M>(Ns, Vs, a, a, n, T(1), out, 2);
    acc += o[0] + out[0].weight;
  });
  return acc;
}

template <class T>
T runtime_models() {
  T acc = T(0);
  const T n = T(10);
  const glm::vec<3, T> N(T(0), T(0), T(1)), L(T(0), T(0.6), T(0.8)), V(T(0), T(-0.6), T(0.8));
  for (const sb::model_info& mi : sb::model_table) {
    acc += sb::brdf(mi.id, T(0.8), T(0.8), T(0.28), n, T(1)) + sb::norm(mi.id, n) + sb::brdf(mi.id, N, L, V, n, T(1));
    acc += sb::lobe(mi.lobe, T(0.5), n) + sb::lobe_cosine(mi.param, T(0.8), T(0.8), T(0.28));
    for (int k = 0; k < sb::norm_method_count; ++k) {
      acc += sb::norm_analytic(mi.id, static_cast<sb::norm_method>(k), n);
      acc += sb::normalization(mi.id, static_cast<sb::norm_method>(k), n);
    }
    acc += sb::energy_error(mi.id, sb::norm_method::exact, n);
    acc += sb::directional_albedo(mi.id, n, T(1), T(0.5), T(1e-4)).value + sb::numeric_energy(mi.id, n).value;
    acc += sb::max_albedo(mi.id, n, T(1), T(1e-3)).albedo;
    acc += sb::energy_threshold(mi.id, mi.default_method, n, n).n;  // n_lo = n_hi: one gain evaluation
    acc += sb::pdf(mi.id, T(0.8), T(0.8), T(0.28), n) + sb::pdf(mi.id, N, V, L, n);
    acc += sb::sample(mi.id, N, V, n, T(1), T(0.3), T(0.7)).weight;
    acc += sb::sampling_efficiency(mi.id, n, T(0.5), 16, 1u).mean;
    T a[3] = {T(0.1), T(0.2), T(0.3)}, o[3] = {};
    sb::brdf_batch(mi.id, a, a, a, n, T(1), o, 3);
    sb::lobe_batch(mi.id, a, n, o, 3);
    sb::pdf_batch(mi.id, a, a, a, n, o, 3);
    acc += o[0];
    for (int f = 0; f < sb::energy_form_count; ++f) {
      const auto form = static_cast<sb::energy_form>(f);
      acc += sb::brdf(mi.id, form, T(0.8), T(0.8), T(0.28), n, T(1)) + sb::brdf(mi.id, form, N, L, V, n, T(1));
      acc += sb::directional_albedo(mi.id, form, n, T(1), T(0.5), T(1e-4)).value;
      acc += sb::max_albedo(mi.id, form, n, T(1), T(1e-3)).albedo + sb::conserving_norm(mi.id, form, n);
      acc += sb::fitted_albedo(sb::make_albedo_fit(mi.id, form, n), T(0.5)) + sb::fitted_average(sb::make_albedo_fit(mi.id, form, n));
      const sb::energy_material<T> mat = sb::make_energy_material(mi.id, n, sb::energy_options{form, true, true});
      acc += sb::brdf(mat, T(0.8), T(0.8), T(0.28)) + sb::brdf(mat, N, L, V) + sb::pdf(mat, N, V, L);
      acc += sb::sample(mat, N, V, T(0.3), T(0.7)).weight + sb::material_albedo(mat, T(0.5), T(1e-4)).value;
      acc += sb::base_albedo(mat, T(0.5)) + sb::compensation_brdf(mat, T(0.8), T(0.8));
      const sb::albedo_column<T> column = sb::make_albedo_column(sb::make_albedo_fit(mi.id, form, n));
      acc += sb::column_albedo(column, T(0.5)) + sb::column_average(column);
      const sb::energy_material<float> fmat =
          sb::make_energy_material(mi.id, static_cast<float>(n), sb::energy_options{form, false, true});
      acc += static_cast<T>(sb::gpu_material(fmat).e[0]);
    }
  }
  return acc;
}

template <class T>
T helpers() {
  const T u = T(0.5), n = T(2);
  T acc = sb::modified_schlick_norm_paper(n) + sb::blinn_phong_norm_blinn8(n) + sb::acos_poly(u) + sb::lobe_acos(u);
  acc += sb::saturate(u) + sb::nonnegative(u) + sb::lobe_specularity(n) + sb::clamp_specularity(n);
  acc += sb::floor_denominator(u) + sb::reflect_cosine(u, u, u) + sb::half_cosine(u, u, u);
  acc += sb::above_horizon(u, u) ? T(1) : T(0);
  acc += sb::modified_schlick_moment(n) + sb::modified_schlick_half_moment(n) + sb::schlick_moment(n);
  acc += sb::schlick_half_moment(n) + sb::gaussian_energy(n) + sb::gaussian_half_energy(n);
  acc += sb::lyon_moment(n) + sb::lyon_half_moment(n) + sb::lyon_lobe<1>(u, n) + sb::lyon_lobe<1024>(u, n);
  auto square = [](T x) { return x * x; };
  const T points[2] = {T(0.25), T(0.5)};
  acc += sb::integrate(square, T(0), T(1), T(0), T(1e-6), 50).value;
  acc += sb::integrate(square, T(0), T(1), points, 2, T(0), T(1e-6), 50).value;
  acc += sb::gauss_kronrod15(square, T(0), T(1)).value;
  acc += sb::ggx_brdf(u, u, u, T(0.3)) + sb::ggx_distribution(u, T(0.3)) + sb::ggx_visibility(u, u, T(0.3));
  acc += sb::ggx_clamp_alpha(u);
  T g[3] = {T(0.1), T(0.2), T(0.3)}, go[3] = {};
  sb::ggx_brdf_batch(g, g, g, T(0.3), go, 3);
  acc += go[0];
  acc += sb::phong_exponent_equivalent(sb::model::schlick, n).value + sb::ggx_alpha_equivalent(sb::model::schlick, n).value;
  acc += sb::specularity_from_phong_exponent(sb::model::schlick, n).value;
  acc += sb::specularity_from_ggx_alpha(sb::model::schlick, T(0.3)).value;
  acc += sb::convert_parameter(sb::conversion_family{true, sb::model::phong}, T(0.3),
                               sb::conversion_family{false, sb::model::gaussian}).value;
  acc += sb::phong_exponent_fast(sb::model::phong, n) + sb::ggx_alpha_fast(sb::model::phong, n);
  acc += sb::specularity_from_phong_exponent_fast(sb::model::phong, n);
  acc += sb::specularity_from_ggx_alpha_fast(sb::model::phong, T(0.3));
  acc += sb::conversion_fast(sb::model::phong, sb::conversion_kind::ggx_alpha, n) + sb::conversion_fit_eval(sb::conversion_fits[0], n);
  glm::vec<3, T> b1(T(0)), b2(T(0));
  sb::orthonormal_basis(glm::vec<3, T>(T(0), T(0), T(1)), b1, b2);
  acc += b1.x + sb::mirror(glm::vec<3, T>(T(0), T(0), T(1)), glm::vec<3, T>(T(0), T(0.6), T(0.8))).z;
  return acc;
}

template <class T>
T all() {
  return per_model<T>() + runtime_models<T>() + helpers<T>();
}

}  // namespace

int main() {
  const long double sum = static_cast<long double>(all<float>()) + static_cast<long double>(all<double>()) +
                          all<long double>();
  std::printf("strict consumer: sum %.6Lg, version %d; %s; %s\n", sum, SCHLICKBRDF_VERSION,
              sb::check_specularity(0.0).c_str(), sb::check_method(sb::model::phong, sb::norm_method::fast).c_str());
  return sb::find_model("phong") && sb::find_method("exact") && !sb::model_names().empty() ? 0 : 1;
}
