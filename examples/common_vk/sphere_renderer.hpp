#pragma once
// The Vulkan half of the picture both programs draw: a render pass for one colour attachment,
// the sphere pipeline (shaders/spheres.vert + spheres.frag, which #include "schlickbrdf.glsl"),
// and the text overlay pipeline the viewer uses (shaders/text.vert + text.frag).

#include <vector>

#include "scene.hpp"
#include "vk_context.hpp"

namespace sbrdf_example {

class sphere_renderer {
 public:
  // format: the colour attachment's; final_layout: where the render pass leaves it
  // (TRANSFER_SRC_OPTIMAL for read-back, PRESENT_SRC_KHR for a swapchain). encode_srgb: the
  // fragment shader encodes sRGB itself (a *_UNORM target) or leaves it to an *_SRGB format.
  sphere_renderer(const vk_context& ctx, VkFormat format, VkImageLayout final_layout, bool encode_srgb);
  ~sphere_renderer();
  sphere_renderer(const sphere_renderer&) = delete;
  sphere_renderer& operator=(const sphere_renderer&) = delete;

  VkRenderPass render_pass() const { return render_pass_; }
  bool encodes_srgb() const { return encode_srgb_; }

  // Uploads the spheres and, for compensated cells, their materials in cell order (make_materials;
  // empty when no cell is compensated). The buffers grow when needed. Call only while no frame
  // that reads them is in flight.
  void set_cells(const std::vector<gpu_cell>& cells, const std::vector<sb::gpu_energy_material>& materials);
  // Replaces the overlay text (drawn after the spheres); same rule as set_cells.
  void set_text(const std::vector<label>& labels, const std::uint8_t rgb[3]);

  // Records the render pass into cmd: clear to the background, the spheres, then the text.
  void record(VkCommandBuffer cmd, VkFramebuffer framebuffer, uint32_t width, uint32_t height,
              const gpu_scene& scene) const;

 private:
  // Copies bytes into buffer (made or grown as needed, then bound at `binding` of the set).
  void upload(vk_buffer& buffer, uint32_t binding, const void* data, VkDeviceSize bytes);

  const vk_context& ctx_;
  bool encode_srgb_;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline sphere_pipeline_ = VK_NULL_HANDLE;
  VkPipeline text_pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  vk_buffer cells_;
  vk_buffer materials_;
  uint32_t cell_count_ = 0;
  vk_buffer text_;
  uint32_t text_vertices_ = 0;
};

}  // namespace sbrdf_example
