// viewer: one sphere (or the grid of render_spheres) lit by a schlickbrdf model in a GLFW window,
// drawn with the same Vulkan shaders as render_spheres (examples/common_vk/shaders), presented
// through a swapchain. The light follows the mouse (left button held) or the arrow keys; keys
// change the model and n; the model name, n and coef are drawn on screen (stb_easy_font).
//
//   viewer [--size 800x600] [--models a,...] [--n 50,...] [--light x,y,z] [--exposure 1] [--grid]
//          [--frames N --screenshot PATH] [--resize WxH] [--strict]
//
// The single sphere shows the first of --models and of --n; G shows the grid of all --models and
// all --n (the columns of render_spheres when --n names one value).
// Exit status: 0; 1 Vulkan or write error (or, with --strict, a validation message); 2 bad command
// line; 3 no display or no Vulkan device.
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "image_io.hpp"
#include "scene.hpp"
#include "scene_cli.hpp"
#include "sphere_renderer.hpp"
#include "vk_context.hpp"

namespace ex = sbrdf_example;
namespace sb = schlickbrdf;

namespace {

// Steps of the N key: the columns of render_spheres. +/- scale n by this factor instead.
constexpr float kPresetN[] = {2, 10, 50, 250, 1000};
constexpr float kFineStep = 1.25f;
// Arrow keys move the light's projection on the view plane by this much (unit-disc units).
constexpr float kArrowStep = 0.05f;

std::string glfw_error;
void on_glfw_error(int, const char* what) { glfw_error = what ? what : "unknown GLFW error"; }

// Everything the keys and the mouse change.
struct view_state {
  ex::scene_settings grid;  // --models x --n: the grid (G)
  int model = 0;            // index into the model table
  float n = 50;
  glm::vec3 light{0, 0, 1};
  float exposure = 1;
  bool show_grid = false;
  bool dragging = false;
  bool dirty = true;    // cells or text need an upload
  bool resized = false; // the swapchain is out of date
  ex::grid_layout layout;

  std::vector<sb::model> rows() const {
    return show_grid ? grid.models : std::vector<sb::model>{sb::model_table[static_cast<std::size_t>(model)].id};
  }
  std::vector<float> cols() const { return show_grid ? grid.ns : std::vector<float>{n}; }
};

// The light from a point of the view plane in unit-disc coordinates (y up): on the hemisphere
// facing the camera, at the horizon outside the disc.
glm::vec3 light_from_disc(float x, float y) {
  const float r2 = x * x + y * y;
  if (r2 >= 1.0f) {
    const float r = std::sqrt(r2);
    return glm::vec3(x / r, y / r, 0.0f);
  }
  return glm::vec3(x, y, std::sqrt(1.0f - r2));
}

void move_light(view_state& s, float dx, float dy) {
  glm::vec3 l = s.light;
  if (l.z < 0) l.z = 0;  // keep to the camera's side
  s.light = ex::normalize_light(light_from_disc(l.x + dx, l.y + dy));
  s.dirty = true;
}

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto& s = *static_cast<view_state*>(glfwGetWindowUserPointer(w));
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: glfwSetWindowShouldClose(w, GLFW_TRUE); return;
    case GLFW_KEY_M:
      s.model = (s.model + (shift ? sb::model_count - 1 : 1)) % sb::model_count;
      s.show_grid = false;
      break;
    case GLFW_KEY_N: {
      float next = s.n;
      if (!shift) {
        next = kPresetN[0];
        for (float p : kPresetN)
          if (p > s.n * 1.0001f) { next = p; break; }
        if (s.n >= kPresetN[4] * 0.9999f) next = kPresetN[0];
      } else {
        next = kPresetN[4];
        for (int i = 4; i >= 0; --i)
          if (kPresetN[i] < s.n * 0.9999f) { next = kPresetN[i]; break; }
        if (s.n <= kPresetN[0] * 1.0001f) next = kPresetN[4];
      }
      s.n = next;
      s.show_grid = false;
      break;
    }
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: s.n = std::min(s.n * kFineStep, 1e6f); s.show_grid = false; break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: s.n = std::max(s.n / kFineStep, 0.01f); s.show_grid = false; break;
    case GLFW_KEY_E: s.exposure = shift ? s.exposure / kFineStep : s.exposure * kFineStep; break;
    case GLFW_KEY_LEFT: move_light(s, -kArrowStep, 0); break;
    case GLFW_KEY_RIGHT: move_light(s, kArrowStep, 0); break;
    case GLFW_KEY_UP: move_light(s, 0, kArrowStep); break;
    case GLFW_KEY_DOWN: move_light(s, 0, -kArrowStep); break;
    case GLFW_KEY_G: s.show_grid = !s.show_grid; break;
    case GLFW_KEY_R:
      s.light = s.grid.light;
      s.exposure = s.grid.exposure;
      s.n = s.grid.ns.front();
      s.model = static_cast<int>(s.grid.models.front());
      s.show_grid = false;
      break;
    default: return;
  }
  s.dirty = true;
}

void light_from_cursor(GLFWwindow* w, view_state& s, double cx, double cy) {
  // Window coordinates to framebuffer pixels (they differ on HiDPI screens).
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  if (ww <= 0 || wh <= 0 || s.layout.cell <= 0) return;
  const double px = cx * fw / ww, py = cy * fh / wh;
  // Centre and radius: the single sphere's, or the grid's for the grid.
  const double gx = s.layout.x0 + 0.5 * s.layout.cols * s.layout.cell;
  const double gy = s.layout.y0 + 0.5 * s.layout.rows * s.layout.cell;
  const double r = s.show_grid ? 0.5 * std::min(s.layout.cols, s.layout.rows) * s.layout.cell : s.layout.radius;
  s.light = ex::normalize_light(light_from_disc(static_cast<float>((px - gx) / r), static_cast<float>((gy - py) / r)));
  s.dirty = true;
}

void on_mouse_button(GLFWwindow* w, int button, int action, int) {
  auto& s = *static_cast<view_state*>(glfwGetWindowUserPointer(w));
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  s.dragging = action == GLFW_PRESS;
  if (s.dragging) {
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    light_from_cursor(w, s, x, y);
  }
}

void on_cursor(GLFWwindow* w, double x, double y) {
  auto& s = *static_cast<view_state*>(glfwGetWindowUserPointer(w));
  if (s.dragging) light_from_cursor(w, s, x, y);
}

void on_resize(GLFWwindow* w, int, int) {
  auto& s = *static_cast<view_state*>(glfwGetWindowUserPointer(w));
  s.resized = true;
}

void on_refresh(GLFWwindow* w) { static_cast<view_state*>(glfwGetWindowUserPointer(w))->dirty = true; }

// The swapchain and what hangs off it; rebuilt on resize.
struct swapchain {
  VkSwapchainKHR handle = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  bool can_copy = false;  // images allow TRANSFER_SRC (screenshots)
  std::vector<VkImage> images;
  std::vector<VkImageView> views;
  std::vector<VkFramebuffer> framebuffers;
  std::vector<VkSemaphore> render_done;  // one per image: present waits on the one of its image
};

void destroy_views(const ex::vk_context& ctx, swapchain& sc) {
  for (VkFramebuffer f : sc.framebuffers) vkDestroyFramebuffer(ctx.device(), f, nullptr);
  for (VkImageView v : sc.views) vkDestroyImageView(ctx.device(), v, nullptr);
  for (VkSemaphore s : sc.render_done) vkDestroySemaphore(ctx.device(), s, nullptr);
  sc.framebuffers.clear();
  sc.views.clear();
  sc.render_done.clear();
  sc.images.clear();
}

// Prefers a UNORM format (the fragment shader then encodes sRGB exactly as render_spheres does);
// an *_SRGB format is the fallback (the hardware encodes).
VkSurfaceFormatKHR choose_format(const ex::vk_context& ctx, VkSurfaceKHR surface, bool& encode_srgb) {
  uint32_t n = 0;
  ex::vk_check(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &n, nullptr),
               "vkGetPhysicalDeviceSurfaceFormatsKHR");
  std::vector<VkSurfaceFormatKHR> formats(n);
  ex::vk_check(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface, &n, formats.data()),
               "vkGetPhysicalDeviceSurfaceFormatsKHR");
  if (formats.empty()) throw ex::vk_error("the surface offers no formats");
  for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB,
                        VK_FORMAT_R8G8B8A8_SRGB})
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
        encode_srgb = want == VK_FORMAT_B8G8R8A8_UNORM || want == VK_FORMAT_R8G8B8A8_UNORM;
        return f;
      }
  encode_srgb = true;
  return formats[0];
}

// The surface's size, or the framebuffer's when the surface takes the swapchain's.
VkExtent2D swapchain_extent(const VkSurfaceCapabilitiesKHR& caps, GLFWwindow* window) {
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == 0xFFFFFFFFu) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    extent.width = std::clamp(static_cast<uint32_t>(w), caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(static_cast<uint32_t>(h), caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  return extent;
}

// OPAQUE where the surface offers it, else the first other mode it offers.
VkCompositeAlphaFlagBitsKHR composite_alpha(const VkSurfaceCapabilitiesKHR& caps) {
  VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if (!(caps.supportedCompositeAlpha & alpha))
    for (VkCompositeAlphaFlagBitsKHR a : {VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR, VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
                                          VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
      if (caps.supportedCompositeAlpha & a) { alpha = a; break; }
  return alpha;
}

// Per swapchain image: its view, a framebuffer of pass, and the semaphore present waits on.
void create_image_targets(const ex::vk_context& ctx, VkFormat format, VkRenderPass pass, swapchain& sc) {
  for (VkImage img : sc.images) {
    VkImageViewCreateInfo vci{};
    vci.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    vci.image = img;
    vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vci.format = format;
    vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    ex::vk_check(vkCreateImageView(ctx.device(), &vci, nullptr, &view), "vkCreateImageView");
    sc.views.push_back(view);
    VkFramebufferCreateInfo fci{};
    fci.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fci.renderPass = pass;
    fci.attachmentCount = 1;
    fci.pAttachments = &view;
    fci.width = sc.extent.width;
    fci.height = sc.extent.height;
    fci.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    ex::vk_check(vkCreateFramebuffer(ctx.device(), &fci, nullptr, &fb), "vkCreateFramebuffer");
    sc.framebuffers.push_back(fb);
    VkSemaphoreCreateInfo sci{};
    sci.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore sem = VK_NULL_HANDLE;
    ex::vk_check(vkCreateSemaphore(ctx.device(), &sci, nullptr, &sem), "vkCreateSemaphore");
    sc.render_done.push_back(sem);
  }
}

// Creates sc (or re-creates it, replacing the old one) for the window's current size.
void create_swapchain(const ex::vk_context& ctx, VkSurfaceKHR surface, GLFWwindow* window, VkSurfaceFormatKHR fmt,
                      VkRenderPass pass, swapchain& sc) {
  VkSurfaceCapabilitiesKHR caps;
  ex::vk_check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physical_device(), surface, &caps),
               "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  const VkExtent2D extent = swapchain_extent(caps, window);
  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  const bool can_copy = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;

  VkSwapchainCreateInfoKHR ci{};
  ci.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  ci.surface = surface;
  ci.minImageCount = count;
  ci.imageFormat = fmt.format;
  ci.imageColorSpace = fmt.colorSpace;
  ci.imageExtent = extent;
  ci.imageArrayLayers = 1;
  ci.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (can_copy ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                        ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                        : caps.currentTransform;
  ci.compositeAlpha = composite_alpha(caps);
  ci.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = sc.handle;
  VkSwapchainKHR handle = VK_NULL_HANDLE;
  ex::vk_check(vkCreateSwapchainKHR(ctx.device(), &ci, nullptr, &handle), "vkCreateSwapchainKHR");
  destroy_views(ctx, sc);
  if (sc.handle) vkDestroySwapchainKHR(ctx.device(), sc.handle, nullptr);
  sc.handle = handle;
  sc.format = fmt.format;
  sc.extent = extent;
  sc.can_copy = can_copy;

  uint32_t n = 0;
  ex::vk_check(vkGetSwapchainImagesKHR(ctx.device(), handle, &n, nullptr), "vkGetSwapchainImagesKHR");
  sc.images.resize(n);
  ex::vk_check(vkGetSwapchainImagesKHR(ctx.device(), handle, &n, sc.images.data()), "vkGetSwapchainImagesKHR");
  create_image_targets(ctx, fmt.format, pass, sc);
}

// The coefficient of the one sphere shown (conserving_norm with --norm conserving).
std::string coef_text(const ex::gpu_cell& c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "coef=%.6g", ex::cell_coef<double>(c));
  return buf;
}

// Re-lays out the window and uploads cells and text.
void upload(view_state& s, ex::sphere_renderer& r, VkExtent2D extent) {
  const auto rows = s.rows();
  const auto cols = s.cols();
  s.layout = ex::make_layout(static_cast<int>(extent.width), static_cast<int>(extent.height),
                             static_cast<int>(rows.size()), static_cast<int>(cols.size()));
  const std::vector<ex::gpu_cell> cells = ex::make_cells(s.layout, rows, cols, s.grid.energy);
  r.set_cells(cells, ex::make_materials(cells, s.grid.energy));
  std::vector<ex::label> labels = ex::grid_labels(s.layout, rows, cols);
  // The top-left corner holds coef (or "grid"), the bottom margin the light, exposure and keys;
  // each at the layout's text scale where it fits, else at scale 1, so that no text ever covers a
  // sphere (the screenshot ctest compares the discs).
  const int ts = s.layout.text_scale;
  auto fit = [&](const std::string& text, float x, float y, int room) {
    const int scale = ex::text_width(text) * ts + 4 * ts <= room ? ts : 1;
    labels.push_back({text, x, y, scale});
  };
  const float x = static_cast<float>(4 * ts);
  fit(s.show_grid ? std::string("grid") : coef_text(cells.front()), x, static_cast<float>(4 * ts), s.layout.left);
  char state[96];
  std::snprintf(state, sizeof state, "L=%.2f,%.2f,%.2f exposure=%.3g | ", static_cast<double>(s.light.x),
                static_cast<double>(s.light.y), static_cast<double>(s.light.z), static_cast<double>(s.exposure));
  // Clipped at the right edge when the window is narrow: the state comes first.
  const std::string text = std::string(state) + "M/N: model/n  +/-: n  drag/arrows: light  E: exposure  G: grid  R: reset  Esc";
  labels.push_back(ex::caption_label(s.layout, text));
  r.set_text(labels, ex::label_rgb8.data());
  s.dirty = false;
}

struct options {
  ex::scene_settings scene;
  int frames = 0;
  std::string screenshot;
  std::string resize;
  int resize_w = 0, resize_h = 0;
  bool grid = false;
  bool strict = false;
};

// ---- setup -------------------------------------------------------------------------------------

// Calls glfwTerminate when run() returns (constructed once glfwInit succeeded).
struct glfw_library {
  glfw_library() = default;
  glfw_library(const glfw_library&) = delete;
  glfw_library& operator=(const glfw_library&) = delete;
  ~glfw_library() { glfwTerminate(); }
};

// Exit status 0 and the window, or exit_no_device after one line on stderr (no Vulkan loader with
// window-system support, or no window).
int open_window(const options& opt, GLFWwindow*& window) {
  if (!glfwVulkanSupported()) {
    std::fprintf(stderr, "viewer: GLFW found no Vulkan loader with window-system support: %s\n", glfw_error.c_str());
    return ex::exit_no_device;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window = glfwCreateWindow(opt.scene.width, opt.scene.height, "schlickbrdf viewer", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "viewer: cannot create a window: %s\n", glfw_error.c_str());
    return ex::exit_no_device;
  }
  return ex::exit_ok;
}

void print_no_display() {
  const char* display = std::getenv("DISPLAY");
  std::fprintf(stderr,
               "viewer: cannot open a display (DISPLAY=%s): %s. Run it on a desktop, or headless under "
               "xvfb-run -a -s \"-screen 0 1024x768x24\" (render_spheres needs no display)\n",
               display && *display ? display : "unset", glfw_error.c_str());
}

view_state initial_state(const options& opt) {
  view_state s;
  s.grid = opt.scene;
  // The grid's columns: the --n list, or render_spheres' columns when it names one n only.
  if (s.grid.ns.size() < 2) s.grid.ns.assign(std::begin(kPresetN), std::end(kPresetN));
  s.model = static_cast<int>(opt.scene.models.front());
  s.n = opt.scene.ns.front();
  s.light = opt.scene.light;
  s.exposure = opt.scene.exposure;
  s.show_grid = opt.grid;
  return s;
}

// The input callbacks above change s; they find it through the window's user pointer.
void connect_input(GLFWwindow* window, view_state& s) {
  glfwSetWindowUserPointer(window, &s);
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_mouse_button);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetFramebufferSizeCallback(window, on_resize);
  glfwSetWindowRefreshCallback(window, on_refresh);
}

// The window surface; destroys it, then the window.
struct window_surface {
  const ex::vk_context& ctx;
  GLFWwindow* window;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  window_surface(const ex::vk_context& c, GLFWwindow* w) : ctx(c), window(w) {
    ex::vk_check(glfwCreateWindowSurface(ctx.instance(), window, nullptr, &surface), "glfwCreateWindowSurface");
  }
  window_surface(const window_surface&) = delete;
  window_surface& operator=(const window_surface&) = delete;
  ~window_surface() {
    vkDestroySurfaceKHR(ctx.instance(), surface, nullptr);
    glfwDestroyWindow(window);
  }
};

// ---- per frame ---------------------------------------------------------------------------------

// Handles events; true when a frame is to be drawn now. Interactive: sleeps until something
// happens; --frames: draws continuously.
bool wait_for_frame(GLFWwindow* window, const view_state& s, const options& opt) {
  if (opt.frames > 0 || s.dirty || s.resized)
    glfwPollEvents();
  else
    glfwWaitEvents();
  if (glfwWindowShouldClose(window)) return false;
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window, &fw, &fh);
  if (fw == 0 || fh == 0) {  // minimized: nothing to draw into
    glfwWaitEvents();
    return false;
  }
  return s.dirty || s.resized || opt.frames > 0;
}

// What a frame needs: the renderer, the swapchain, one command buffer, its semaphore and fence,
// and the screenshot read-back buffer (sized on use). One frame in flight at a time.
class presenter {
 public:
  presenter(const ex::vk_context& ctx, const window_surface& ws)
      : ctx_(ctx), ws_(ws), format_(choose_format(ctx, ws.surface, encode_)),
        renderer_(ctx, format_.format, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, encode_) {
    create_swapchain(ctx_, ws_.surface, ws_.window, format_, renderer_.render_pass(), sc_);
    create_sync();
  }
  presenter(const presenter&) = delete;
  presenter& operator=(const presenter&) = delete;
  ~presenter() {
    vkDeviceWaitIdle(ctx_.device());
    ctx_.destroy(shot_);
    vkDestroyFence(ctx_.device(), frame_done_, nullptr);
    vkDestroySemaphore(ctx_.device(), acquired_, nullptr);
    destroy_views(ctx_, sc_);
    if (sc_.handle) vkDestroySwapchainKHR(ctx_.device(), sc_.handle, nullptr);
  }

  bool can_copy() const { return sc_.can_copy; }
  // Draws and presents one frame of s (with take_shot also its copy for save_screenshot); false
  // when no image could be acquired.
  bool draw(view_state& s, bool take_shot);
  void save_screenshot(const std::string& path, int frame);

 private:
  void create_sync();
  bool acquire(view_state& s, uint32_t& index);
  void record(const view_state& s, uint32_t index, bool take_shot);
  void record_screenshot_copy(uint32_t index);
  void submit_and_present(view_state& s, uint32_t index);
  VkDeviceSize shot_bytes() const { return VkDeviceSize(sc_.extent.width) * sc_.extent.height * 4; }

  const ex::vk_context& ctx_;
  const window_surface& ws_;
  bool encode_ = true;
  VkSurfaceFormatKHR format_;
  ex::sphere_renderer renderer_;
  swapchain sc_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  VkFence frame_done_ = VK_NULL_HANDLE;
  ex::vk_buffer shot_;
};

void presenter::create_sync() {
  VkCommandBufferAllocateInfo cai{};
  cai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  cai.commandPool = ctx_.command_pool();
  cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cai.commandBufferCount = 1;
  ex::vk_check(vkAllocateCommandBuffers(ctx_.device(), &cai, &cmd_), "vkAllocateCommandBuffers");
  VkSemaphoreCreateInfo sci{};
  sci.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  ex::vk_check(vkCreateSemaphore(ctx_.device(), &sci, nullptr, &acquired_), "vkCreateSemaphore");
  VkFenceCreateInfo fci{};
  fci.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  ex::vk_check(vkCreateFence(ctx_.device(), &fci, nullptr, &frame_done_), "vkCreateFence");
}

// Waits for the previous frame, rebuilds the swapchain when it is out of date, and acquires an
// image; false when the swapchain went out of date meanwhile (the next frame rebuilds it).
bool presenter::acquire(view_state& s, uint32_t& index) {
  VkDevice dev = ctx_.device();
  ex::vk_check(vkWaitForFences(dev, 1, &frame_done_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  if (s.resized) {
    vkDeviceWaitIdle(dev);
    create_swapchain(ctx_, ws_.surface, ws_.window, format_, renderer_.render_pass(), sc_);
    s.resized = false;
    s.dirty = true;
  }
  VkResult r = vkAcquireNextImageKHR(dev, sc_.handle, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    s.resized = true;
    return false;
  }
  if (r != VK_SUBOPTIMAL_KHR) ex::vk_check(r, "vkAcquireNextImageKHR");
  return true;
}

bool presenter::draw(view_state& s, bool take_shot) {
  uint32_t index = 0;
  if (!acquire(s, index)) return false;
  if (s.dirty) upload(s, renderer_, sc_.extent);
  if (take_shot && shot_.size < shot_bytes()) {
    ctx_.destroy(shot_);
    shot_ = ctx_.make_buffer(shot_bytes(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  }
  record(s, index, take_shot);
  submit_and_present(s, index);
  return true;
}

void presenter::record(const view_state& s, uint32_t index, bool take_shot) {
  ex::vk_check(vkResetCommandBuffer(cmd_, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  ex::vk_check(vkBeginCommandBuffer(cmd_, &bi), "vkBeginCommandBuffer");
  renderer_.record(cmd_, sc_.framebuffers[index], sc_.extent.width, sc_.extent.height,
                   ex::make_gpu_scene(s.light, s.exposure, static_cast<int>(sc_.extent.width),
                                      static_cast<int>(sc_.extent.height)));
  if (take_shot) record_screenshot_copy(index);
  ex::vk_check(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");
}

// What is presented, copied out before it goes: PRESENT_SRC -> TRANSFER_SRC -> PRESENT_SRC, then
// the buffer made visible to the host.
void presenter::record_screenshot_copy(uint32_t index) {
  VkImageMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  b.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  b.oldLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = sc_.images[index];
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                       nullptr, 0, nullptr, 1, &b);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {sc_.extent.width, sc_.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd_, sc_.images[index], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, shot_.buffer, 1, &copy);
  b.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  b.dstAccessMask = 0;
  b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  b.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &b);
  VkBufferMemoryBarrier hb{};
  hb.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
  hb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  hb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  hb.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  hb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  hb.buffer = shot_.buffer;
  hb.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &hb, 0,
                       nullptr);
}

void presenter::submit_and_present(view_state& s, uint32_t index) {
  ex::vk_check(vkResetFences(ctx_.device(), 1, &frame_done_), "vkResetFences");
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &acquired_;
  si.pWaitDstStageMask = &wait_stage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd_;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &sc_.render_done[index];
  ex::vk_check(vkQueueSubmit(ctx_.queue(), 1, &si, frame_done_), "vkQueueSubmit");
  VkPresentInfoKHR pi{};
  pi.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &sc_.render_done[index];
  pi.swapchainCount = 1;
  pi.pSwapchains = &sc_.handle;
  pi.pImageIndices = &index;
  const VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
    s.resized = true;
  else
    ex::vk_check(r, "vkQueuePresentKHR");
}

// Waits for the frame drawn with take_shot and writes its copy as an RGBA PNG.
void presenter::save_screenshot(const std::string& path, int frame) {
  ex::vk_check(vkWaitForFences(ctx_.device(), 1, &frame_done_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  ex::rgba_image img;
  img.width = static_cast<int>(sc_.extent.width);
  img.height = static_cast<int>(sc_.extent.height);
  img.pixels.resize(static_cast<std::size_t>(shot_bytes()));
  std::memcpy(img.pixels.data(), shot_.mapped, img.pixels.size());
  if (sc_.format == VK_FORMAT_B8G8R8A8_UNORM || sc_.format == VK_FORMAT_B8G8R8A8_SRGB)
    for (std::size_t i = 0; i < img.pixels.size(); i += 4) std::swap(img.pixels[i], img.pixels[i + 2]);
  ex::write_png(path, img);
  std::printf("viewer: wrote %s (%ux%u, frame %d, swapchain format %d)\n", path.c_str(), sc_.extent.width,
              sc_.extent.height, frame, static_cast<int>(sc_.format));
}

// ---- the program -------------------------------------------------------------------------------

// Draws until the window closes or --frames frames were presented; returns how many were.
int frame_loop(const options& opt, GLFWwindow* window, view_state& s, presenter& p) {
  int presented = 0;
  bool resize_done = opt.resize.empty();
  while (!glfwWindowShouldClose(window)) {
    if (!wait_for_frame(window, s, opt)) continue;
    const bool take_shot = !opt.screenshot.empty() && presented + 1 == opt.frames;
    if (!p.draw(s, take_shot)) continue;
    ++presented;
    if (take_shot) p.save_screenshot(opt.screenshot, presented);
    if (!resize_done && presented == 1) {
      // --resize: exercise the swapchain re-creation the way a user dragging the border would.
      glfwSetWindowSize(window, opt.resize_w, opt.resize_h);
      resize_done = true;
    }
    if (opt.frames > 0 && presented >= opt.frames) break;
  }
  return presented;
}

void print_last_state(int presented, const view_state& s) {
  std::printf("viewer: %d frame(s) presented; last state: --models %s --n %g --light %.4f,%.4f,%.4f --exposure %g%s\n",
              presented, sb::model_table[static_cast<std::size_t>(s.model)].name, static_cast<double>(s.n),
              static_cast<double>(s.light.x), static_cast<double>(s.light.y), static_cast<double>(s.light.z),
              static_cast<double>(s.exposure), s.show_grid ? " (grid)" : "");
}

// The Vulkan half: instance with the window system's extensions, surface, device, then frames.
int run_vulkan(const options& opt, GLFWwindow* window, view_state& s) {
  uint32_t ext_count = 0;
  const char** ext = glfwGetRequiredInstanceExtensions(&ext_count);
  if (!ext) {
    std::fprintf(stderr, "viewer: no Vulkan surface extension for this window system: %s\n", glfw_error.c_str());
    return ex::exit_no_device;
  }
  ex::vk_context ctx;
  ctx.create_instance("viewer", std::vector<const char*>(ext, ext + ext_count));
  const window_surface ws(ctx, window);
  ctx.create_device(ws.surface);
  std::printf("viewer: %s\n", ctx.device_description().c_str());
  presenter p(ctx, ws);
  if (!opt.screenshot.empty() && !p.can_copy())
    throw ex::vk_error("the swapchain images do not allow TRANSFER_SRC: no screenshot possible");
  const int presented = frame_loop(opt, window, s, p);
  print_last_state(presented, s);
  const std::size_t messages = ctx.validation_message_count();
  if (opt.strict && messages > 0) {
    std::fprintf(stderr, "viewer: %zu validation message(s) (--strict)\n", messages);
    return ex::exit_failure;
  }
  return ex::exit_ok;
}

int run(const options& opt) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    print_no_display();
    return ex::exit_no_device;
  }
  const glfw_library glfw;
  GLFWwindow* window = nullptr;
  if (int code = open_window(opt, window)) return code;
  view_state s = initial_state(opt);
  connect_input(window, s);
  return run_vulkan(opt, window, s);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"viewer: a sphere lit by a schlickbrdf model, interactive (GLFW + Vulkan)"};
  app.name("viewer");
  ex::scene_settings defaults;
  defaults.width = 800;
  defaults.height = 600;
  defaults.ns = {50};
  ex::scene_cli raw;
  ex::add_scene_options(app, raw, defaults);
  options opt;
  app.add_flag("--grid", opt.grid, "Start on the grid of all --models x --n (the G key toggles it)");
  // (--n with one value: the grid shows n = 2, 10, 50, 250, 1000.)
  app.add_option("--frames", opt.frames, "Present this many frames, then exit (default: until the window closes)")
      ->check(CLI::Range(0, 100000000));
  app.add_option("--screenshot", opt.screenshot, "With --frames N: write the N-th presented frame to this PNG");
  app.add_option("--resize", opt.resize, "After the first frame, resize the window to WxH (tests swapchain re-creation)");
  app.add_flag("--strict", opt.strict, "Exit with 1 if the Vulkan validation layer reported any warning or error");
  if (auto code = ex::parse_command_line(app, argc, argv)) return *code;
  try {
    opt.scene = ex::finish_scene(raw, defaults);
    if (!opt.screenshot.empty() && opt.frames <= 0) throw std::invalid_argument("--screenshot needs --frames N");
    if (!opt.resize.empty()) {  // same rules as --size
      ex::scene_cli probe;
      probe.size = opt.resize;
      ex::scene_settings r;
      try {
        r = ex::finish_scene(probe, defaults);
      } catch (const std::invalid_argument& e) {
        std::string why = e.what();
        why.replace(0, std::string("--size").size(), "--resize");
        throw std::invalid_argument(why);
      }
      opt.resize_w = r.width;
      opt.resize_h = r.height;
    }
    ex::make_layout(opt.scene.width, opt.scene.height, 1, 1);
  } catch (const std::exception& e) {
    std::cerr << "viewer: " << e.what() << "\n";
    return ex::exit_usage;
  }
  try {
    return run(opt);
  } catch (const ex::no_device_error& e) {
    std::cerr << "viewer: " << e.what() << "\n";
    return ex::exit_no_device;
  } catch (const std::exception& e) {
    std::cerr << "viewer: " << e.what() << "\n";
    return ex::exit_failure;
  }
}
