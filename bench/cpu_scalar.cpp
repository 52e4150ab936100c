// CPU cases of one call at a time: this file is compiled with the auto-vectorizer off
// (-fno-tree-vectorize; bench/CMakeLists.txt), so a loop of public scalar calls costs what one
// call costs inside a renderer's per-sample code, and the hand-written twin of the same formula
// is compiled under the same rules. Also the normalizations (once per material, per call).
#include "cpu_cases.hpp"
#include "cpu_kernels.hpp"

#include <schlickbrdf/fast_norm.hpp>

namespace schlickbrdf::bench {
namespace {

// The cheap shader approximations (fast_norm.hpp) of the models that have one.
template <model M>
constexpr bool has_fast_norm = M == model::modified_schlick || M == model::modified_schlick_half ||
                               M == model::schlick || M == model::schlick_half || M == model::gaussian ||
                               M == model::gaussian_half;

template <model M, class T>
T fast_norm(T n) {
  if constexpr (M == model::modified_schlick) return modified_schlick_norm_fast(n);
  else if constexpr (M == model::modified_schlick_half) return modified_schlick_half_norm_fast(n);
  else if constexpr (M == model::schlick) return schlick_norm_fast(n);
  else if constexpr (M == model::schlick_half) return schlick_half_norm_fast(n);
  else if constexpr (M == model::gaussian) return gaussian_norm_fast(n);
  else return gaussian_half_norm_fast(n);
}

template <class T, class F>
void bm_norm(benchmark::State& st, F norm_of) {
  const std::vector<T>& nv = inputs<T>().specularity;
  run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) {
    const T* __restrict n = nv.data() + off;
    for (std::size_t i = 0; i < count; ++i) out[i] = norm_of(n[i]);
  });
}

template <class T, class F>
void add_norm(int id, const char* method, F norm_of) {
  add_case(cpu_case("norm", method, type_name<T>(), id), [norm_of](benchmark::State& st) { bm_norm<T>(st, norm_of); });
}

template <class T>
void register_norms() {
  for_each_bench_model([&](auto tag) {
    constexpr int ID = decltype(tag)::value;
    if constexpr (ID == ggx_id) {
      add_norm<T>(ID, "alpha", [](T n) { return ggx_alpha(n); });
    } else {
      constexpr model M = static_cast<model>(ID);
      add_norm<T>(ID, norm_method_name(info(M).default_method), [](T n) { return model_traits<M>::norm(n); });
      if constexpr (M == model::modified_schlick)
        add_norm<T>(ID, "paper", [](T n) { return modified_schlick_norm_paper(n); });
      if constexpr (M == model::blinn_phong)
        add_norm<T>(ID, "blinn8", [](T n) { return blinn_phong_norm_blinn8(n); });
      if constexpr (has_fast_norm<M>) add_norm<T>(ID, "fast", [](T n) { return fast_norm<M>(n); });
    }
  });
}

template <class T>
void register_type() {
  const char* t = type_name<T>();
  for_each_bench_model([&](auto id) {
    constexpr int ID = decltype(id)::value;
    add_case(cpu_case("cpu", "brdf_vec_scalar", t, ID),
             [](benchmark::State& st) { bm_vec<ID, T>(st, api_brdf_vec<ID, T>); });
    if constexpr (has_hand_version<ID>)
      add_case(cpu_case("abstraction", "brdf_vec_scalar", t, ID, "hand"),
               [](benchmark::State& st) { bm_vec<ID, T>(st, hand_brdf_vec<ID, T>); });
    add_case(cpu_case("cpu", "brdf_scalar", t, ID),
             [](benchmark::State& st) { bm_cos<ID, T>(st, api_brdf_cos<ID, T>); });
    if constexpr (has_hand_version<ID>)
      add_case(cpu_case("abstraction", "brdf_scalar", t, ID, "hand"),
               [](benchmark::State& st) { bm_cos<ID, T>(st, hand_brdf_cos<ID, T>); });
    add_case(cpu_case("cpu", "lobe_scalar", t, ID),
             [](benchmark::State& st) { bm_lobe<ID, T>(st, api_lobe<ID, T>); });
    if constexpr (has_hand_version<ID>)
      add_case(cpu_case("abstraction", "lobe_scalar", t, ID, "hand"),
               [](benchmark::State& st) { bm_lobe<ID, T>(st, hand_lobe_loop<ID, T>); });
  });
}

}  // namespace

void register_cpu_scalar() {
  register_type<float>();
  register_type<double>();
  register_norms<float>();
  register_norms<double>();
}

}  // namespace schlickbrdf::bench
