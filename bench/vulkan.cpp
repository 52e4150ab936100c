#include "vulkan.hpp"

namespace schlickbrdf::bench {

#ifndef SBRDF_BENCH_VULKAN

vulkan_status register_vulkan(const config& cfg) {
  vulkan_status s;
  s.reason = cfg.vulkan ? "built without Vulkan (no Vulkan SDK or glslangValidator at configure time)" : "--no-vulkan";
  return s;
}

#else

}  // namespace schlickbrdf::bench

#include <cmath>
#include <cstdlib>
#include <exception>
#include <memory>
#include <stdexcept>
#include <vector>

#include "bench_buffer_comp_spv.h"
#include "bench_direct_comp_spv.h"
#include "bench_generated_comp_spv.h"
#include "bench_models.hpp"
#include "inputs.hpp"
#include "vk_compute.hpp"

namespace schlickbrdf::bench {
namespace {

// GLSL twin: SBRDF_BENCH_INPUTS_ONLY in bench/shaders/bench_common.glsl (SBRDF_BENCH_GGX there is
// SBRDF_MODEL_COUNT, which is ggx_id here).
constexpr int inputs_only_id = 100;
constexpr std::uint32_t model_spec_id = 0;  // layout(constant_id = 0) SBRDF_BENCH_MODEL

// Work per dispatch. Full: 2^18 invocations x 64 = 16.8e6 evaluations (about 0.1 s on lavapipe
// with 2 threads, long against the ~0.1 ms of submit and fence). Quick: 2^16 x 16 = 1e6.
constexpr std::uint32_t full_invocations = 1u << 18;
constexpr std::uint32_t full_evals = 64;
constexpr std::uint32_t quick_invocations = 1u << 16;
constexpr std::uint32_t quick_evals = 16;
// Buffer variant: 2^20 input vec4s (16 MiB, larger than the last-level cache share of a small
// GPU and of this CPU's L2), filled by tiling the CPU input pool.
constexpr std::uint32_t buffer_inputs = 1u << 20;
// Rotation of L per evaluation in the generated variant: a half turn over 64 evaluations.
constexpr double rotation_step = 3.14159265358979323846 / 64;

struct push_constants {
  float n;
  float coef;
  std::uint32_t evals;
  std::uint32_t invocations;
  std::uint32_t input_mask;
  float cos_step;
  float sin_step;
  std::uint32_t pad;
};

std::unique_ptr<gpu::compute_runner>& runner() {
  static std::unique_ptr<gpu::compute_runner> r;
  return r;
}

// Writes value into the default of the OpSpecConstant decorated SpecId spec_id. The runner takes
// no VkSpecializationInfo; the driver sees the same thing either way: a constant fixed when the
// pipeline is created, before its code is generated.
std::vector<std::uint32_t> specialize(const std::uint32_t* words, std::size_t count, std::uint32_t spec_id,
                                      std::int32_t value) {
  constexpr std::uint32_t op_decorate = 71, decoration_spec_id = 1, op_spec_constant = 50;
  std::vector<std::uint32_t> w(words, words + count);
  std::uint32_t target = 0;
  for (std::size_t i = 5; i < w.size();) {
    const std::uint32_t op = w[i] & 0xffffu, len = w[i] >> 16;
    if (len == 0 || i + len > w.size()) break;
    if (op == op_decorate && len == 4 && w[i + 2] == decoration_spec_id && w[i + 3] == spec_id) target = w[i + 1];
    if (op == op_spec_constant && len == 4 && target != 0 && w[i + 2] == target) {
      w[i + 3] = static_cast<std::uint32_t>(value);
      return w;
    }
    i += len;
  }
  throw std::runtime_error("bench shader has no 32-bit OpSpecConstant with SpecId " + std::to_string(spec_id));
}

struct shader_case {
  std::vector<std::uint32_t> spirv;
  bool buffer = false;
  push_constants pc{};
};

}  // namespace

vulkan_status register_vulkan(const config& cfg) {
  vulkan_status s;
  if (!cfg.vulkan) {
    s.reason = "--no-vulkan";
    return s;
  }
  // The bench measures throughput: no validation layer unless the user asks for it.
  setenv("SCHLICKBRDF_VK_VALIDATION", "0", 0);
  if (!cfg.vk_device.empty()) setenv("SCHLICKBRDF_VK_DEVICE", cfg.vk_device.c_str(), 1);
  std::string why;
  try {
    runner() = gpu::compute_runner::create(why);
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (!runner()) {
    s.reason = why.empty() ? "no Vulkan device" : why;
    return s;
  }
  gpu::compute_runner& r = *runner();
  s.available = true;
  s.device = r.device_name();
  s.driver = r.driver_info();
  s.validation = r.validation_enabled();
  s.creation_ms = r.creation_ms();
  s.invocations = cfg.quick ? quick_invocations : full_invocations;
  s.evals_per_invocation = cfg.quick ? quick_evals : full_evals;
  s.evals_per_dispatch = std::uint64_t(s.invocations) * s.evals_per_invocation;
  s.buffer_inputs = buffer_inputs;

  // Inputs of the buffer variant: the CPU pool's float cosines, tiled.
  auto inputs_vec4 = std::make_shared<std::vector<float>>(std::size_t(buffer_inputs) * 4);
  {
    const input_set<float>& in = inputs<float>();
    for (std::size_t i = 0; i < buffer_inputs; ++i) {
      const std::size_t k = i % pool_size;
      (*inputs_vec4)[4 * i + 0] = in.NoL[k];
      (*inputs_vec4)[4 * i + 1] = in.NoV[k];
      (*inputs_vec4)[4 * i + 2] = in.LoV[k];
      (*inputs_vec4)[4 * i + 3] = 0;
    }
  }

  auto add = [&](const char* variant, int id, const std::string& name, const std::uint32_t* spv, std::size_t words,
                 bool buffer) {
    auto sc = std::make_shared<shader_case>();
    sc->spirv = id == -1 ? std::vector<std::uint32_t>(spv, spv + words) : specialize(spv, words, model_spec_id, id);
    sc->buffer = buffer;
    material<float> m{1, 1};
    if (id == ggx_id) m = bench_model<ggx_id>::make_material(static_cast<float>(cfg.n));
    if (id >= 0 && id < model_count)
      visit_model(static_cast<model>(id), [&](auto tag) {
        m = bench_model<static_cast<int>(decltype(tag)::value)>::make_material(static_cast<float>(cfg.n));
      });
    if (id == -1) m = bench_model<0>::make_material(static_cast<float>(cfg.n));  // the direct call: modified_schlick
    sc->pc = {m.shape,
              m.coef,
              s.evals_per_invocation,
              s.invocations,
              buffer_inputs - 1,
              static_cast<float>(std::cos(rotation_step)),
              static_cast<float>(std::sin(rotation_step)),
              0};
    case_info c;
    c.section = "vulkan";
    c.column = variant;
    c.type = "float";
    c.model = name;
    c.evals_per_iter = static_cast<double>(s.evals_per_dispatch);
    c.clock = clock_kind::manual;
    const std::uint32_t groups = s.invocations / SBRDF_LOCAL_SIZE;
    const std::uint32_t invocations = s.invocations;
    auto* b = add_case(c, [sc, inputs_vec4, groups, invocations](benchmark::State& st) {
      std::vector<float> out(invocations);
      std::vector<gpu::buffer_binding> bindings{{0, out}};
      if (sc->buffer) bindings.emplace_back(1, static_cast<const std::vector<float>&>(*inputs_vec4));
      try {
        for (auto _ : st) {
          gpu::run_timing t = runner()->run(sc->spirv.data(), sc->spirv.size(), bindings, &sc->pc,
                                            sizeof(push_constants), groups);
          st.SetIterationTime(t.dispatch_ms / 1e3);
          st.counters["pipeline_ms"] = t.pipeline_ms;
        }
      } catch (const std::exception& e) {
        st.SkipWithError(e.what());
        return;
      }
      // The sums must be finite: a NaN would mean the shader did not compute what it should.
      double sum = 0;
      for (float v : out) sum += v;
      if (!std::isfinite(sum)) st.SkipWithError("non-finite result");
      st.counters["mean_sum"] = sum / invocations;
    });
    // One warm-up dispatch (first use of the pipeline cache and of the buffers), then the
    // measured ones: fastest of `repetitions`.
    b->UseManualTime()->Iterations(1)->Repetitions(cfg.repetitions + 1);
  };

  for (const char* variant : {"generated", "buffer"}) {
    const bool buffer = std::string(variant) == "buffer";
    const std::uint32_t* spv = buffer ? bench_buffer_comp_spv : bench_generated_comp_spv;
    const std::size_t words = buffer ? bench_buffer_comp_spv_words : bench_generated_comp_spv_words;
    add(variant, inputs_only_id, "inputs_only", spv, words, buffer);
    for (int id = 0; id < bench_model_count; ++id) add(variant, id, bench_model_name(id), spv, words, buffer);
  }
  add("direct", -1, "modified_schlick", bench_direct_comp_spv, bench_direct_comp_spv_words, false);
  return s;
}

#endif  // SBRDF_BENCH_VULKAN

}  // namespace schlickbrdf::bench
