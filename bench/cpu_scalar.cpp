// CPU cases of one call at a time: this file is compiled with the auto-vectorizer off
// (-fno-tree-vectorize; bench/CMakeLists.txt), so a loop of public scalar calls costs what one
// call costs inside a renderer's per-sample code, and the hand-written twin of the same formula
// is compiled under the same rules. Also the normalizations (once per material, per call).
#include "cpu_cases.hpp"
#include "cpu_kernels.hpp"

#include <schlickbrdf/fast_norm.hpp>

namespace schlickbrdf::bench {
namespace {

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

template <model M, norm_method Method, class T>
void add_method_norm() {
  if constexpr (supports(M, Method))
    add_norm<T>(static_cast<int>(M), norm_method_name(Method), [](T n) { return model_traits<M>::norm_by(Method, n); });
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
      // The model's other analytic methods (model_list.inc's columns): the paper's fit, blinn8,
      // and the cheap shader approximation (fast_norm.hpp).
      add_method_norm<M, norm_method::paper, T>();
      add_method_norm<M, norm_method::blinn8, T>();
      add_method_norm<M, norm_method::fast, T>();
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
