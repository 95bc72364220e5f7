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
