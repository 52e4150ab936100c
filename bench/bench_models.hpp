#pragma once
// The models the benchmark measures: every row of schlickbrdf::model_table, in table order, then
// GGX (bench/ggx.hpp). Each is seen through one interface, bench_model<ID>:
//   material(n)          -> {shape, coef}: what a renderer computes once per material
//                           (library models: {n, <model>_norm(n)}; GGX: {alpha(n), 1})
//   brdf(NoL, NoV, LoV, m), lobe(u, m), lobe_cosine(NoL, NoV, LoV)
// so a benchmark loop is written once and instantiated per model at compile time.

#include <string>
#include <type_traits>

#include <schlickbrdf/schlickbrdf.hpp>

#include "ggx.hpp"

namespace schlickbrdf::bench {

// Bench-only id of GGX, after the library's ids (GLSL twin: SBRDF_BENCH_GGX in bench/shaders).
constexpr int ggx_id = model_count;
constexpr int bench_model_count = model_count + 1;

inline std::string bench_model_name(int id) {
  return id == ggx_id ? std::string("ggx") : std::string(info(static_cast<model>(id)).name);
}

template <class T>
struct material {
  T shape;  // n for the library's lobes, alpha for GGX
  T coef;   // normalization coefficient (1 for GGX, whose D is normalized by construction)
};

template <int ID>
struct bench_model {
  static_assert(ID >= 0 && ID < model_count, "bench_model: not a library model id");
  static constexpr model M = static_cast<model>(ID);
  using traits = model_traits<M>;

  template <class T>
  static material<T> make_material(T n) {
    return {n, traits::template norm<T>(n)};
  }
  template <class T>
  static SBRDF_FUNC T brdf(T NoL, T NoV, T LoV, const material<T>& m) {
    return traits::brdf(NoL, NoV, LoV, m.shape, m.coef);
  }
  template <class T>
  static SBRDF_FUNC T lobe(T u, const material<T>& m) {
    return traits::lobe(u, m.shape);
  }
  template <class T>
  static SBRDF_FUNC T lobe_cosine(T NoL, T NoV, T LoV) {
    return schlickbrdf::lobe_cosine(info(M).param, NoL, NoV, LoV);
  }
};

template <>
struct bench_model<ggx_id> {
  template <class T>
  static material<T> make_material(T n) {
    return {ggx_alpha(n), T(1)};
  }
  template <class T>
  static SBRDF_FUNC T brdf(T NoL, T NoV, T LoV, const material<T>& m) {
    return ggx_brdf(NoL, NoV, LoV, m.shape);
  }
  // The "lobe" of GGX is its distribution D(N.H).
  template <class T>
  static SBRDF_FUNC T lobe(T u, const material<T>& m) {
    return ggx_distribution(u, m.shape);
  }
  template <class T>
  static SBRDF_FUNC T lobe_cosine(T NoL, T NoV, T LoV) {
    return half_cosine(NoL, NoV, LoV);
  }
};

// f(std::integral_constant<int, ID>{}) for every bench model: the table's models, then GGX.
template <class F>
void for_each_bench_model(F&& f) {
  for_each_model([&](auto tag) { f(std::integral_constant<int, static_cast<int>(decltype(tag)::value)>{}); });
  f(std::integral_constant<int, ggx_id>{});
}

}  // namespace schlickbrdf::bench
