#pragma once
// The Vulkan setup shared by examples/render_spheres and examples/viewer: the project's Vulkan
// context (vk/vulkan_context.hpp: instance with VK_LAYER_KHRONOS_validation and a debug messenger
// when installed, device, queue, command pool) asked for a queue that does graphics (and presents
// to a given surface, for the viewer), with every validation message also printed on stderr, plus
// the buffer, image, shader and one-shot command helpers of the renderer. Failures throw
// sbrdf_example::vk_error; no driver or no fitting device throws no_device_error.
//
// Environment (as for the parity tests and the bench, vk/vulkan_context.hpp):
//   SCHLICKBRDF_VK_DEVICE      use the first device whose name contains this (any case)
//   SCHLICKBRDF_VK_VALIDATION  "0" leaves the validation layer off; otherwise it is enabled
//                              whenever installed and every warning/error it reports is counted
// Choose the driver with VK_DRIVER_FILES / VK_ICD_FILENAMES (the ctests pin lavapipe).

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "exit_codes.hpp"
#include "vulkan_context.hpp"

namespace sbrdf_example {

// A failed Vulkan call or an unusable device; what() is one line.
using vk_error = schlickbrdf::gpu::vulkan_error;
// No Vulkan driver or no device that can do what was asked: the programs exit with
// exit_no_device and this message instead of a crash.
using no_device_error = schlickbrdf::gpu::no_device_error;
using schlickbrdf::gpu::vk_check;
using schlickbrdf::gpu::vk_result_name;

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

class vk_context : public schlickbrdf::gpu::vulkan_context {
 public:
  // Phase 1: instance (Vulkan 1.1) with the given extra extensions (the viewer passes GLFW's).
  // Throws no_device_error when there is no Vulkan loader/driver at all.
  void create_instance(const char* app_name, const std::vector<const char*>& extensions) {
    vulkan_context::create_instance(app_name, extensions, /*print_messages=*/true);
  }
  // Phase 2: picks a device with a queue family that does graphics and, when surface is not
  // null, presents to it; creates the device (with VK_KHR_swapchain when surface is not null),
  // the queue and a command pool. Throws no_device_error when nothing fits.
  void create_device(VkSurfaceKHR surface) { vulkan_context::create_device({VK_QUEUE_GRAPHICS_BIT, surface}); }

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
};

}  // namespace sbrdf_example
