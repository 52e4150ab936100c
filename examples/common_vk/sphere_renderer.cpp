// See sphere_renderer.hpp.
#include "sphere_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "spheres_frag_spv.h"
#include "spheres_vert_spv.h"
#include "text.hpp"
#include "text_frag_spv.h"
#include "text_vert_spv.h"

namespace sbrdf_example {
namespace {

struct text_vertex {
  float x, y;
  std::uint8_t rgba[4];
};

std::uint8_t srgb8_to_linear8(std::uint8_t v) {
  const double c = v / 255.0;
  const double l = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  return to_unorm8(l);
}

VkPipeline make_pipeline(const vk_context& ctx, VkRenderPass pass, VkPipelineLayout layout, VkShaderModule vert,
                         VkShaderModule frag, const VkSpecializationInfo* frag_spec,
                         const VkPipelineVertexInputStateCreateInfo& vertex_input) {
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vert;
  stages[0].pName = "main";
  stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = frag;
  stages[1].pName = "main";
  stages[1].pSpecializationInfo = frag_spec;

  VkPipelineInputAssemblyStateCreateInfo ia{};
  ia.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{};
  vp.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{};
  rs.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{};
  ms.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask =
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo cb{};
  cb.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  cb.attachmentCount = 1;
  cb.pAttachments = &blend;
  const VkDynamicState dyn[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo ds{};
  ds.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
  ds.dynamicStateCount = 2;
  ds.pDynamicStates = dyn;

  VkGraphicsPipelineCreateInfo ci{};
  ci.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  ci.stageCount = 2;
  ci.pStages = stages;
  ci.pVertexInputState = &vertex_input;
  ci.pInputAssemblyState = &ia;
  ci.pViewportState = &vp;
  ci.pRasterizationState = &rs;
  ci.pMultisampleState = &ms;
  ci.pColorBlendState = &cb;
  ci.pDynamicState = &ds;
  ci.layout = layout;
  ci.renderPass = pass;
  VkPipeline p = VK_NULL_HANDLE;
  vk_check(vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &p), "vkCreateGraphicsPipelines");
  return p;
}

}  // namespace

sphere_renderer::sphere_renderer(const vk_context& ctx, VkFormat format, VkImageLayout final_layout, bool encode_srgb)
    : ctx_(ctx), encode_srgb_(encode_srgb) {
  VkDevice dev = ctx.device();

  VkAttachmentDescription color{};
  color.format = format;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  color.finalLayout = final_layout;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &ref;
  // In: wait for whoever used the image before (the presentation engine's acquire semaphore is
  // waited at this stage). Out: the writes are visible to a following copy (read-back, screenshot).
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[0].srcAccessMask = 0;  // write-after-read: an execution dependency is enough
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rp{};
  rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  rp.attachmentCount = 1;
  rp.pAttachments = &color;
  rp.subpassCount = 1;
  rp.pSubpasses = &sub;
  rp.dependencyCount = 2;
  rp.pDependencies = deps;
  vk_check(vkCreateRenderPass(dev, &rp, nullptr, &render_pass_), "vkCreateRenderPass");

  // Binding 0: the cells (vertex stage); binding 1: the compensated cells' materials (fragment).
  VkDescriptorSetLayoutBinding bindings[2] = {};
  for (uint32_t b = 0; b < 2; ++b) {
    bindings[b].binding = b;
    bindings[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    bindings[b].descriptorCount = 1;
    bindings[b].stageFlags = b == 0 ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
  }
  VkDescriptorSetLayoutCreateInfo sl{};
  sl.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  sl.bindingCount = 2;
  sl.pBindings = bindings;
  vk_check(vkCreateDescriptorSetLayout(dev, &sl, nullptr, &set_layout_), "vkCreateDescriptorSetLayout");
  VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu_scene)};
  VkPipelineLayoutCreateInfo pl{};
  pl.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  pl.setLayoutCount = 1;
  pl.pSetLayouts = &set_layout_;
  pl.pushConstantRangeCount = 1;
  pl.pPushConstantRanges = &range;
  vk_check(vkCreatePipelineLayout(dev, &pl, nullptr, &layout_), "vkCreatePipelineLayout");

  VkShaderModule sv = ctx.make_shader(spheres_vert_spv);
  VkShaderModule sf = ctx.make_shader(spheres_frag_spv);
  VkShaderModule tv = ctx.make_shader(text_vert_spv);
  VkShaderModule tf = ctx.make_shader(text_frag_spv);
  const VkBool32 encode = encode_srgb ? VK_TRUE : VK_FALSE;
  VkSpecializationMapEntry entry{0, 0, sizeof(VkBool32)};
  VkSpecializationInfo spec{1, &entry, sizeof encode, &encode};
  VkPipelineVertexInputStateCreateInfo no_input{};
  no_input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  VkVertexInputBindingDescription tb{0, sizeof(text_vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription ta[2] = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0},
                                             {1, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(text_vertex, rgba)}};
  VkPipelineVertexInputStateCreateInfo text_input{};
  text_input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  text_input.vertexBindingDescriptionCount = 1;
  text_input.pVertexBindingDescriptions = &tb;
  text_input.vertexAttributeDescriptionCount = 2;
  text_input.pVertexAttributeDescriptions = ta;
  try {
    sphere_pipeline_ = make_pipeline(ctx, render_pass_, layout_, sv, sf, &spec, no_input);
    text_pipeline_ = make_pipeline(ctx, render_pass_, layout_, tv, tf, nullptr, text_input);
  } catch (...) {
    for (VkShaderModule m : {sv, sf, tv, tf}) vkDestroyShaderModule(dev, m, nullptr);
    throw;
  }
  for (VkShaderModule m : {sv, sf, tv, tf}) vkDestroyShaderModule(dev, m, nullptr);

  VkDescriptorPoolSize ps{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2};
  VkDescriptorPoolCreateInfo dp{};
  dp.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  dp.maxSets = 1;
  dp.poolSizeCount = 1;
  dp.pPoolSizes = &ps;
  vk_check(vkCreateDescriptorPool(dev, &dp, nullptr, &pool_), "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo da{};
  da.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  da.descriptorPool = pool_;
  da.descriptorSetCount = 1;
  da.pSetLayouts = &set_layout_;
  vk_check(vkAllocateDescriptorSets(dev, &da, &set_), "vkAllocateDescriptorSets");
}

sphere_renderer::~sphere_renderer() {
  VkDevice dev = ctx_.device();
  ctx_.destroy(cells_);
  ctx_.destroy(materials_);
  ctx_.destroy(text_);
  if (pool_) vkDestroyDescriptorPool(dev, pool_, nullptr);
  if (text_pipeline_) vkDestroyPipeline(dev, text_pipeline_, nullptr);
  if (sphere_pipeline_) vkDestroyPipeline(dev, sphere_pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(dev, layout_, nullptr);
  if (set_layout_) vkDestroyDescriptorSetLayout(dev, set_layout_, nullptr);
  if (render_pass_) vkDestroyRenderPass(dev, render_pass_, nullptr);
}

void sphere_renderer::upload(vk_buffer& buffer, uint32_t binding, const void* data, VkDeviceSize bytes) {
  // At least one element's worth, so that the binding is valid also when nothing uses it.
  const VkDeviceSize size = std::max<VkDeviceSize>(bytes, sizeof(sb::gpu_energy_material));
  if (!buffer.buffer || buffer.size < size) {
    ctx_.destroy(buffer);
    buffer = ctx_.make_buffer(size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    VkDescriptorBufferInfo bi{buffer.buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet w{};
    w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w.dstSet = set_;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w.pBufferInfo = &bi;
    vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
  }
  if (bytes > 0) std::memcpy(buffer.mapped, data, static_cast<std::size_t>(bytes));
}

void sphere_renderer::set_cells(const std::vector<gpu_cell>& cells, const std::vector<sb::gpu_energy_material>& materials) {
  upload(cells_, 0, cells.data(), cells.size() * sizeof(gpu_cell));
  upload(materials_, 1, materials.data(), materials.size() * sizeof(sb::gpu_energy_material));
  cell_count_ = static_cast<uint32_t>(cells.size());
}

void sphere_renderer::set_text(const std::vector<label>& labels, const std::uint8_t rgb[3]) {
  std::uint8_t color[4] = {rgb[0], rgb[1], rgb[2], 255};
  if (!encode_srgb_)  // an *_SRGB target encodes on store: hand it the linear value
    for (int i = 0; i < 3; ++i) color[i] = srgb8_to_linear8(rgb[i]);
  std::vector<text_vertex> verts;
  for (const label& l : labels)
    for (const text_rect& r : text_rects(l)) {
      const float xy[6][2] = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
      for (const auto& p : xy) verts.push_back({p[0], p[1], {color[0], color[1], color[2], color[3]}});
    }
  const VkDeviceSize bytes = std::max<VkDeviceSize>(1, verts.size()) * sizeof(text_vertex);
  if (!text_.buffer || text_.size < bytes) {
    ctx_.destroy(text_);
    text_ = ctx_.make_buffer(bytes * 2, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true);  // room to grow
  }
  if (!verts.empty()) std::memcpy(text_.mapped, verts.data(), verts.size() * sizeof(text_vertex));
  text_vertices_ = static_cast<uint32_t>(verts.size());
}

void sphere_renderer::record(VkCommandBuffer cmd, VkFramebuffer framebuffer, uint32_t width, uint32_t height,
                             const gpu_scene& scene) const {
  VkClearValue clear{};
  for (int i = 0; i < 3; ++i) {
    const double c = background_rgb8[static_cast<std::size_t>(i)] / 255.0;
    // The clear colour is linear for an *_SRGB attachment; decode so the stored bytes are the same.
    clear.color.float32[i] = static_cast<float>(encode_srgb_ ? c : (c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4)));
  }
  clear.color.float32[3] = 1.0f;
  VkRenderPassBeginInfo rb{};
  rb.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  rb.renderPass = render_pass_;
  rb.framebuffer = framebuffer;
  rb.renderArea = {{0, 0}, {width, height}};
  rb.clearValueCount = 1;
  rb.pClearValues = &clear;
  vkCmdBeginRenderPass(cmd, &rb, VK_SUBPASS_CONTENTS_INLINE);
  VkViewport vp{0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f, 1.0f};
  VkRect2D sc{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &sc);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof scene, &scene);
  if (cell_count_ > 0) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, sphere_pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
    vkCmdDraw(cmd, 6, cell_count_, 0, 0);
  }
  if (text_vertices_ > 0) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, text_pipeline_);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &text_.buffer, &offset);
    vkCmdDraw(cmd, text_vertices_, 1, 0, 0);
  }
  vkCmdEndRenderPass(cmd);
}

}  // namespace sbrdf_example
