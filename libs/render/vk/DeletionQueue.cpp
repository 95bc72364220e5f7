#include "render/vk/DeletionQueue.h"

namespace oe::vk {

void DeletionQueue::flush() {
  // Newest first: an object is destroyed before the ones it was created from.
  while (!pending_.empty()) {
    std::function<void()> destroy = std::move(pending_.back());
    pending_.pop_back();
    destroy();
  }
}

VkSampler keep(DeletionQueue& q, VkDevice dev, VkSampler s) {
  q.push([dev, s] { vkDestroySampler(dev, s, nullptr); });
  return s;
}

VkDescriptorSetLayout keep(DeletionQueue& q, VkDevice dev, VkDescriptorSetLayout l) {
  q.push([dev, l] { vkDestroyDescriptorSetLayout(dev, l, nullptr); });
  return l;
}

VkDescriptorPool keep(DeletionQueue& q, VkDevice dev, VkDescriptorPool p) {
  q.push([dev, p] { vkDestroyDescriptorPool(dev, p, nullptr); });
  return p;
}

VkPipelineLayout keep(DeletionQueue& q, VkDevice dev, VkPipelineLayout l) {
  q.push([dev, l] { vkDestroyPipelineLayout(dev, l, nullptr); });
  return l;
}

VkPipeline keep(DeletionQueue& q, VkDevice dev, VkPipeline p) {
  q.push([dev, p] { vkDestroyPipeline(dev, p, nullptr); });
  return p;
}

VkFence keep(DeletionQueue& q, VkDevice dev, VkFence f) {
  q.push([dev, f] { vkDestroyFence(dev, f, nullptr); });
  return f;
}

void keep(DeletionQueue& q, const VulkanContext& ctx, Buffer& b) {
  q.push([&ctx, &b] { destroyBuffer(ctx, b); });
}

void keep(DeletionQueue& q, const VulkanContext& ctx, Image& im) {
  q.push([&ctx, &im] { destroyImage(ctx, im); });
}

void destroyLater(DeletionQueue& q, const VulkanContext& ctx, Buffer b) {
  if (b.buffer == VK_NULL_HANDLE) return;
  q.push([&ctx, b]() mutable { destroyBuffer(ctx, b); });
}

}  // namespace oe::vk
