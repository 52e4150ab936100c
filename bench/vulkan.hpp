#pragma once
// Vulkan section: one compute shader per GLSL model (a specialization constant selects the model,
// so the per-model function is fixed when the pipeline is built, never a switch in the hot loop).
// Inputs are generated in the shader from the invocation index (compute is measured); one variant
// reads them from a buffer. Timing: host time around the fence of one dispatch
// (compute_runner::run's dispatch_ms), with ~10^7 evaluations per dispatch.

#include <cstdint>
#include <string>

#include "registry.hpp"

namespace schlickbrdf::bench {

struct vulkan_status {
  bool available = false;
  std::string reason;       // why not, when !available
  std::string device;       // device name
  std::string driver;       // compute_runner::driver_info()
  bool validation = false;  // VK_LAYER_KHRONOS_validation active (off unless asked for)
  double creation_ms = 0;
  std::uint64_t evals_per_dispatch = 0;
  std::uint32_t invocations = 0;
  std::uint32_t evals_per_invocation = 0;
  std::uint32_t buffer_inputs = 0;
};

// Creates the runner (or says why not) and registers the Vulkan cases.
vulkan_status register_vulkan(const config& cfg);

}  // namespace schlickbrdf::bench
