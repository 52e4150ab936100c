#pragma once
// The one Vulkan bootstrap of the project: an instance (Vulkan 1.1, with VK_LAYER_KHRONOS_validation
// and a debug messenger when installed), one device with one queue, and a command pool. The compute
// runner (vk_compute.hpp: parity tests, bench) and the examples' renderer
// (examples/common_vk/vk_context.hpp) build on it. Plain Vulkan C API; failures throw
// vulkan_error, and no_device_error when there is no driver or no device that fits.
//
//   schlickbrdf::gpu::vulkan_context ctx;
//   ctx.create_instance("my_program", {}, false);
//   ctx.create_device({VK_QUEUE_COMPUTE_BIT});
//
// Environment:
//   SCHLICKBRDF_VK_DEVICE      use the first fitting device whose name contains this (any case);
//                              unset or empty: the first fitting device the loader lists.
//   SCHLICKBRDF_VK_VALIDATION  "0" leaves the validation layer off; otherwise it is enabled
//                              whenever installed, and every warning and error it reports is kept.
// The loader itself is left alone: choose the driver with VK_DRIVER_FILES / VK_ICD_FILENAMES.

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vulkan_error.hpp"

namespace schlickbrdf::gpu {

// "VK_ERROR_DEVICE_LOST", ...; "VkResult" for values without a name here.
const char* vk_result_name(VkResult r);
// Throws vulkan_error "<call> failed: <name> (<value>)" unless r is VK_SUCCESS.
void vk_check(VkResult r, const char* call);

// Which device to use, given the device names in loader order and the wanted substring.
// index is -1 when nothing fits; reason says what was chosen or why nothing was.
struct vk_device_choice {
  int index = -1;
  std::string reason;
};
// Empty wanted: the first device. Otherwise the first whose name contains wanted, compared
// without regard to ASCII case.
vk_device_choice choose_vk_device(const std::vector<std::string>& device_names, const std::string& wanted);

// What create_device looks for: a queue family with all of queue_flags and, when present_to is
// not null, one that presents to that surface (the device then gets VK_KHR_swapchain).
struct device_needs {
  VkQueueFlags queue_flags = VK_QUEUE_COMPUTE_BIT;
  VkSurfaceKHR present_to = VK_NULL_HANDLE;
};

class vulkan_context {
 public:
  vulkan_context();
  ~vulkan_context();
  vulkan_context(const vulkan_context&) = delete;
  vulkan_context& operator=(const vulkan_context&) = delete;

  // Phase 1: the instance, with the extra extensions given (a window system's), the validation
  // layer and its messenger. print_messages: also write each message on stderr as it arrives.
  // Throws no_device_error when there is no Vulkan 1.1 loader or no driver.
  void create_instance(const char* app_name, const std::vector<const char*>& extensions, bool print_messages);
  // Phase 2, between them a program may create its surface: picks the device (Vulkan 1.1, the
  // queue asked for, SCHLICKBRDF_VK_DEVICE), creates it with the shader features the device has
  // of shaderFloat64, shaderInt64 and shaderInt16, its queue and a command pool whose buffers can
  // be reset. Throws no_device_error when no device fits.
  void create_device(const device_needs& needs);

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return family_; }
  VkCommandPool command_pool() const { return pool_; }
  const VkPhysicalDeviceProperties& properties() const { return props_; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }
  const std::string& device_name() const { return name_; }
  // One line: device name and type, device API version, driver name/info and version, and the
  // validation state, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) (CPU, Vulkan 1.3.230, driver
  // llvmpipe: Mesa 22.3.6 (LLVM 15.0.6), driverVersion 0x5803006, validation on)".
  const std::string& device_description() const { return description_; }
  // True when VK_LAYER_KHRONOS_validation and the debug messenger are both active.
  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }

  // Every warning and error the layer or loader reported since the instance was created (or the
  // last clear), formatted "error|warning [general|validation|performance] <id>: <message>".
  std::vector<std::string> validation_messages() const;
  std::size_t validation_message_count() const;
  void clear_validation_messages();
  // The error-severity messages among them, counted from the start (clear does not reset them),
  // so a caller can tell whether an error arrived during a given call.
  std::size_t validation_error_count() const;
  std::string validation_error(std::size_t index) const;

 private:
  struct message_store;
  std::unique_ptr<message_store> messages_;  // on the heap: the messenger holds its address
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties props_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  std::string name_;
  std::string description_;
};

}  // namespace schlickbrdf::gpu
