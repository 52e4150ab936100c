// See vulkan_context.hpp.
#include "vulkan_context.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>

namespace schlickbrdf::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

std::string to_lower_ascii(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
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

std::vector<VkExtensionProperties> device_extensions(VkPhysicalDevice d) {
  uint32_t n = 0;
  vk_check(vkEnumerateDeviceExtensionProperties(d, nullptr, &n, nullptr), "vkEnumerateDeviceExtensionProperties");
  std::vector<VkExtensionProperties> v(n);
  vk_check(vkEnumerateDeviceExtensionProperties(d, nullptr, &n, v.data()), "vkEnumerateDeviceExtensionProperties");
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

// The layer only with a messenger to hear it: without VK_EXT_debug_utils its reports would go
// to stdout, where no test and no --strict looks.
bool validation_wanted_and_installed() {
  if (env_or_empty("SCHLICKBRDF_VK_VALIDATION") == "0" || !has_instance_layer(kValidationLayer)) return false;
  return has_extension(instance_extensions(nullptr), VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
         has_extension(instance_extensions(kValidationLayer), VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
}

// vkEnumerateInstanceVersion is itself Vulkan 1.1: a 1.0 loader does not have it.
bool loader_has_vulkan_1_1() {
  auto enumerate_version = reinterpret_cast<PFN_vkEnumerateInstanceVersion>(
      vkGetInstanceProcAddr(VK_NULL_HANDLE, "vkEnumerateInstanceVersion"));
  uint32_t api = 0;
  return enumerate_version && enumerate_version(&api) == VK_SUCCESS && api >= VK_API_VERSION_1_1;
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
  uint32_t n = 0;
  vk_check(vkEnumeratePhysicalDevices(instance, &n, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(n);
  if (n > 0) vk_check(vkEnumeratePhysicalDevices(instance, &n, devices.data()), "vkEnumeratePhysicalDevices");
  devices.resize(n);
  return devices;
}

// The first queue family of d that has needs.queue_flags (and presents to needs.present_to), or -1.
int find_queue_family(VkPhysicalDevice d, const device_needs& needs) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(d, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(d, &n, families.data());
  for (uint32_t f = 0; f < n; ++f) {
    if ((families[f].queueFlags & needs.queue_flags) != needs.queue_flags) continue;
    if (needs.present_to) {
      VkBool32 present = VK_FALSE;
      if (vkGetPhysicalDeviceSurfaceSupportKHR(d, f, needs.present_to, &present) != VK_SUCCESS || !present) continue;
    }
    return static_cast<int>(f);
  }
  return -1;
}

// "graphics and presentation to the window", for the message when no device fits.
std::string describe(const device_needs& needs) {
  std::string s;
  if (needs.queue_flags & VK_QUEUE_GRAPHICS_BIT) s = "graphics";
  if (needs.queue_flags & VK_QUEUE_COMPUTE_BIT) s += s.empty() ? "compute" : " and compute";
  if (s.empty()) s = "a queue";
  if (needs.present_to) s += " and presentation to the window";
  return s;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
  return list;
}

std::string describe_device(VkPhysicalDevice d, const VkPhysicalDeviceProperties& props, bool validation) {
  std::ostringstream s;
  s << props.deviceName << " (" << device_type_name(props.deviceType) << ", Vulkan " << version_string(props.apiVersion);
  // The driver's name through VK_KHR_driver_properties, a query only: it need not be enabled.
  if (has_extension(device_extensions(d), VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME)) {
    VkPhysicalDeviceDriverPropertiesKHR driver{};
    driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES_KHR;
    VkPhysicalDeviceProperties2 props2{};
    props2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    props2.pNext = &driver;
    vkGetPhysicalDeviceProperties2(d, &props2);
    s << ", driver " << driver.driverName << ": " << driver.driverInfo;
  }
  s << ", driverVersion 0x" << std::hex << props.driverVersion << std::dec << ", validation "
    << (validation ? "on" : "off") << ")";
  return s.str();
}

}  // namespace

const char* vk_result_name(VkResult r) {
  switch (r) {
    case VK_SUCCESS: return "VK_SUCCESS";
    case VK_NOT_READY: return "VK_NOT_READY";
    case VK_TIMEOUT: return "VK_TIMEOUT";
    case VK_INCOMPLETE: return "VK_INCOMPLETE";
    case VK_SUBOPTIMAL_KHR: return "VK_SUBOPTIMAL_KHR";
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
    case VK_ERROR_SURFACE_LOST_KHR: return "VK_ERROR_SURFACE_LOST_KHR";
    case VK_ERROR_NATIVE_WINDOW_IN_USE_KHR: return "VK_ERROR_NATIVE_WINDOW_IN_USE_KHR";
    case VK_ERROR_OUT_OF_DATE_KHR: return "VK_ERROR_OUT_OF_DATE_KHR";
    case VK_ERROR_INVALID_SHADER_NV: return "VK_ERROR_INVALID_SHADER_NV";
    default: return "VkResult";
  }
}

void vk_check(VkResult r, const char* call) {
  if (r == VK_SUCCESS) return;
  std::ostringstream s;
  s << call << " failed: " << vk_result_name(r) << " (" << static_cast<int>(r) << ")";
  throw vulkan_error(s.str(), static_cast<int>(r));
}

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
  choice.reason = "no Vulkan device name contains '" + wanted + "'; devices: " + quoted_list(device_names);
  return choice;
}

// What the messenger reports; the callback may run on any thread.
struct vulkan_context::message_store {
  mutable std::mutex mutex;
  bool print = false;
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
    if (print) std::fprintf(stderr, "vulkan %s\n", messages.back().c_str());
  }

  static VKAPI_ATTR VkBool32 VKAPI_CALL callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT type,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    static_cast<message_store*>(user)->add(severity, type, data);
    return VK_FALSE;  // never abort the call that triggered the message
  }
};

vulkan_context::vulkan_context() : messages_(std::make_unique<message_store>()) {}

vulkan_context::~vulkan_context() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

void vulkan_context::create_instance(const char* app_name, const std::vector<const char*>& extensions,
                                     bool print_messages) {
  if (instance_) throw vulkan_error("create_instance: the instance exists already");
  if (!loader_has_vulkan_1_1())
    throw no_device_error("no Vulkan 1.1 loader (install libvulkan1 and a driver such as mesa-vulkan-drivers)");

  const bool validation = validation_wanted_and_installed();
  std::vector<const char*> exts = extensions;
  std::vector<const char*> layers;
  if (validation) {
    layers.push_back(kValidationLayer);
    exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  messages_->print = print_messages;

  VkDebugUtilsMessengerCreateInfoEXT messenger{};
  messenger.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  messenger.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger.pfnUserCallback = &message_store::callback;
  messenger.pUserData = messages_.get();

  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = app_name;
  app.applicationVersion = 1;
  app.pEngineName = "schlickbrdf";
  app.engineVersion = 1;
  app.apiVersion = VK_API_VERSION_1_1;

  VkInstanceCreateInfo ci{};
  ci.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  ci.pNext = validation ? &messenger : nullptr;  // also reports vkCreateInstance itself
  ci.pApplicationInfo = &app;
  ci.enabledLayerCount = static_cast<uint32_t>(layers.size());
  ci.ppEnabledLayerNames = layers.data();
  ci.enabledExtensionCount = static_cast<uint32_t>(exts.size());
  ci.ppEnabledExtensionNames = exts.data();
  const VkResult r = vkCreateInstance(&ci, nullptr, &instance_);
  if (r != VK_SUCCESS) instance_ = VK_NULL_HANDLE;  // undefined after a failure
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
    throw no_device_error(std::string("vkCreateInstance: ") + vk_result_name(r) +
                          " (no Vulkan driver; install mesa-vulkan-drivers for lavapipe)");
  vk_check(r, "vkCreateInstance");

  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw vulkan_error("VK_EXT_debug_utils is enabled but vkCreateDebugUtilsMessengerEXT is missing");
    vk_check(create(instance_, &messenger, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
  }
}

void vulkan_context::create_device(const device_needs& needs) {
  if (!instance_) throw vulkan_error("create_device: no instance (call create_instance first)");
  if (device_) throw vulkan_error("create_device: the device exists already");
  const std::vector<VkPhysicalDevice> devices = physical_devices(instance_);
  if (devices.empty()) throw no_device_error("no Vulkan physical device (install mesa-vulkan-drivers for lavapipe)");

  // The devices that can do what is asked, in loader order; SCHLICKBRDF_VK_DEVICE picks among them.
  std::vector<VkPhysicalDevice> fitting;
  std::vector<uint32_t> families;
  std::vector<std::string> names, all_names;
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p{};
    vkGetPhysicalDeviceProperties(d, &p);
    all_names.emplace_back(p.deviceName);
    const int family = p.apiVersion >= VK_API_VERSION_1_1 ? find_queue_family(d, needs) : -1;
    if (family < 0) continue;
    fitting.push_back(d);
    families.push_back(static_cast<uint32_t>(family));
    names.emplace_back(p.deviceName);
  }
  if (fitting.empty())
    throw no_device_error("no Vulkan 1.1 device with " + describe(needs) + " (devices: " + quoted_list(all_names) + ")");
  const std::string wanted = env_or_empty("SCHLICKBRDF_VK_DEVICE");
  const vk_device_choice choice = choose_vk_device(names, wanted);
  if (choice.index < 0) throw no_device_error("SCHLICKBRDF_VK_DEVICE: " + choice.reason);
  const auto chosen = static_cast<std::size_t>(choice.index);
  physical_ = fitting[chosen];
  family_ = families[chosen];
  name_ = names[chosen];
  vkGetPhysicalDeviceProperties(physical_, &props_);
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  description_ = describe_device(physical_, props_, validation_enabled());

  // The shader features the parity shaders may use (double reference, 64/16-bit ints), when the
  // device has them; a shader that needs a missing one gets a validation error.
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(physical_, &supported);
  VkPhysicalDeviceFeatures enabled{};
  enabled.shaderFloat64 = supported.shaderFloat64;
  enabled.shaderInt64 = supported.shaderInt64;
  enabled.shaderInt16 = supported.shaderInt16;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{};
  qci.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  qci.queueFamilyIndex = family_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  const char* swapchain_ext = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  VkDeviceCreateInfo dci{};
  dci.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.pEnabledFeatures = &enabled;
  if (needs.present_to) {
    dci.enabledExtensionCount = 1;
    dci.ppEnabledExtensionNames = &swapchain_ext;
  }
  vk_check(vkCreateDevice(physical_, &dci, nullptr, &device_), "vkCreateDevice");
  vkGetDeviceQueue(device_, family_, 0, &queue_);

  // Short-lived buffers (one dispatch or upload each) and the viewer's one buffer re-recorded
  // every frame.
  VkCommandPoolCreateInfo pci{};
  pci.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT | VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = family_;
  vk_check(vkCreateCommandPool(device_, &pci, nullptr, &pool_), "vkCreateCommandPool");
}

std::vector<std::string> vulkan_context::validation_messages() const {
  std::lock_guard<std::mutex> lock(messages_->mutex);
  return messages_->messages;
}

std::size_t vulkan_context::validation_message_count() const {
  std::lock_guard<std::mutex> lock(messages_->mutex);
  return messages_->messages.size();
}

void vulkan_context::clear_validation_messages() {
  std::lock_guard<std::mutex> lock(messages_->mutex);
  messages_->messages.clear();
}

std::size_t vulkan_context::validation_error_count() const {
  std::lock_guard<std::mutex> lock(messages_->mutex);
  return messages_->errors.size();
}

std::string vulkan_context::validation_error(std::size_t index) const {
  std::lock_guard<std::mutex> lock(messages_->mutex);
  return index < messages_->errors.size() ? messages_->errors[index] : std::string();
}

}  // namespace schlickbrdf::gpu
