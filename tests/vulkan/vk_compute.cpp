// Vulkan compute runner for the parity tests; see vk_compute.hpp.
#include "vk_compute.hpp"

#include <vulkan/vulkan.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>
#include <utility>

namespace schlickbrdf::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr uint32_t kSpirvMagic = 0x07230203u;
// A dispatch that takes longer than this is treated as hung (the slowest parity shader runs in
// well under a second on lavapipe); ctest's own timeout would otherwise be the only guard.
constexpr uint64_t kFenceTimeoutNs = 120ull * 1000 * 1000 * 1000;

using clock_type = std::chrono::steady_clock;

double ms_since(clock_type::time_point t0) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
}

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

const char* result_name(VkResult r) {
  switch (r) {
    case VK_SUCCESS: return "VK_SUCCESS";
    case VK_NOT_READY: return "VK_NOT_READY";
    case VK_TIMEOUT: return "VK_TIMEOUT";
    case VK_INCOMPLETE: return "VK_INCOMPLETE";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_MEMORY_MAP_FAILED: return "VK_ERROR_MEMORY_MAP_FAILED";
    case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_TOO_MANY_OBJECTS: return "VK_ERROR_TOO_MANY_OBJECTS";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case VK_ERROR_FRAGMENTED_POOL: return "VK_ERROR_FRAGMENTED_POOL";
    case VK_ERROR_OUT_OF_POOL_MEMORY: return "VK_ERROR_OUT_OF_POOL_MEMORY";
    case VK_ERROR_INVALID_SHADER_NV: return "VK_ERROR_INVALID_SHADER_NV";
    default: return "VkResult";
  }
}

std::string describe(const char* call, VkResult r) {
  std::ostringstream s;
  s << call << " failed: " << result_name(r) << " (" << static_cast<int>(r) << ")";
  return s.str();
}

void check(VkResult r, const char* call) {
  if (r != VK_SUCCESS) throw vulkan_error(describe(call, r), static_cast<int>(r));
}

std::string version_string(uint32_t v) {
  std::ostringstream s;
  s << VK_API_VERSION_MAJOR(v) << '.' << VK_API_VERSION_MINOR(v) << '.' << VK_API_VERSION_PATCH(v);
  return s.str();
}

const char* device_type_name(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

bool has_extension(const std::vector<VkExtensionProperties>& exts, const char* name) {
  return std::any_of(exts.begin(), exts.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::vector<VkExtensionProperties> instance_extensions(const char* layer) {
  uint32_t n = 0;
  if (vkEnumerateInstanceExtensionProperties(layer, &n, nullptr) != VK_SUCCESS) return {};
  std::vector<VkExtensionProperties> v(n);
  if (vkEnumerateInstanceExtensionProperties(layer, &n, v.data()) != VK_SUCCESS) return {};
  v.resize(n);
  return v;
}

bool has_instance_layer(const char* name) {
  uint32_t n = 0;
  if (vkEnumerateInstanceLayerProperties(&n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> v(n);
  if (vkEnumerateInstanceLayerProperties(&n, v.data()) != VK_SUCCESS) return false;
  v.resize(n);
  return std::any_of(v.begin(), v.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

// Messages from the debug messenger; shared with the callback, which may run on any thread.
struct message_store {
  mutable std::mutex mutex;
  std::vector<std::string> messages;
  std::vector<std::string> errors;  // error-severity messages ever seen (not reset by clear)

  void add(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
           const VkDebugUtilsMessengerCallbackDataEXT* data) {
    const bool is_error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    std::ostringstream s;
    s << (is_error ? "error" : "warning") << " [";
    if (type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT)
      s << "validation";
    else if (type & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT)
      s << "performance";
    else
      s << "general";
    s << "] " << (data && data->pMessageIdName ? data->pMessageIdName : "-") << ": "
      << (data && data->pMessage ? data->pMessage : "");
    std::lock_guard<std::mutex> lock(mutex);
    messages.push_back(s.str());
    if (is_error) errors.push_back(messages.back());
  }
};

VKAPI_ATTR VkBool32 VKAPI_CALL debug_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT type,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  static_cast<message_store*>(user)->add(severity, type, data);
  return VK_FALSE;  // never abort the call that triggered the message
}

std::string to_lower_ascii(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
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

vulkan_error::vulkan_error(const std::string& what, int vk_result) : std::runtime_error(what), result_(vk_result) {}

vk_device_choice choose_vk_device(const std::vector<std::string>& device_names, const std::string& wanted) {
  vk_device_choice choice;
  if (device_names.empty()) {
    choice.reason = "no Vulkan physical device found (is a driver such as mesa-vulkan-drivers installed?)";
    return choice;
  }
  if (wanted.empty()) {
    choice.index = 0;
    choice.reason = "first of " + std::to_string(device_names.size()) + " device(s): " + device_names[0];
    return choice;
  }
  const std::string needle = to_lower_ascii(wanted);
  for (std::size_t i = 0; i < device_names.size(); ++i) {
    if (to_lower_ascii(device_names[i]).find(needle) != std::string::npos) {
      choice.index = static_cast<int>(i);
      choice.reason = "'" + device_names[i] + "' contains '" + wanted + "'";
      return choice;
    }
  }
  std::string list;
  for (const std::string& n : device_names) list += (list.empty() ? "'" : ", '") + n + "'";
  choice.reason = "no Vulkan device name contains '" + wanted + "'; devices: " + list;
  return choice;
}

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
  // The store's address is handed to the messenger, so it lives on the heap.
  std::unique_ptr<message_store> store = std::make_unique<message_store>();
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  PFN_vkDestroyDebugUtilsMessengerEXT destroy_messenger = nullptr;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties props{};
  VkPhysicalDeviceMemoryProperties memory{};
  bool validation = false;
  bool lost = false;
  double creation_ms = 0;
  std::string name;
  std::string info;

  impl() = default;
  impl(const impl&) = delete;
  impl& operator=(const impl&) = delete;
  ~impl() {
    if (device) {
      vkDeviceWaitIdle(device);
      if (pool) vkDestroyCommandPool(device, pool, nullptr);
      vkDestroyDevice(device, nullptr);
    }
    if (messenger && destroy_messenger) destroy_messenger(instance, messenger, nullptr);
    if (instance) vkDestroyInstance(instance, nullptr);
  }

  // Host-visible, coherent memory (no flush/invalidate needed); cached preferred for read-back.
  uint32_t memory_type(uint32_t allowed) const {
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

  std::size_t error_count() const {
    std::lock_guard<std::mutex> lock(store->mutex);
    return store->errors.size();
  }

  // Throws when the layer reported an error since `before`: continuing would be undefined
  // behaviour (a layout that does not match the shader can crash the driver).
  void throw_on_new_errors(std::size_t before, const char* stage) const {
    std::lock_guard<std::mutex> lock(store->mutex);
    if (store->errors.size() <= before) return;
    throw vulkan_error(std::string("validation error during ") + stage + ": " + store->errors[before]);
  }
};

compute_runner::compute_runner(std::unique_ptr<impl> p) : impl_(std::move(p)) {}
compute_runner::~compute_runner() = default;

std::unique_ptr<compute_runner> compute_runner::create(std::string& why_not) {
  const auto t0 = clock_type::now();
  auto p = std::make_unique<impl>();
  try {
    const bool want_validation = env_or_empty("SCHLICKBRDF_VK_VALIDATION") != "0";
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    bool debug_utils = false;
    if (want_validation && has_instance_layer(kValidationLayer)) {
      layers.push_back(kValidationLayer);
      debug_utils = has_extension(instance_extensions(nullptr), VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
                    has_extension(instance_extensions(kValidationLayer), VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
      if (debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }

    VkDebugUtilsMessengerCreateInfoEXT messenger_info{};
    messenger_info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
    messenger_info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger_info.pfnUserCallback = debug_callback;
    messenger_info.pUserData = p->store.get();

    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = "schlickbrdf_vulkan_tests";
    app.applicationVersion = 1;
    app.pEngineName = "schlickbrdf";
    app.engineVersion = 1;
    app.apiVersion = VK_API_VERSION_1_1;

    VkInstanceCreateInfo ici{};
    ici.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    ici.pNext = debug_utils ? &messenger_info : nullptr;  // also catches messages of vkCreateInstance itself
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = static_cast<uint32_t>(layers.size());
    ici.ppEnabledLayerNames = layers.data();
    ici.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    ici.ppEnabledExtensionNames = extensions.data();
    VkResult r = vkCreateInstance(&ici, nullptr, &p->instance);
    if (r != VK_SUCCESS) {
      p->instance = VK_NULL_HANDLE;
      why_not = describe("vkCreateInstance", r);
      if (r == VK_ERROR_INCOMPATIBLE_DRIVER) why_not += ": no Vulkan driver (ICD) found";
      return nullptr;
    }

    if (debug_utils) {
      auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(p->instance, "vkCreateDebugUtilsMessengerEXT"));
      p->destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(p->instance, "vkDestroyDebugUtilsMessengerEXT"));
      if (!create_messenger || !p->destroy_messenger)
        throw vulkan_error("VK_EXT_debug_utils is enabled but vkCreateDebugUtilsMessengerEXT is missing");
      check(create_messenger(p->instance, &messenger_info, nullptr, &p->messenger), "vkCreateDebugUtilsMessengerEXT");
    }
    p->validation = !layers.empty() && p->messenger != VK_NULL_HANDLE;

    uint32_t count = 0;
    r = vkEnumeratePhysicalDevices(p->instance, &count, nullptr);
    if (r != VK_SUCCESS) {
      why_not = describe("vkEnumeratePhysicalDevices", r);
      return nullptr;
    }
    std::vector<VkPhysicalDevice> devices(count);
    if (count > 0) check(vkEnumeratePhysicalDevices(p->instance, &count, devices.data()), "vkEnumeratePhysicalDevices");
    devices.resize(count);
    std::vector<std::string> names;
    for (VkPhysicalDevice d : devices) {
      VkPhysicalDeviceProperties dp{};
      vkGetPhysicalDeviceProperties(d, &dp);
      names.emplace_back(dp.deviceName);
    }
    const std::string wanted = env_or_empty("SCHLICKBRDF_VK_DEVICE");
    const vk_device_choice choice = choose_vk_device(names, wanted);
    if (choice.index < 0) {
      why_not = wanted.empty() ? choice.reason : "SCHLICKBRDF_VK_DEVICE: " + choice.reason;
      return nullptr;
    }
    p->physical = devices[static_cast<std::size_t>(choice.index)];
    p->name = names[static_cast<std::size_t>(choice.index)];
    vkGetPhysicalDeviceProperties(p->physical, &p->props);
    vkGetPhysicalDeviceMemoryProperties(p->physical, &p->memory);
    if (p->props.apiVersion < VK_API_VERSION_1_1) {
      why_not = "device '" + p->name + "' supports only Vulkan " + version_string(p->props.apiVersion);
      return nullptr;
    }

    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(p->physical, &families, nullptr);
    std::vector<VkQueueFamilyProperties> qf(families);
    vkGetPhysicalDeviceQueueFamilyProperties(p->physical, &families, qf.data());
    bool found = false;
    for (uint32_t i = 0; i < families && !found; ++i) {
      if (qf[i].queueFlags & VK_QUEUE_COMPUTE_BIT) {
        p->queue_family = i;
        found = true;
      }
    }
    if (!found) {
      why_not = "device '" + p->name + "' has no compute queue";
      return nullptr;
    }

    // Device extensions: only to learn the driver name (VK_KHR_driver_properties, a query).
    uint32_t ext_count = 0;
    check(vkEnumerateDeviceExtensionProperties(p->physical, nullptr, &ext_count, nullptr),
          "vkEnumerateDeviceExtensionProperties");
    std::vector<VkExtensionProperties> device_exts(ext_count);
    check(vkEnumerateDeviceExtensionProperties(p->physical, nullptr, &ext_count, device_exts.data()),
          "vkEnumerateDeviceExtensionProperties");
    device_exts.resize(ext_count);

    // Enable the shader features parity shaders may use (double reference, 64/16-bit ints) when
    // the device has them; a shader that needs a missing one gets a validation error.
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(p->physical, &supported);
    VkPhysicalDeviceFeatures enabled{};
    enabled.shaderFloat64 = supported.shaderFloat64;
    enabled.shaderInt64 = supported.shaderInt64;
    enabled.shaderInt16 = supported.shaderInt16;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{};
    qci.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    qci.queueFamilyIndex = p->queue_family;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{};
    dci.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.pEnabledFeatures = &enabled;
    check(vkCreateDevice(p->physical, &dci, nullptr, &p->device), "vkCreateDevice");
    vkGetDeviceQueue(p->device, p->queue_family, 0, &p->queue);

    VkCommandPoolCreateInfo pci{};
    pci.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pci.queueFamilyIndex = p->queue_family;
    check(vkCreateCommandPool(p->device, &pci, nullptr, &p->pool), "vkCreateCommandPool");

    std::ostringstream info;
    info << p->name << " (" << device_type_name(p->props.deviceType) << ", Vulkan "
         << version_string(p->props.apiVersion);
    if (has_extension(device_exts, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME)) {
      VkPhysicalDeviceDriverPropertiesKHR driver{};
      driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES_KHR;
      VkPhysicalDeviceProperties2 props2{};
      props2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
      props2.pNext = &driver;
      vkGetPhysicalDeviceProperties2(p->physical, &props2);
      info << ", driver " << driver.driverName << ": " << driver.driverInfo;
    }
    info << ", driverVersion 0x" << std::hex << p->props.driverVersion << std::dec
         << ", validation " << (p->validation ? "on" : "off") << ")";
    p->info = info.str();
  } catch (const vulkan_error& e) {
    why_not = e.what();
    return nullptr;
  }
  p->creation_ms = ms_since(t0);
  return std::unique_ptr<compute_runner>(new compute_runner(std::move(p)));
}

const std::string& compute_runner::device_name() const { return impl_->name; }
const std::string& compute_runner::driver_info() const { return impl_->info; }
bool compute_runner::validation_enabled() const { return impl_->validation; }
double compute_runner::creation_ms() const { return impl_->creation_ms; }

std::vector<std::string> compute_runner::validation_messages() const {
  std::lock_guard<std::mutex> lock(impl_->store->mutex);
  return impl_->store->messages;
}

std::size_t compute_runner::validation_message_count() const {
  std::lock_guard<std::mutex> lock(impl_->store->mutex);
  return impl_->store->messages.size();
}

void compute_runner::clear_validation_messages() {
  std::lock_guard<std::mutex> lock(impl_->store->mutex);
  impl_->store->messages.clear();
}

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
  const VkPhysicalDeviceLimits& lim = d.props.limits;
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

  const std::size_t errors_before = d.error_count();
  run_objects o(d.device, d.pool);

  // Pipeline.
  auto t = clock_type::now();
  VkShaderModuleCreateInfo smci{};
  smci.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  smci.codeSize = spirv_words * sizeof(uint32_t);
  smci.pCode = spirv;
  check(vkCreateShaderModule(d.device, &smci, nullptr, &o.module), "vkCreateShaderModule");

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
  check(vkCreateDescriptorSetLayout(d.device, &dslci, nullptr, &o.set_layout), "vkCreateDescriptorSetLayout");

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
  check(vkCreatePipelineLayout(d.device, &plci, nullptr, &o.pipeline_layout), "vkCreatePipelineLayout");

  VkComputePipelineCreateInfo cpci{};
  cpci.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  cpci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  cpci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  cpci.stage.module = o.module;
  cpci.stage.pName = "main";
  cpci.layout = o.pipeline_layout;
  check(vkCreateComputePipelines(d.device, VK_NULL_HANDLE, 1, &cpci, nullptr, &o.pipeline),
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
    check(vkCreateBuffer(d.device, &bci, nullptr, &o.buffers[i]), "vkCreateBuffer");
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(d.device, o.buffers[i], &req);
    VkMemoryAllocateInfo mai{};
    mai.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    mai.allocationSize = req.size;
    mai.memoryTypeIndex = d.memory_type(req.memoryTypeBits);
    check(vkAllocateMemory(d.device, &mai, nullptr, &o.memories[i]), "vkAllocateMemory");
    check(vkBindBufferMemory(d.device, o.buffers[i], o.memories[i], 0), "vkBindBufferMemory");
    check(vkMapMemory(d.device, o.memories[i], 0, VK_WHOLE_SIZE, 0, &mapped[i]), "vkMapMemory");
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
  check(vkCreateDescriptorPool(d.device, &dpci, nullptr, &o.descriptor_pool), "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo dsai{};
  dsai.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  dsai.descriptorPool = o.descriptor_pool;
  dsai.descriptorSetCount = 1;
  dsai.pSetLayouts = &o.set_layout;
  VkDescriptorSet set = VK_NULL_HANDLE;  // freed with its pool
  check(vkAllocateDescriptorSets(d.device, &dsai, &set), "vkAllocateDescriptorSets");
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
  if (!writes.empty()) vkUpdateDescriptorSets(d.device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
  timing.upload_ms = ms_since(t);

  // Record, submit, wait. Host writes before vkQueueSubmit are visible to the device without a
  // barrier; the shader's writes need one to reach the host.
  t = clock_type::now();
  VkCommandBufferAllocateInfo cbai{};
  cbai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  cbai.commandPool = d.pool;
  cbai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cbai.commandBufferCount = 1;
  check(vkAllocateCommandBuffers(d.device, &cbai, &o.cmd), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo cbbi{};
  cbbi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  cbbi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(o.cmd, &cbbi), "vkBeginCommandBuffer");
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
  check(vkEndCommandBuffer(o.cmd), "vkEndCommandBuffer");

  VkFenceCreateInfo fci{};
  fci.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  check(vkCreateFence(d.device, &fci, nullptr, &o.fence), "vkCreateFence");
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &o.cmd;
  d.throw_on_new_errors(errors_before, "command recording");
  VkResult r = vkQueueSubmit(d.queue, 1, &si, o.fence);
  if (r == VK_ERROR_DEVICE_LOST) d.lost = true;
  check(r, "vkQueueSubmit");
  r = vkWaitForFences(d.device, 1, &o.fence, VK_TRUE, kFenceTimeoutNs);
  if (r == VK_TIMEOUT || r == VK_ERROR_DEVICE_LOST) {
    // The command buffer may still be executing: its objects must not be destroyed under it.
    d.lost = true;
    vkDeviceWaitIdle(d.device);
  }
  if (r == VK_TIMEOUT) throw vulkan_error("vkWaitForFences: the dispatch did not finish within 120 s", static_cast<int>(r));
  check(r, "vkWaitForFences");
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
