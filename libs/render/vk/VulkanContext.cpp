#include "render/vk/VulkanContext.h"

#include <cstdio>
#include <cstring>

#include "render/vk/VkCheck.h"

namespace oe::vk {
namespace {
constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasLayer(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}
}  // namespace

VkBool32 VulkanContext::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                  VkDebugUtilsMessageTypeFlagsEXT,
                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  if (severity &
      (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT))
    log->add(data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;
}

void ValidationLog::add(const char* message) {
  count_++;
  std::lock_guard lock(mutex_);
  if (messages_.size() < 100) messages_.push_back(message);
  std::fprintf(stderr, "vulkan validation: %s\n", message);
}

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

std::string ValidationLog::first() const {
  std::lock_guard lock(mutex_);
  return messages_.empty() ? "" : messages_.front();
}

std::shared_ptr<const ValidationLog> destroyContext(std::unique_ptr<VulkanContext>& context) {
  if (!context) return std::make_shared<ValidationLog>();
  std::shared_ptr<const ValidationLog> log = context->validationLog();
  context.reset();
  return log;
}

Result<std::unique_ptr<VulkanContext>> VulkanContext::create(const ContextOptions& opt) {
  std::unique_ptr<VulkanContext> c(new VulkanContext());
  try {
    uint32_t apiVersion = 0;
    if (vkEnumerateInstanceVersion(&apiVersion) != VK_SUCCESS || apiVersion < VK_API_VERSION_1_3)
      return Error{"Vulkan 1.3 is not available (install mesa-vulkan-drivers for a CPU device)"};
    std::string error = c->createInstance(opt);
    if (error.empty()) error = c->pickPhysicalDevice();
    if (error.empty()) error = c->createDevice(opt);
    if (!error.empty()) return Error{error};
  } catch (const VulkanError& e) {
    return Error{e.what()};
  }
  return c;
}

std::string VulkanContext::createInstance(const ContextOptions& opt) {
  std::vector<const char*> exts = opt.instanceExtensions;
  std::vector<const char*> layers;
  if (opt.validation) {
    if (!hasLayer(kValidationLayer))
      return "the Vulkan validation layer is not installed (package vulkan-validationlayers)";
    layers.push_back(kValidationLayer);
    exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "Outdoor Editor";
  app.apiVersion = VK_API_VERSION_1_3;
  VkDebugUtilsMessengerCreateInfoEXT dbg{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  dbg.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  dbg.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  dbg.pfnUserCallback = &VulkanContext::onMessage;
  dbg.pUserData = log_.get();  // the log outlives the context
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pNext = opt.validation ? &dbg : nullptr;  // also reports instance creation and destruction
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = uint32_t(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = uint32_t(exts.size());
  ici.ppEnabledExtensionNames = exts.data();
  VkResult r = vkCreateInstance(&ici, nullptr, &instance_);
  if (r != VK_SUCCESS) return std::string("cannot create a Vulkan instance: ") + resultName(r);
  if (opt.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create) OE_VK(create(instance_, &dbg, nullptr, &messenger_));
  }
  return {};
}

std::string VulkanContext::pickPhysicalDevice() {
  // A Vulkan 1.3 device with dynamic rendering and a graphics queue, discrete GPUs first.
  uint32_t n = 0;
  vkEnumeratePhysicalDevices(instance_, &n, nullptr);
  std::vector<VkPhysicalDevice> devices(n);
  vkEnumeratePhysicalDevices(instance_, &n, devices.data());
  int bestScore = -1;
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    if (p.apiVersion < VK_API_VERSION_1_3) continue;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    vkGetPhysicalDeviceFeatures2(d, &f2);
    if (!f13.dynamicRendering || !f13.synchronization2) continue;
    uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> qs(qn);
    vkGetPhysicalDeviceQueueFamilyProperties(d, &qn, qs.data());
    for (uint32_t i = 0; i < qn; ++i) {
      if (!(qs[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
      int score = p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU     ? 3
                  : p.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ? 2
                                                                           : 1;
      if (score > bestScore) bestScore = score, physical_ = d, queueFamily_ = i;
      break;
    }
  }
  if (!physical_) return "no Vulkan 1.3 device with dynamic rendering and a graphics queue";
  vkGetPhysicalDeviceProperties(physical_, &props_);
  VkPhysicalDeviceVulkan11Properties props11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &props11};
  vkGetPhysicalDeviceProperties2(physical_, &props2);
  subgroupArithmetic_ = (props11.subgroupSupportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0 &&
                        (props11.subgroupSupportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT) != 0;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  return {};
}

std::string VulkanContext::createDevice(const ContextOptions& opt) {
  float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = queueFamily_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(physical_, &supported);
  VkPhysicalDeviceVulkan12Features have12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &have12};
  vkGetPhysicalDeviceFeatures2(physical_, &have);
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  f12.bufferDeviceAddress = have12.bufferDeviceAddress;
  bufferDeviceAddress_ = have12.bufferDeviceAddress == VK_TRUE;
  atomic64_ =
      have12.shaderBufferInt64Atomics == VK_TRUE && have.features.shaderInt64 == VK_TRUE && opt.int64Atomics;
  f12.shaderBufferInt64Atomics = atomic64_ ? VK_TRUE : VK_FALSE;
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES, &f12};
  f13.dynamicRendering = VK_TRUE;
  f13.synchronization2 = VK_TRUE;
  f13.maintenance4 = VK_TRUE;  // core in 1.3: lets a pass ignore outputs its fragment shader does not read
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  f2.features.samplerAnisotropy = supported.samplerAnisotropy;
  f2.features.shaderInt64 = atomic64_ ? VK_TRUE : VK_FALSE;
  std::vector<const char*> devExts;
  if (opt.swapchain) devExts.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = uint32_t(devExts.size());
  dci.ppEnabledExtensionNames = devExts.data();
  VkResult r = vkCreateDevice(physical_, &dci, nullptr, &device_);
  if (r != VK_SUCCESS) return std::string("cannot create a Vulkan device: ") + resultName(r);
  vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = queueFamily_;
  OE_VK(vkCreateCommandPool(device_, &pci, nullptr, &pool_));
  return {};
}

VulkanContext::~VulkanContext() {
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

std::optional<uint32_t> VulkanContext::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags) return i;
  return std::nullopt;
}

uint32_t VulkanContext::memoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const {
  if (std::optional<uint32_t> t = findMemoryType(typeBits, flags)) return *t;
  throw VulkanError("no Vulkan memory type with the required properties");
}

void VulkanContext::submitAndWait(const std::function<void(VkCommandBuffer)>& f) const {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd;
  OE_VK(vkAllocateCommandBuffers(device_, &ai, &cmd));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  OE_VK(vkBeginCommandBuffer(cmd, &bi));
  f(cmd);
  OE_VK(vkEndCommandBuffer(cmd));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  OE_VK(vkCreateFence(device_, &fci, nullptr, &fence));
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VkResult r = vkQueueSubmit(queue_, 1, &si, fence);
  if (r == VK_SUCCESS) r = vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX);
  vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, pool_, 1, &cmd);
  if (r != VK_SUCCESS) fail(r, "vkQueueSubmit/vkWaitForFences");
}

}  // namespace oe::vk
