#pragma once
// Instance, device, queue and command pool; optional Khronos validation with a message counter.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/util/Result.h"

namespace oe::vk {

// Validation messages of warning or error severity (thread-safe). It outlives the context that
// fills it: the layer reports leaked objects while the device and instance are destroyed, so a
// leak check reads the log after destroyContext.
class ValidationLog {
 public:
  void add(const char* message);
  size_t count() const { return count_.load(); }
  std::vector<std::string> messages() const;  // the first 100
  std::string first() const;                  // "" when there is none

 private:
  std::atomic<size_t> count_{0};
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

struct ContextOptions {
  bool validation = false;                      // enable VK_LAYER_KHRONOS_validation
  std::vector<const char*> instanceExtensions;  // e.g. from glfwGetRequiredInstanceExtensions
  bool swapchain = false;                       // enable VK_KHR_swapchain on the device
  // Use 64-bit buffer atomics where the device has them; off, the compute rasteriser takes its
  // other path (a depth pass and an id pass), as on devices without them.
  bool int64Atomics = true;
};

class VulkanContext {
 public:
  // Fails with a message when no Vulkan 1.3 device with a graphics queue exists, or the validation
  // layer was asked for and is not installed.
  static Result<std::unique_ptr<VulkanContext>> create(const ContextOptions& options);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  VkCommandPool commandPool() const { return pool_; }
  const VkPhysicalDeviceProperties& properties() const { return props_; }
  std::string deviceName() const { return props_.deviceName; }
  // Buffer device addresses are on (Vulkan 1.2 feature): shaders can read any buffer made with
  // VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT (the compute rasteriser reads chunk meshes so).
  bool bufferDeviceAddress() const { return bufferDeviceAddress_; }
  // What the compute rasteriser needs: buffer device addresses, and subgroup arithmetic in
  // compute shaders (its tile pass steps a subgroup through rows together).
  bool computeRasterSupported() const { return bufferDeviceAddress_ && subgroupArithmetic_; }
  // 64-bit integer atomics on storage buffers are on (the compute rasteriser keeps depth and
  // fragment id in one word). ContextOptions::int64Atomics turns them off.
  bool bufferInt64Atomics() const { return atomic64_; }

  // A memory type index with all of `flags` among `typeBits`; throws if there is none.
  uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const;
  std::optional<uint32_t> findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const;
  // Records f into a one-time command buffer, submits it and waits for it.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& f) const;

  // Validation messages seen so far. Leaks are reported only when the context is destroyed: to
  // check for them, keep this pointer, destroy the context, then read it (or use destroyContext).
  std::shared_ptr<const ValidationLog> validationLog() const { return log_; }

 private:
  VulkanContext() = default;
  // The steps of create(); each returns an error message, empty on success.
  std::string createInstance(const ContextOptions& options);
  std::string pickPhysicalDevice();
  std::string createDevice(const ContextOptions& options);
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT*, void*);
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  bool bufferDeviceAddress_ = false, atomic64_ = false, subgroupArithmetic_ = false;
  VkPhysicalDeviceProperties props_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  std::shared_ptr<ValidationLog> log_ = std::make_shared<ValidationLog>();
};

// Destroys the context (every object made on it must be gone) and returns its validation log,
// complete with the leaked-object reports of vkDestroyDevice and vkDestroyInstance.
std::shared_ptr<const ValidationLog> destroyContext(std::unique_ptr<VulkanContext>& context);

}  // namespace oe::vk
