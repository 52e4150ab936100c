#pragma once
// The errors of the project's Vulkan runner (vk/). No Vulkan header here, so that users of
// vk_compute.hpp need none either.

#include <stdexcept>
#include <string>

namespace schlickbrdf::gpu {

// A failed Vulkan call, a bad argument or a validation-layer error; what() is one line.
class vulkan_error : public std::runtime_error {
 public:
  explicit vulkan_error(const std::string& what, int vk_result = 0) : std::runtime_error(what), result_(vk_result) {}
  // The VkResult that failed, 0 when the error is not a failed Vulkan call.
  int result() const noexcept { return result_; }

 private:
  int result_;
};

// No Vulkan loader or driver, or no device that can do what was asked: the programs exit with
// their "no device" status and the tests skip, instead of failing.
class no_device_error : public vulkan_error {
 public:
  using vulkan_error::vulkan_error;
};

}  // namespace schlickbrdf::gpu
