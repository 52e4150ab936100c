#pragma once
// Loops shared by cpu_vector.cpp (auto-vectorizer on) and cpu_scalar.cpp (off). Everything here
// sits in an unnamed namespace, so each of the two files gets its own copy compiled with its own
// flags; a shared inline copy would let the linker pick either version for both.

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include "bench_models.hpp"
#include "inputs.hpp"
#include "registry.hpp"

namespace schlickbrdf::bench {
namespace {

template <class T>
const char* type_name() {
  return sizeof(T) == sizeof(float) ? "float" : "double";
}

// Output chunk of the calling file (one per type).
template <class T>
T* output_chunk() {
  static std::vector<T> out(chunk_size);
  return out.data();
}

// Calls body(offset, count) once per iteration on the next chunk of the input pool. count is
// laundered through DoNotOptimize so the loops cannot specialize on a constant trip count; the
// output stays observable (DoNotOptimize on its address, then ClobberMemory: the stores happen).
template <class T, class Body>
void run_chunks(benchmark::State& st, Body&& body) {
  T* out = output_chunk<T>();
  std::size_t offset = 0;
  std::size_t count = chunk_size;
  for (auto _ : st) {
    benchmark::DoNotOptimize(count);
    body(offset, count, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
    offset = (offset + chunk_size) & (pool_size - 1);
  }
}

template <int ID, class T>
material<T> bench_material() {
  material<T> m = bench_model<ID>::make_material(static_cast<T>(current_config().n));
  return {opaque(m.shape), opaque(m.coef)};  // runtime values, as a material read from a scene is
}

// ---- the public API in loops ----------------------------------------------------------------

// brdf<M>(N, L, V, n, coef) per element (vector.hpp), the call a renderer writes.
template <int ID, class T>
void api_brdf_vec(const glm::vec<3, T>* __restrict N, const glm::vec<3, T>* __restrict L,
                  const glm::vec<3, T>* __restrict V, material<T> m, T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if constexpr (ID < model_count) {
      out[i] = brdf<static_cast<model>(ID)>(N[i], L[i], V[i], m.shape, m.coef);
    } else {
      out[i] = bench_model<ID>::brdf(glm::dot(N[i], L[i]), glm::dot(N[i], V[i]), glm::dot(L[i], V[i]), m);
    }
  }
}

// <model>_brdf(NoL, NoV, LoV, n, coef) per element (model_traits<M>::brdf).
template <int ID, class T>
void api_brdf_cos(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, material<T> m,
                  T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = bench_model<ID>::brdf(NoL[i], NoV[i], LoV[i], m);
}

// <lobe>_lobe(u, n) per element (model_traits<M>::lobe).
template <int ID, class T>
void api_lobe(const T* __restrict u, material<T> m, T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = bench_model<ID>::lobe(u[i], m);
}

// ---- the same formulas written out by hand (abstraction cost) -------------------------------

template <class T>
inline T hand_modified_schlick_lobe(T u, T n) {
  T uc = u > T(0) ? u : T(0);
  uc = uc < T(1) ? uc : T(1);
  T nc = n > T(0) ? n : T(0);  // lobe_specularity: max(n, 0) capped at the largest finite value
  nc = nc < std::numeric_limits<T>::max() ? nc : std::numeric_limits<T>::max();
  T d = nc * (T(1) - uc) + T(1.25) * uc;
  T den = T(1.25) * d * d;
  den = den > std::numeric_limits<T>::min() ? den : std::numeric_limits<T>::min();
  T v = T(2) * uc / den;
  return u > T(0) ? v : T(0);
}

template <class T>
inline T hand_phong_lobe(T u, T n) {
  T uc = u > T(0) ? u : T(0);
  uc = uc < T(1) ? uc : T(1);
  T nc = n > T(0) ? n : T(0);
  nc = nc < std::numeric_limits<T>::max() ? nc : std::numeric_limits<T>::max();
  T v = std::pow(uc, nc);
  return uc > T(0) ? v : T(0);
}

// modified_schlick_half is the modified Schlick lobe at u = N.H: for L and V above the horizon
// N.H > 0 always, so its rows time the same lobe code with a branch that never changes
// direction (modified_schlick's R.V is <= 0 for a third of the inputs, in no pattern).
template <int ID>
constexpr bool is_modified_schlick_lobe =
    ID == static_cast<int>(model::modified_schlick) || ID == static_cast<int>(model::modified_schlick_half);

template <int ID, class T>
inline T hand_lobe(T u, T n) {
  if constexpr (is_modified_schlick_lobe<ID>) return hand_modified_schlick_lobe(u, n);
  else return hand_phong_lobe(u, n);
}

template <int ID, class T>
inline T hand_brdf(T NoL, T NoV, T LoV, T n, T coef) {
  T u;
  if constexpr (ID == static_cast<int>(model::modified_schlick_half)) {
    T len2 = T(2) + T(2) * LoV;
    len2 = len2 > std::numeric_limits<T>::min() ? len2 : std::numeric_limits<T>::min();
    u = (NoL + NoV) / std::sqrt(len2);
  } else {
    u = T(2) * NoL * NoV - LoV;
  }
  T f = coef * hand_lobe<ID>(u, n);
  return NoL > T(0) && NoV > T(0) ? f : T(0);
}

template <int ID, class T>
void hand_brdf_vec(const glm::vec<3, T>* __restrict N, const glm::vec<3, T>* __restrict L,
                   const glm::vec<3, T>* __restrict V, material<T> m, T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec<3, T>& n = N[i];
    const glm::vec<3, T>& l = L[i];
    const glm::vec<3, T>& v = V[i];
    T NoL = n.x * l.x + n.y * l.y + n.z * l.z;
    T NoV = n.x * v.x + n.y * v.y + n.z * v.z;
    T LoV = l.x * v.x + l.y * v.y + l.z * v.z;
    out[i] = hand_brdf<ID>(NoL, NoV, LoV, m.shape, m.coef);
  }
}

template <int ID, class T>
void hand_brdf_cos(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, material<T> m,
                   T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = hand_brdf<ID>(NoL[i], NoV[i], LoV[i], m.shape, m.coef);
}

template <int ID, class T>
void hand_lobe_loop(const T* __restrict u, material<T> m, T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = hand_lobe<ID>(u[i], m.shape);
}

// Models with a hand-written twin in the abstraction table.
template <int ID>
constexpr bool has_hand_version = is_modified_schlick_lobe<ID> || ID == static_cast<int>(model::phong);

template <int ID, class T>
const std::vector<T>& lobe_inputs() {
  if constexpr (ID == ggx_id) {
    return inputs<T>().u_half;
  } else {
    return info(static_cast<model>(ID)).param == parametrization::reflect ? inputs<T>().u_reflect : inputs<T>().u_half;
  }
}

// ---- case bodies ----------------------------------------------------------------------------

template <int ID, class T, class Kernel>
void bm_vec(benchmark::State& st, Kernel kernel) {
  const input_set<T>& in = inputs<T>();
  material<T> m = bench_material<ID, T>();
  run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) {
    kernel(in.N.data() + off, in.L.data() + off, in.V.data() + off, m, out, count);
  });
}

template <int ID, class T, class Kernel>
void bm_cos(benchmark::State& st, Kernel kernel) {
  const input_set<T>& in = inputs<T>();
  material<T> m = bench_material<ID, T>();
  run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) {
    kernel(in.NoL.data() + off, in.NoV.data() + off, in.LoV.data() + off, m, out, count);
  });
}

template <int ID, class T, class Kernel>
void bm_lobe(benchmark::State& st, Kernel kernel) {
  const std::vector<T>& u = lobe_inputs<ID, T>();
  material<T> m = bench_material<ID, T>();
  run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) { kernel(u.data() + off, m, out, count); });
}

inline case_info cpu_case(const char* section, const char* column, const char* type, int id,
                          const std::string& param = "") {
  case_info c;
  c.section = section;
  c.column = column;
  c.type = type;
  c.model = bench_model_name(id);
  c.param = param;
  c.evals_per_iter = static_cast<double>(chunk_size);
  return c;
}

}  // namespace
}  // namespace schlickbrdf::bench
