#pragma once
// The compute dispatch helper of the project's Vulkan runner, for the GLSL-vs-C++ parity tests
// (tests/vulkan) and the bench's Vulkan section: one vulkan_context (vulkan_context.hpp: instance
// with the validation layer, device, compute queue); run() uploads host buffers, dispatches a
// SPIR-V compute shader once and downloads the buffers again. Behind a pimpl, so users include no
// Vulkan headers. Not thread-safe: use one runner per thread.
//
//   std::string why;
//   auto runner = schlickbrdf::gpu::compute_runner::create(why);  // nullptr + why if no device
//   std::vector<float> in(n), out(n);
//   uint32_t count = n;
//   runner->run(my_comp_spv, {{0, in}, {1, out}}, &count, sizeof count,
//               schlickbrdf::gpu::dispatch_groups(n, 64));
//
// Environment: SCHLICKBRDF_VK_DEVICE and SCHLICKBRDF_VK_VALIDATION as for vulkan_context, and
//   CI=true or SCHLICKBRDF_REQUIRE_VULKAN=1   vulkan_required(): tests fail instead of skipping.
// The loader itself is left alone: choose the driver with VK_DRIVER_FILES / VK_ICD_FILENAMES.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "vulkan_error.hpp"

namespace schlickbrdf::gpu {

// One storage buffer of descriptor set 0. The bytes are copied into a device buffer before the
// dispatch and, unless the span is const, copied back afterwards (same size).
struct buffer_binding {
  uint32_t binding = 0;
  const void* upload = nullptr;  // bytes copied to the device buffer before the dispatch
  void* download = nullptr;      // where the bytes are copied back; nullptr: input only
  std::size_t size = 0;          // bytes; must be > 0

  buffer_binding(uint32_t binding_index, void* data, std::size_t bytes)
      : binding(binding_index), upload(data), download(data), size(bytes) {}
  buffer_binding(uint32_t binding_index, const void* data, std::size_t bytes)
      : binding(binding_index), upload(data), download(nullptr), size(bytes) {}

  // Typed vectors (std::vector<uint8_t> included): a non-const vector is read back, a const one
  // is input only. The vector must not be resized while the binding is in use.
  template <class T>
  buffer_binding(uint32_t binding_index, std::vector<T>& v)
      : buffer_binding(binding_index, static_cast<void*>(v.data()), v.size() * sizeof(T)) {
    static_assert(std::is_trivially_copyable<T>::value, "buffer_binding: T must be trivially copyable");
  }
  template <class T>
  buffer_binding(uint32_t binding_index, const std::vector<T>& v)
      : buffer_binding(binding_index, static_cast<const void*>(v.data()), v.size() * sizeof(T)) {
    static_assert(std::is_trivially_copyable<T>::value, "buffer_binding: T must be trivially copyable");
  }
};

// Host wall-clock time of the phases of one run(), in milliseconds.
struct run_timing {
  double pipeline_ms = 0;  // shader module, layouts and pipeline creation (lavapipe JITs here)
  double upload_ms = 0;    // buffer creation and host -> device copies
  double dispatch_ms = 0;  // command recording, submit and wait for the fence
  double download_ms = 0;  // device -> host copies
  double total_ms = 0;     // all of run() up to the return (destroying its objects follows)
};

// True when CI == "true" or SCHLICKBRDF_REQUIRE_VULKAN == "1": a missing device is a failure.
bool vulkan_required();

// Workgroups needed to cover items invocations with local_size per group (rounded up).
// Throws vulkan_error when that exceeds 65535, the per-dimension count every device supports.
uint32_t dispatch_groups(std::size_t items, uint32_t local_size);

class compute_runner {
 public:
  // Creates instance (Vulkan 1.1), debug messenger, device and compute queue. Returns nullptr and
  // sets why_not (one line) when there is no usable device; never throws for a missing driver.
  // Every failure of the runner is a vulkan_error (vulkan_error.hpp).
  static std::unique_ptr<compute_runner> create(std::string& why_not);

  ~compute_runner();
  compute_runner(const compute_runner&) = delete;
  compute_runner& operator=(const compute_runner&) = delete;

  const std::string& device_name() const;
  // One line: device name and type, device API version, driver name/info and version, and the
  // instance's validation state.
  const std::string& driver_info() const;
  // True when VK_LAYER_KHRONOS_validation and the debug messenger are both active.
  bool validation_enabled() const;
  // Every warning and error the layer or loader reported since creation (or the last clear),
  // formatted "error|warning [general|validation|performance] <id>: <message>".
  std::vector<std::string> validation_messages() const;
  std::size_t validation_message_count() const;
  void clear_validation_messages();
  // Wall-clock milliseconds create() took for instance + device creation.
  double creation_ms() const;

  // Dispatches spirv's "main" once with groups_x * groups_y * groups_z workgroups. buffers become
  // storage buffers of descriptor set 0 at their binding indices (unique); push_constants are
  // push_size bytes (a multiple of 4, may be 0) at offset 0. Blocks until the results are back in
  // the host spans. Throws vulkan_error on any failed call, bad argument, timeout, or a
  // validation error reported during the call (its message is the error's what()).
  run_timing run(const uint32_t* spirv, std::size_t spirv_words, const std::vector<buffer_binding>& buffers,
                 const void* push_constants, uint32_t push_size, uint32_t groups_x, uint32_t groups_y = 1,
                 uint32_t groups_z = 1);

  // Same, for the arrays sbrdf_add_spirv_header() generates: run(foo_comp_spv, {...}, ...).
  template <std::size_t N>
  run_timing run(const uint32_t (&spirv)[N], const std::vector<buffer_binding>& buffers, const void* push_constants,
                 uint32_t push_size, uint32_t groups_x, uint32_t groups_y = 1, uint32_t groups_z = 1) {
    return run(spirv, N, buffers, push_constants, push_size, groups_x, groups_y, groups_z);
  }

 private:
  struct impl;
  explicit compute_runner(std::unique_ptr<impl> p);
  std::unique_ptr<impl> impl_;
};

}  // namespace schlickbrdf::gpu
