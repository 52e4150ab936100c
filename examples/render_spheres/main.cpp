// render_spheres: a labelled grid of lit spheres, one row per model, one column per n, rendered
// offscreen with a Vulkan graphics pipeline whose shaders #include "schlickbrdf.glsl" (see
// examples/common_vk/shaders/spheres.{vert,frag}), read back and written as a PNG.
//
//   render_spheres [--size 724x832] [--models a,b,...] [--n 2,10,50,250,1000] [--light x,y,z]
//                  [--exposure 1] [--out spheres.png] [--no-labels] [--strict]
//
// Exit status: 0 written; 1 Vulkan or write error (or, with --strict, any validation message);
// 2 bad command line; 3 no Vulkan device.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <iostream>
#include <string>

#include "exit_codes.hpp"
#include "image_io.hpp"
#include "scene.hpp"
#include "scene_cli.hpp"
#include "sphere_renderer.hpp"
#include "vk_context.hpp"

namespace ex = sbrdf_example;

namespace {

// Renders the grid into an R8G8B8A8_UNORM image and reads it back (rows top to bottom).
ex::rgba_image render(const ex::vk_context& ctx, const ex::scene_settings& s, const ex::grid_layout& g) {
  const VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  const uint32_t w = static_cast<uint32_t>(s.width), h = static_cast<uint32_t>(s.height);
  ex::sphere_renderer renderer(ctx, format, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, true);
  const std::vector<ex::gpu_cell> cells = ex::make_cells(g, s.models, s.ns, s.energy);
  renderer.set_cells(cells, ex::make_materials(cells, s.energy));

  ex::vk_image target =
      ctx.make_image(w, h, format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  ex::vk_buffer readback = ctx.make_buffer(VkDeviceSize(w) * h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  VkFramebuffer fb = VK_NULL_HANDLE;
  ex::rgba_image image;
  try {
    VkFramebufferCreateInfo fci{};
    fci.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fci.renderPass = renderer.render_pass();
    fci.attachmentCount = 1;
    fci.pAttachments = &target.view;
    fci.width = w;
    fci.height = h;
    fci.layers = 1;
    ex::vk_check(vkCreateFramebuffer(ctx.device(), &fci, nullptr, &fb), "vkCreateFramebuffer");

    VkCommandBuffer cmd = ctx.begin_commands();
    renderer.record(cmd, fb, w, h, ex::make_gpu_scene(s.light, s.exposure, s.width, s.height));
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {w, h, 1};
    vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &copy);
    VkBufferMemoryBarrier to_host{};
    to_host.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
    to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    to_host.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_host.buffer = readback.buffer;
    to_host.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &to_host,
                         0, nullptr);
    ctx.submit_and_wait(cmd);

    image.width = s.width;
    image.height = s.height;
    image.pixels.resize(static_cast<std::size_t>(w) * h * 4);
    std::memcpy(image.pixels.data(), readback.mapped, image.pixels.size());
  } catch (...) {
    if (fb) vkDestroyFramebuffer(ctx.device(), fb, nullptr);
    ctx.destroy(readback);
    ctx.destroy(target);
    throw;
  }
  vkDestroyFramebuffer(ctx.device(), fb, nullptr);
  ctx.destroy(readback);
  ctx.destroy(target);
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"render_spheres: a labelled grid of spheres lit by the schlickbrdf models (Vulkan, offscreen)"};
  app.name("render_spheres");
  ex::scene_settings defaults;
  defaults.width = 724;
  defaults.height = 832;
  ex::scene_cli raw;
  ex::add_scene_options(app, raw, defaults);
  std::string out = "spheres.png";
  bool no_labels = false, strict = false;
  app.add_option("--out", out, "PNG to write; missing folders are created (default spheres.png)");
  app.add_flag("--no-labels", no_labels, "Leave out the model names, n values and caption");
  app.add_flag("--strict", strict, "Exit with 1 if the Vulkan validation layer reported any warning or error");
  if (auto code = ex::parse_command_line(app, argc, argv)) return *code;

  ex::scene_settings s;
  ex::grid_layout g;
  try {
    s = ex::finish_scene(raw, defaults);
    s.labels = !no_labels;
    g = ex::make_layout(s.width, s.height, static_cast<int>(s.models.size()), static_cast<int>(s.ns.size()));
    if (out.empty()) throw std::invalid_argument("--out is empty");
  } catch (const std::exception& e) {
    std::cerr << "render_spheres: " << e.what() << "\n";
    return ex::exit_usage;
  }

  const auto t0 = std::chrono::steady_clock::now();
  try {
    ex::vk_context ctx;
    ctx.create_instance("render_spheres", {});
    ctx.create_device(VK_NULL_HANDLE);
    ex::rgba_image image = render(ctx, s, g);
    if (s.labels) {
      for (const ex::label& l : ex::grid_labels(g, s.models, s.ns)) ex::draw_label(image, l, ex::label_rgb8.data());
      ex::draw_label(image, ex::caption_label(g, ex::scene_caption(s.light, s.exposure, s.energy)), ex::label_rgb8.data());
    }
    ex::write_png(out, image);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("render_spheres: wrote %s (%dx%d, %zu models x %zu n, %d px spheres) on %s in %.0f ms\n", out.c_str(),
                s.width, s.height, s.models.size(), s.ns.size(), g.cell, ctx.device_description().c_str(), ms);
    const std::size_t messages = ctx.validation_message_count();
    if (strict && messages > 0) {
      std::fprintf(stderr, "render_spheres: %zu validation message(s) (--strict)\n", messages);
      return ex::exit_failure;
    }
  } catch (const ex::no_device_error& e) {
    std::cerr << "render_spheres: " << e.what() << "\n";
    return ex::exit_no_device;
  } catch (const std::exception& e) {
    std::cerr << "render_spheres: " << e.what() << "\n";
    return ex::exit_failure;
  }
  return ex::exit_ok;
}
