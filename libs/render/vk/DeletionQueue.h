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

// Registers the handle's destruction by `destroy` with `queue` and returns the handle.
template <class Handle, void (*destroy)(VkDevice, Handle, const VkAllocationCallbacks*)>
Handle keepHandle(DeletionQueue& queue, VkDevice device, Handle handle) {
  queue.push([device, handle] { destroy(device, handle, nullptr); });
  return handle;
}
inline VkSampler keep(DeletionQueue& q, VkDevice d, VkSampler h) {
  return keepHandle<VkSampler, vkDestroySampler>(q, d, h);
}
inline VkDescriptorSetLayout keep(DeletionQueue& q, VkDevice d, VkDescriptorSetLayout h) {
  return keepHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>(q, d, h);
}
inline VkDescriptorPool keep(DeletionQueue& q, VkDevice d, VkDescriptorPool h) {
  return keepHandle<VkDescriptorPool, vkDestroyDescriptorPool>(q, d, h);
}
inline VkPipelineLayout keep(DeletionQueue& q, VkDevice d, VkPipelineLayout h) {
  return keepHandle<VkPipelineLayout, vkDestroyPipelineLayout>(q, d, h);
}
inline VkPipeline keep(DeletionQueue& q, VkDevice d, VkPipeline h) {
  return keepHandle<VkPipeline, vkDestroyPipeline>(q, d, h);
}
inline VkFence keep(DeletionQueue& q, VkDevice d, VkFence h) {
  return keepHandle<VkFence, vkDestroyFence>(q, d, h);
}
// A buffer or image variable that may be replaced later: whatever it holds when the queue is
// flushed is destroyed (the variable must outlive the queue's flush).
void keep(DeletionQueue& queue, const VulkanContext& ctx, Buffer& buffer);
void keep(DeletionQueue& queue, const VulkanContext& ctx, Image& image);
// Takes over a buffer that was replaced but may still be read: destroyed when the queue is flushed.
void destroyLater(DeletionQueue& queue, const VulkanContext& ctx, Buffer buffer);

}  // namespace oe::vk
