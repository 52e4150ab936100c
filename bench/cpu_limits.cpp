// The limit of the rational models' batch loops on this CPU: the divider. Each of their elements
// needs some divisions and square roots (rational_op_mix in report.cpp counts them from the
// formulas), which on x86 go through one divide / square-root unit, while the few multiplies,
// adds and selects around them run on other ports in parallel. So ns per element is at least
//   divisions * t_div + square roots * t_sqrt,
// with t_div and t_sqrt the unit's time per element at the vector width the compiler picks. Both
// are measured here, in the same run, by loops that do nothing else (one load or two, the
// operation, one store: the loads and the store issue on other ports), compiled with the bench's
// flags and -fno-math-errno (bench/CMakeLists.txt), without which GCC calls sqrt one element at a
// time to set errno and the loop would time that call instead of the unit.
#include <cmath>
#include <cstddef>

#include "cpu_cases.hpp"
#include "cpu_kernels.hpp"
#include "inputs.hpp"
#include "registry.hpp"

namespace schlickbrdf::bench {
namespace {

// out = NoL / (2 + LoV): a divisor in [1, 3], never 0 or subnormal (no slow path).
template <class T>
void divide_loop(const T* __restrict NoL, const T* __restrict LoV, T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = NoL[i] / (T(2) + LoV[i]);
}

// out = sqrt(2 + 2 L.V), the half-vector cosine's square root (argument in [0, 4]).
template <class T>
void sqrt_loop(const T* __restrict LoV, T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = std::sqrt(T(2) + T(2) * LoV[i]);
}

template <class T>
case_info limit_case(const char* column) {
  case_info c;
  c.section = "limits";
  c.column = column;
  c.type = type_name<T>();
  c.model = "unit";
  c.evals_per_iter = double(chunk_size);
  return c;
}

template <class T>
void register_type() {
  add_case(limit_case<T>("divide"), [](benchmark::State& st) {
    const input_set<T>& in = inputs<T>();
    run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) {
      divide_loop(in.NoL.data() + off, in.LoV.data() + off, out, count);
    });
  });
  add_case(limit_case<T>("sqrt"), [](benchmark::State& st) {
    const input_set<T>& in = inputs<T>();
    run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) { sqrt_loop(in.LoV.data() + off, out, count); });
  });
}

}  // namespace

void register_limits() {
  register_type<float>();
  register_type<double>();
}

}  // namespace schlickbrdf::bench
