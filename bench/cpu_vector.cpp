// CPU cases compiled with the auto-vectorizer on (-O3 -march=native, no -ffast-math): the batch
// API (batch.hpp) and the vector API in a loop the compiler may vectorize.
#include "cpu_kernels.hpp"
#include "cpu_cases.hpp"

// Out-of-line copies of the batch loops, compiled with the bench's flags: bench/check_vectorized.sh
// disassembles these symbols to show the packed instructions (docs/performance.md).
template void schlickbrdf::brdf_batch<schlickbrdf::model::modified_schlick, float>(
    const float* __restrict, const float* __restrict, const float* __restrict, float, float, float* __restrict,
    std::size_t);
template void schlickbrdf::lobe_batch<schlickbrdf::model::modified_schlick, float>(const float* __restrict, float,
                                                                                     float* __restrict, std::size_t);
// The half-vector variant's loop (chunked around the packed square roots, batch.hpp).
template void schlickbrdf::brdf_batch<schlickbrdf::model::modified_schlick_half, float>(
    const float* __restrict, const float* __restrict, const float* __restrict, float, float, float* __restrict,
    std::size_t);
// The original Schlick lobe's loop, for the comparison in docs/performance.md.
template void schlickbrdf::brdf_batch<schlickbrdf::model::schlick, float>(
    const float* __restrict, const float* __restrict, const float* __restrict, float, float, float* __restrict,
    std::size_t);

namespace schlickbrdf::bench {
namespace {

// The batch API: brdf_batch for the library's models, ggx_brdf_batch for GGX (batch.hpp).
template <int ID, class T>
void batch_brdf(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, material<T> m,
                T* __restrict out, std::size_t count) {
  if constexpr (ID < model_count) {
    brdf_batch<static_cast<model>(ID)>(NoL, NoV, LoV, m.shape, m.coef, out, count);
  } else {
    ggx_brdf_batch(NoL, NoV, LoV, m.shape, out, count);
  }
}

template <int ID, class T>
void batch_lobe(const T* __restrict u, material<T> m, T* __restrict out, std::size_t count) {
  if constexpr (ID < model_count) {
    lobe_batch<static_cast<model>(ID)>(u, m.shape, out, count);
  } else {
    api_lobe<ID>(u, m, out, count);
  }
}

// brdf_batch on `threads` threads, each over its own part of every chunk (the threads section:
// throughput of the batch API on both cores against one, timed by the wall clock).
template <int ID, class T>
void bm_batch_threads(benchmark::State& st) {
  const input_set<T>& in = inputs<T>();
  const material<T> m = bench_material<ID, T>();
  const std::size_t parts = std::size_t(st.threads()), part = std::size_t(st.thread_index());
  run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) {
    const std::size_t n = count / parts, first = n * part;
    batch_brdf<ID, T>(in.NoL.data() + off + first, in.NoV.data() + off + first, in.LoV.data() + off + first, m,
                      out + first, n);
  });
}

template <int ID, class T>
void register_threads_of(const char* t) {
  for (int threads : {1, 2}) {
    case_info c = cpu_case("threads", "brdf_batch", t, ID, std::to_string(threads));
    c.clock = clock_kind::wall;
    // Google Benchmark counts the iterations of all threads and averages their wall times, and an
    // iteration of one thread evaluates its part of a chunk.
    c.evals_per_iter = double(chunk_size / std::size_t(threads));
    add_case(c, [](benchmark::State& st) { bm_batch_threads<ID, T>(st); })->Threads(threads)->UseRealTime();
  }
}

template <class T>
void register_type() {
  const char* t = type_name<T>();
  for_each_bench_model([&](auto id) {
    constexpr int ID = decltype(id)::value;
    add_case(cpu_case("cpu", "brdf_vec_loop", t, ID),
             [](benchmark::State& st) { bm_vec<ID, T>(st, api_brdf_vec<ID, T>); });
    if constexpr (has_hand_version<ID>)
      add_case(cpu_case("abstraction", "brdf_vec_loop", t, ID, "hand"),
               [](benchmark::State& st) { bm_vec<ID, T>(st, hand_brdf_vec<ID, T>); });
    add_case(cpu_case("cpu", "brdf_batch", t, ID),
             [](benchmark::State& st) { bm_cos<ID, T>(st, batch_brdf<ID, T>); });
    if constexpr (has_hand_version<ID>)
      add_case(cpu_case("abstraction", "brdf_batch", t, ID, "hand"),
               [](benchmark::State& st) { bm_cos<ID, T>(st, hand_brdf_cos<ID, T>); });
    add_case(cpu_case("cpu", "lobe_batch", t, ID),
             [](benchmark::State& st) { bm_lobe<ID, T>(st, batch_lobe<ID, T>); });
    if constexpr (has_hand_version<ID>)
      add_case(cpu_case("abstraction", "lobe_batch", t, ID, "hand"),
               [](benchmark::State& st) { bm_lobe<ID, T>(st, hand_lobe_loop<ID, T>); });
    register_threads_of<ID, T>(t);
  });
}

}  // namespace

void register_cpu_vector() {
  register_type<float>();
  register_type<double>();
}

}  // namespace schlickbrdf::bench
