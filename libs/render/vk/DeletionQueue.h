#pragma once
// Vulkan objects registered for destruction as they are created, destroyed newest first. An owner
// keeps one queue instead of a destructor that lists its objects again; a frame slot keeps one for
// what it may still read after it was replaced (flushed once its fence has signalled).
#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

#include "render/vk/GpuResources.h"

namespace oe::vk {

class DeletionQueue {
 public:
  DeletionQueue() = default;
  ~DeletionQueue() { flush(); }
  DeletionQueue(const DeletionQueue&) = delete;
  DeletionQueue& operator=(const DeletionQueue&) = delete;

  void push(std::function<void()> destroy) { pending_.push_back(std::move(destroy)); }
  // Runs every registered destruction, newest first, and forgets them.
  void flush();
  bool empty() const { return pending_.empty(); }

 private:
  std::vector<std::function<void()>> pending_;
};

// The vkDestroy* function of each handle type keep() takes.
template <class Handle>
inline constexpr void (*kDestroy)(VkDevice, Handle, const VkAllocationCallbacks*) = nullptr;
template <>
inline constexpr auto kDestroy<VkSampler> = vkDestroySampler;
template <>
inline constexpr auto kDestroy<VkDescriptorSetLayout> = vkDestroyDescriptorSetLayout;
template <>
inline constexpr auto kDestroy<VkDescriptorPool> = vkDestroyDescriptorPool;
template <>
inline constexpr auto kDestroy<VkPipelineLayout> = vkDestroyPipelineLayout;
template <>
inline constexpr auto kDestroy<VkPipeline> = vkDestroyPipeline;
template <>
inline constexpr auto kDestroy<VkFence> = vkDestroyFence;

// Registers the handle's destruction with `queue` and returns the handle.
template <class Handle>
Handle keep(DeletionQueue& queue, VkDevice device, Handle handle) {
  static_assert(kDestroy<Handle> != nullptr, "add the handle type's vkDestroy function to kDestroy");
  queue.push([device, handle] { kDestroy<Handle>(device, handle, nullptr); });
  return handle;
}
// A buffer or image variable that may be replaced later: whatever it holds when the queue is
// flushed is destroyed (the variable must outlive the queue's flush).
void keep(DeletionQueue& queue, const VulkanContext& ctx, Buffer& buffer);
void keep(DeletionQueue& queue, const VulkanContext& ctx, Image& image);
// Takes over a buffer that was replaced but may still be read: destroyed when the queue is flushed.
void destroyLater(DeletionQueue& queue, const VulkanContext& ctx, Buffer buffer);

}  // namespace oe::vk
