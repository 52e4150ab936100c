#pragma once
// Minimal Vulkan setup shared by examples/render_spheres and examples/viewer: one instance (with
// VK_LAYER_KHRONOS_validation and a debug messenger when installed), one device with one queue
// that does graphics (and presents to a given surface, for the viewer), a command pool, and
// buffer/image helpers. Plain Vulkan C API; failures throw sbrdf_example::vk_error.
//
// Environment (the same names as the parity tests, tests/vulkan/vk_compute.hpp):
//   SCHLICKBRDF_VK_DEVICE      use the first device whose name contains this (any case)
//   SCHLICKBRDF_VK_VALIDATION  "0" leaves the validation layer off; otherwise it is enabled
//                              whenever installed and every warning/error it reports is counted
// Choose the driver with VK_DRIVER_FILES / VK_ICD_FILENAMES (the ctests pin lavapipe).

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "exit_codes.hpp"

namespace sbrdf_example {

// A failed Vulkan call or an unusable device; what() is one line.
class vk_error : public std::runtime_error {
 public:
  explicit vk_error(const std::string& what, VkResult result = VK_SUCCESS)
      : std::runtime_error(what), result_(result) {}
  VkResult result() const noexcept { return result_; }

 private:
  VkResult result_;
};

// No Vulkan driver or no device that can do what was asked: the programs exit with
// exit_no_device and this message instead of a crash.
class no_device_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void vk_check(VkResult r, const char* call);
const char* vk_result_name(VkResult r);

// A buffer and its own memory allocation (examples allocate per object; a renderer would not).
struct vk_buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // persistently mapped when host visible
};

struct vk_image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

class vk_context {
 public:
  vk_context();
  ~vk_context();
  vk_context(const vk_context&) = delete;
  vk_context& operator=(const vk_context&) = delete;

  // Phase 1: instance (Vulkan 1.1) with the given extra extensions (the viewer passes GLFW's).
  // Throws no_device_error when there is no Vulkan loader/driver at all.
  void create_instance(const char* app_name, const std::vector<const char*>& extensions);
  // Phase 2: picks a device with a queue family that does graphics and, when surface is not
  // null, presents to it; creates the device (with VK_KHR_swapchain when surface is not null),
  // the queue and a command pool. Throws no_device_error when nothing fits.
  void create_device(VkSurfaceKHR surface);

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return family_; }
  VkCommandPool command_pool() const { return pool_; }
  // "llvmpipe (LLVM 15.0.6, 256 bits) (CPU, Vulkan 1.3.230, driver llvmpipe)".
  const std::string& device_description() const { return description_; }
  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }
  // Warnings and errors the validation layer or loader reported so far (each is also printed on
  // stderr as it arrives).
  std::size_t validation_message_count() const;

  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted) const;
  // Host-visible and coherent buffers are mapped; device-local ones are not.
  vk_buffer make_buffer(VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible) const;
  void destroy(vk_buffer& b) const;
  // A 2-D, single-mip, optimal-tiling image with a colour view.
  vk_image make_image(uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage) const;
  void destroy(vk_image& i) const;

  VkShaderModule make_shader(const uint32_t* words, std::size_t count) const;
  template <std::size_t N>
  VkShaderModule make_shader(const uint32_t (&words)[N]) const {
    return make_shader(words, N);
  }

  VkCommandBuffer begin_commands() const;
  // Ends, submits and waits (with a fence) for a command buffer from begin_commands, then frees it.
  void submit_and_wait(VkCommandBuffer cmd) const;

 private:
  struct message_sink;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  std::string description_;
  std::unique_ptr<message_sink> sink_;
};

}  // namespace sbrdf_example
