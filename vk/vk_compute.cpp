// Compute dispatch helper of the Vulkan runner; see vk_compute.hpp.
#include "vk_compute.hpp"

#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#include "vulkan_context.hpp"

namespace schlickbrdf::gpu {
namespace {

constexpr uint32_t kSpirvMagic = 0x07230203u;
// A dispatch that takes longer than this is treated as hung. The slowest parity group (21
// normalizations and energies, 10^6 inputs each) takes 19 s on lavapipe on an idle 2-core machine
// and once ran past 120 s while two other builds shared those cores; 600 s is 30x the idle time and
// still far below ctest's default timeout of 1500 s, which would otherwise be the only guard.
constexpr uint64_t kFenceTimeoutNs = 600ull * 1000 * 1000 * 1000;

using clock_type = std::chrono::steady_clock;

double ms_since(clock_type::time_point t0) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
}

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

// Everything one run() creates, destroyed in reverse order whatever happens.
struct run_objects {
  VkDevice device = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkShaderModule module = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
  std::vector<VkBuffer> buffers;
  std::vector<VkDeviceMemory> memories;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;

  explicit run_objects(VkDevice d, VkCommandPool p) : device(d), pool(p) {}
  run_objects(const run_objects&) = delete;
  run_objects& operator=(const run_objects&) = delete;
  ~run_objects() {
    if (fence) vkDestroyFence(device, fence, nullptr);
    if (cmd) vkFreeCommandBuffers(device, pool, 1, &cmd);
    if (descriptor_pool) vkDestroyDescriptorPool(device, descriptor_pool, nullptr);
    for (VkBuffer b : buffers)
      if (b) vkDestroyBuffer(device, b, nullptr);
    for (VkDeviceMemory m : memories)
      if (m) vkFreeMemory(device, m, nullptr);  // freeing unmaps
    if (pipeline) vkDestroyPipeline(device, pipeline, nullptr);
    if (pipeline_layout) vkDestroyPipelineLayout(device, pipeline_layout, nullptr);
    if (set_layout) vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
    if (module) vkDestroyShaderModule(device, module, nullptr);
  }
};


}  // namespace

bool vulkan_required() {
  return env_or_empty("CI") == "true" || env_or_empty("SCHLICKBRDF_REQUIRE_VULKAN") == "1";
}

uint32_t dispatch_groups(std::size_t items, uint32_t local_size) {
  if (local_size == 0) throw vulkan_error("dispatch_groups: local_size is 0");
  const std::size_t groups = (items + local_size - 1) / local_size;
  if (groups > 65535)
    throw vulkan_error("dispatch_groups: " + std::to_string(items) + " items need " + std::to_string(groups) +
                       " workgroups of " + std::to_string(local_size) + ", more than 65535");
  return static_cast<uint32_t>(groups);
}

struct compute_runner::impl {
  vulkan_context ctx;
  bool lost = false;
  double creation_ms = 0;

  // Host-visible, coherent memory (no flush/invalidate needed); cached preferred for read-back.
  uint32_t memory_type(uint32_t allowed) const {
    const VkPhysicalDeviceMemoryProperties& memory = ctx.memory_properties();
    const VkMemoryPropertyFlags need = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    int fallback = -1;
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
      if (!(allowed & (1u << i))) continue;
      const VkMemoryPropertyFlags f = memory.memoryTypes[i].propertyFlags;
      if ((f & need) != need) continue;
      if (f & VK_MEMORY_PROPERTY_HOST_CACHED_BIT) return i;
      if (fallback < 0) fallback = static_cast<int>(i);
    }
    if (fallback < 0) throw vulkan_error("no host-visible coherent memory type for a storage buffer");
    return static_cast<uint32_t>(fallback);
  }

  // Throws when the layer reported an error since `before`: continuing would be undefined
  // behaviour (a layout that does not match the shader can crash the driver).
  void throw_on_new_errors(std::size_t before, const char* stage) const {
    if (ctx.validation_error_count() <= before) return;
    throw vulkan_error(std::string("validation error during ") + stage + ": " + ctx.validation_error(before));
  }
};

compute_runner::compute_runner(std::unique_ptr<impl> p) : impl_(std::move(p)) {}
compute_runner::~compute_runner() = default;

std::unique_ptr<compute_runner> compute_runner::create(std::string& why_not) {
  const auto t0 = clock_type::now();
  auto p = std::make_unique<impl>();
  try {
    p->ctx.create_instance("schlickbrdf compute runner", {}, false);
    p->ctx.create_device(device_needs{VK_QUEUE_COMPUTE_BIT});
  } catch (const vulkan_error& e) {
    why_not = e.what();
    return nullptr;
  }
  p->creation_ms = ms_since(t0);
  return std::unique_ptr<compute_runner>(new compute_runner(std::move(p)));
}

const std::string& compute_runner::device_name() const { return impl_->ctx.device_name(); }
const std::string& compute_runner::driver_info() const { return impl_->ctx.device_description(); }
bool compute_runner::validation_enabled() const { return impl_->ctx.validation_enabled(); }
double compute_runner::creation_ms() const { return impl_->creation_ms; }
std::vector<std::string> compute_runner::validation_messages() const { return impl_->ctx.validation_messages(); }
std::size_t compute_runner::validation_message_count() const { return impl_->ctx.validation_message_count(); }
void compute_runner::clear_validation_messages() { impl_->ctx.clear_validation_messages(); }

run_timing compute_runner::run(const uint32_t* spirv, std::size_t spirv_words,
                               const std::vector<buffer_binding>& buffers, const void* push_constants,
                               uint32_t push_size, uint32_t groups_x, uint32_t groups_y, uint32_t groups_z) {
  impl& d = *impl_;
  const auto t_start = clock_type::now();
  run_timing timing;
  if (d.lost) throw vulkan_error("run: the device was lost in an earlier run");

  // Arguments first, each with its own message: the validation layer may be off.
  if (!spirv || spirv_words == 0) throw vulkan_error("run: empty SPIR-V");
  if (spirv[0] != kSpirvMagic) throw vulkan_error("run: not SPIR-V (first word is not 0x07230203)");
  const VkPhysicalDeviceLimits& lim = d.ctx.properties().limits;
  const uint32_t groups[3] = {groups_x, groups_y, groups_z};
  for (int i = 0; i < 3; ++i) {
    if (groups[i] == 0 || groups[i] > lim.maxComputeWorkGroupCount[i])
      throw vulkan_error("run: workgroup count " + std::to_string(groups[i]) + " in dimension " + std::to_string(i) +
                         " is outside [1, " + std::to_string(lim.maxComputeWorkGroupCount[i]) + "]");
  }
  if (push_size % 4 != 0 || push_size > lim.maxPushConstantsSize)
    throw vulkan_error("run: push constant size " + std::to_string(push_size) +
                       " must be a multiple of 4 and at most " + std::to_string(lim.maxPushConstantsSize));
  if (push_size > 0 && !push_constants) throw vulkan_error("run: push_size > 0 but push_constants is null");
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const buffer_binding& b = buffers[i];
    const std::string where = "run: binding " + std::to_string(b.binding);
    if (b.size == 0 || !b.upload) throw vulkan_error(where + " has no data");
    if (b.size > lim.maxStorageBufferRange)
      throw vulkan_error(where + " has " + std::to_string(b.size) + " bytes, more than maxStorageBufferRange " +
                         std::to_string(lim.maxStorageBufferRange));
    for (std::size_t j = 0; j < i; ++j)
      if (buffers[j].binding == b.binding) throw vulkan_error(where + " appears twice");
  }

  const std::size_t errors_before = d.ctx.validation_error_count();
  const VkDevice device = d.ctx.device();
  run_objects o(device, d.ctx.command_pool());

  // Pipeline.
  auto t = clock_type::now();
  VkShaderModuleCreateInfo smci{};
  smci.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  smci.codeSize = spirv_words * sizeof(uint32_t);
  smci.pCode = spirv;
  vk_check(vkCreateShaderModule(device, &smci, nullptr, &o.module), "vkCreateShaderModule");

  std::vector<VkDescriptorSetLayoutBinding> layout_bindings;
  for (const buffer_binding& b : buffers) {
    VkDescriptorSetLayoutBinding lb{};
    lb.binding = b.binding;
    lb.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    lb.descriptorCount = 1;
    lb.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    layout_bindings.push_back(lb);
  }
  VkDescriptorSetLayoutCreateInfo dslci{};
  dslci.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  dslci.bindingCount = static_cast<uint32_t>(layout_bindings.size());
  dslci.pBindings = layout_bindings.data();
  vk_check(vkCreateDescriptorSetLayout(device, &dslci, nullptr, &o.set_layout), "vkCreateDescriptorSetLayout");

  VkPushConstantRange range{};
  range.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
  range.offset = 0;
  range.size = push_size;
  VkPipelineLayoutCreateInfo plci{};
  plci.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  plci.setLayoutCount = 1;
  plci.pSetLayouts = &o.set_layout;
  plci.pushConstantRangeCount = push_size > 0 ? 1 : 0;
  plci.pPushConstantRanges = push_size > 0 ? &range : nullptr;
  vk_check(vkCreatePipelineLayout(device, &plci, nullptr, &o.pipeline_layout), "vkCreatePipelineLayout");

  VkComputePipelineCreateInfo cpci{};
  cpci.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  cpci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  cpci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  cpci.stage.module = o.module;
  cpci.stage.pName = "main";
  cpci.layout = o.pipeline_layout;
  vk_check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &cpci, nullptr, &o.pipeline),
        "vkCreateComputePipelines");
  d.throw_on_new_errors(errors_before, "pipeline creation");
  timing.pipeline_ms = ms_since(t);

  // Buffers: one host-visible coherent allocation each, filled through a persistent mapping.
  t = clock_type::now();
  std::vector<void*> mapped(buffers.size(), nullptr);
  o.buffers.assign(buffers.size(), VK_NULL_HANDLE);
  o.memories.assign(buffers.size(), VK_NULL_HANDLE);
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    VkBufferCreateInfo bci{};
    bci.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    bci.size = buffers[i].size;
    bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    vk_check(vkCreateBuffer(device, &bci, nullptr, &o.buffers[i]), "vkCreateBuffer");
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(device, o.buffers[i], &req);
    VkMemoryAllocateInfo mai{};
    mai.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    mai.allocationSize = req.size;
    mai.memoryTypeIndex = d.memory_type(req.memoryTypeBits);
    vk_check(vkAllocateMemory(device, &mai, nullptr, &o.memories[i]), "vkAllocateMemory");
    vk_check(vkBindBufferMemory(device, o.buffers[i], o.memories[i], 0), "vkBindBufferMemory");
    vk_check(vkMapMemory(device, o.memories[i], 0, VK_WHOLE_SIZE, 0, &mapped[i]), "vkMapMemory");
    std::memcpy(mapped[i], buffers[i].upload, buffers[i].size);
  }

  std::vector<VkDescriptorPoolSize> pool_sizes;
  if (!buffers.empty())
    pool_sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, static_cast<uint32_t>(buffers.size())});
  VkDescriptorPoolCreateInfo dpci{};
  dpci.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  dpci.maxSets = 1;
  dpci.poolSizeCount = static_cast<uint32_t>(pool_sizes.size());
  dpci.pPoolSizes = pool_sizes.data();
  vk_check(vkCreateDescriptorPool(device, &dpci, nullptr, &o.descriptor_pool), "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo dsai{};
  dsai.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  dsai.descriptorPool = o.descriptor_pool;
  dsai.descriptorSetCount = 1;
  dsai.pSetLayouts = &o.set_layout;
  VkDescriptorSet set = VK_NULL_HANDLE;  // freed with its pool
  vk_check(vkAllocateDescriptorSets(device, &dsai, &set), "vkAllocateDescriptorSets");
  std::vector<VkDescriptorBufferInfo> infos(buffers.size());
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    infos[i] = {o.buffers[i], 0, VK_WHOLE_SIZE};
    writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[i].dstSet = set;
    writes[i].dstBinding = buffers[i].binding;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  if (!writes.empty()) vkUpdateDescriptorSets(device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
  timing.upload_ms = ms_since(t);

  // Record, submit, wait. Host writes before vkQueueSubmit are visible to the device without a
  // barrier; the shader's writes need one to reach the host.
  t = clock_type::now();
  VkCommandBufferAllocateInfo cbai{};
  cbai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  cbai.commandPool = d.ctx.command_pool();
  cbai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cbai.commandBufferCount = 1;
  vk_check(vkAllocateCommandBuffers(device, &cbai, &o.cmd), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo cbbi{};
  cbbi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  cbbi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk_check(vkBeginCommandBuffer(o.cmd, &cbbi), "vkBeginCommandBuffer");
  vkCmdBindPipeline(o.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, o.pipeline);
  vkCmdBindDescriptorSets(o.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, o.pipeline_layout, 0, 1, &set, 0, nullptr);
  if (push_size > 0)
    vkCmdPushConstants(o.cmd, o.pipeline_layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_size, push_constants);
  vkCmdDispatch(o.cmd, groups_x, groups_y, groups_z);
  VkMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(o.cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                       nullptr, 0, nullptr);
  vk_check(vkEndCommandBuffer(o.cmd), "vkEndCommandBuffer");

  VkFenceCreateInfo fci{};
  fci.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  vk_check(vkCreateFence(device, &fci, nullptr, &o.fence), "vkCreateFence");
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &o.cmd;
  d.throw_on_new_errors(errors_before, "command recording");
  VkResult r = vkQueueSubmit(d.ctx.queue(), 1, &si, o.fence);
  if (r == VK_ERROR_DEVICE_LOST) d.lost = true;
  vk_check(r, "vkQueueSubmit");
  r = vkWaitForFences(device, 1, &o.fence, VK_TRUE, kFenceTimeoutNs);
  if (r == VK_TIMEOUT || r == VK_ERROR_DEVICE_LOST) {
    // The command buffer may still be executing: its objects must not be destroyed under it.
    d.lost = true;
    vkDeviceWaitIdle(device);
  }
  if (r == VK_TIMEOUT) throw vulkan_error("vkWaitForFences: the dispatch did not finish within " +
                                        std::to_string(kFenceTimeoutNs / 1000000000ull) + " s",
                                    static_cast<int>(r));
  vk_check(r, "vkWaitForFences");
  timing.dispatch_ms = ms_since(t);

  t = clock_type::now();
  for (std::size_t i = 0; i < buffers.size(); ++i)
    if (buffers[i].download) std::memcpy(buffers[i].download, mapped[i], buffers[i].size);
  timing.download_ms = ms_since(t);
  d.throw_on_new_errors(errors_before, "the dispatch");
  timing.total_ms = ms_since(t_start);
  return timing;
}

}  // namespace schlickbrdf::gpu
