// See vk_context.hpp.
#include "vk_context.hpp"

namespace sbrdf_example {
namespace {

// A submission that takes longer is treated as hung (a frame takes milliseconds on lavapipe).
constexpr uint64_t kFenceTimeoutNs = 60ull * 1000 * 1000 * 1000;

}  // namespace

uint32_t vk_context::memory_type(uint32_t type_bits, VkMemoryPropertyFlags wanted) const {
  const VkPhysicalDeviceMemoryProperties& mem = memory_properties();
  for (uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  throw vk_error("no Vulkan memory type with the wanted properties");
}

vk_buffer vk_context::make_buffer(VkDeviceSize size, VkBufferUsageFlags usage, bool host_visible) const {
  vk_buffer b;
  b.size = size;
  VkBufferCreateInfo ci{};
  ci.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  ci.size = size;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  vk_check(vkCreateBuffer(device(), &ci, nullptr, &b.buffer), "vkCreateBuffer");
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device(), b.buffer, &req);
  VkMemoryAllocateInfo ai{};
  ai.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = memory_type(req.memoryTypeBits, host_visible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                          VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                                                    : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkResult r = vkAllocateMemory(device(), &ai, nullptr, &b.memory);
  if (r != VK_SUCCESS) {
    destroy(b);
    vk_check(r, "vkAllocateMemory");
  }
  vk_check(vkBindBufferMemory(device(), b.buffer, b.memory, 0), "vkBindBufferMemory");
  if (host_visible) vk_check(vkMapMemory(device(), b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
  return b;
}

void vk_context::destroy(vk_buffer& b) const {
  if (b.buffer) vkDestroyBuffer(device(), b.buffer, nullptr);
  if (b.memory) vkFreeMemory(device(), b.memory, nullptr);  // freeing unmaps
  b = vk_buffer{};
}

vk_image vk_context::make_image(uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage) const {
  vk_image img;
  VkImageCreateInfo ci{};
  ci.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = format;
  ci.extent = {width, height, 1};
  ci.mipLevels = 1;
  ci.arrayLayers = 1;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  vk_check(vkCreateImage(device(), &ci, nullptr, &img.image), "vkCreateImage");
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device(), img.image, &req);
  VkMemoryAllocateInfo ai{};
  ai.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  vk_check(vkAllocateMemory(device(), &ai, nullptr, &img.memory), "vkAllocateMemory");
  vk_check(vkBindImageMemory(device(), img.image, img.memory, 0), "vkBindImageMemory");
  VkImageViewCreateInfo vci{};
  vci.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  vci.image = img.image;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = format;
  vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vk_check(vkCreateImageView(device(), &vci, nullptr, &img.view), "vkCreateImageView");
  return img;
}

void vk_context::destroy(vk_image& i) const {
  if (i.view) vkDestroyImageView(device(), i.view, nullptr);
  if (i.image) vkDestroyImage(device(), i.image, nullptr);
  if (i.memory) vkFreeMemory(device(), i.memory, nullptr);
  i = vk_image{};
}

VkShaderModule vk_context::make_shader(const uint32_t* words, std::size_t count) const {
  VkShaderModuleCreateInfo ci{};
  ci.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  ci.codeSize = count * sizeof(uint32_t);
  ci.pCode = words;
  VkShaderModule m = VK_NULL_HANDLE;
  vk_check(vkCreateShaderModule(device(), &ci, nullptr, &m), "vkCreateShaderModule");
  return m;
}

VkCommandBuffer vk_context::begin_commands() const {
  VkCommandBufferAllocateInfo ai{};
  ai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  ai.commandPool = command_pool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  vk_check(vkAllocateCommandBuffers(device(), &ai, &cmd), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk_check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
  return cmd;
}

void vk_context::submit_and_wait(VkCommandBuffer cmd) const {
  vk_check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
  VkFenceCreateInfo fci{};
  fci.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  VkFence fence = VK_NULL_HANDLE;
  vk_check(vkCreateFence(device(), &fci, nullptr, &fence), "vkCreateFence");
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VkResult r = vkQueueSubmit(queue(), 1, &si, fence);
  if (r == VK_SUCCESS) r = vkWaitForFences(device(), 1, &fence, VK_TRUE, kFenceTimeoutNs);
  vkDestroyFence(device(), fence, nullptr);
  vkFreeCommandBuffers(device(), command_pool(), 1, &cmd);
  vk_check(r, "vkQueueSubmit/vkWaitForFences");
}

}  // namespace sbrdf_example
