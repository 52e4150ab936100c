// Cost of the energy-correct materials (compensation.hpp): the fitted directional albedo E(mu)
// (albedo_fit.hpp) per call, and the whole compensated BRDF (form + Kulla-Conty lobe, two E per
// call) on the shared cosine inputs, for every library model in both forms at the bench's n, in
// float and double. The report sets them beside the model's plain brdf_scalar.
#include <string>

#include <schlickbrdf/compensation.hpp>

#include "bench_models.hpp"
#include "cpu_cases.hpp"
#include "cpu_kernels.hpp"
#include "inputs.hpp"
#include "registry.hpp"

namespace schlickbrdf::bench {
namespace {

template <class T>
case_info compensation_case(const char* column, model m, energy_form form) {
  case_info c;
  c.section = "compensation";
  c.column = column;
  c.type = type_name<T>();
  c.model = info(m).name;
  c.param = energy_form_name(form);
  c.evals_per_iter = double(chunk_size);
  return c;
}

// E(N.L) of the conserving base, one per input.
template <class T>
void register_fit(model m, energy_form form) {
  add_case(compensation_case<T>("fitted_albedo", m, form), [m, form](benchmark::State& st) {
    const input_set<T>& in = inputs<T>();
    const albedo_fit<T> fit = make_albedo_fit(m, form, opaque(static_cast<T>(current_config().n)));
    run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) {
      for (std::size_t i = 0; i < count; ++i) out[i] = fitted_albedo(fit, in.NoL[off + i]);
    });
  });
}

// brdf(material, N.L, N.V, L.V) of the compensated conserving material.
template <class T>
void register_compensated(model m, energy_form form) {
  add_case(compensation_case<T>("compensated_brdf", m, form), [m, form](benchmark::State& st) {
    const input_set<T>& in = inputs<T>();
    const energy_material<T> mat =
        make_energy_material(m, opaque(static_cast<T>(current_config().n)), energy_options{form, true, true});
    run_chunks<T>(st, [&](std::size_t off, std::size_t count, T* out) {
      for (std::size_t i = 0; i < count; ++i) out[i] = brdf(mat, in.NoL[off + i], in.NoV[off + i], in.LoV[off + i]);
    });
  });
}

template <class T>
void register_type() {
  for (const model_info& mi : model_table)
    for (int f = 0; f < energy_form_count; ++f) {
      register_fit<T>(mi.id, static_cast<energy_form>(f));
      register_compensated<T>(mi.id, static_cast<energy_form>(f));
    }
}

}  // namespace

void register_compensation() {
  register_type<float>();
  register_type<double>();
}

}  // namespace schlickbrdf::bench
