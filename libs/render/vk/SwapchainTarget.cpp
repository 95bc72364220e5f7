#include "render/vk/SwapchainTarget.h"

#include <algorithm>

#include "render/vk/VkCheck.h"

namespace oe::render {

VkFormat SwapchainTarget::chooseFormat(const vk::VulkanContext& ctx, VkSurfaceKHR surface) {
  uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice(), surface, &n, formats.data());
  for (VkFormat want : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB})
    for (auto& f : formats)
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return want;
  throw vk::VulkanError("the window surface offers no 8-bit sRGB format");
}

SwapchainTarget::SwapchainTarget(const vk::VulkanContext& ctx, VkSurfaceKHR surface, VkExtent2D extent,
                                 bool vsync)
    : ctx_(ctx), surface_(surface), vsync_(vsync) {
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (VkSemaphore& s : acquired_) OE_VK(vkCreateSemaphore(ctx.device(), &si, nullptr, &s));
  create(extent);
}

SwapchainTarget::~SwapchainTarget() {
  vkDeviceWaitIdle(ctx_.device());
  destroy();
  for (VkSemaphore s : acquired_) vkDestroySemaphore(ctx_.device(), s, nullptr);
}

void SwapchainTarget::create(VkExtent2D want) {
  VkDevice dev = ctx_.device();
  VkSurfaceCapabilitiesKHR caps;
  OE_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physicalDevice(), surface_, &caps));
  format_ = chooseFormat(ctx_, surface_);
  if (caps.currentExtent.width != UINT32_MAX) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(want.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(want.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  uint32_t count = std::max(caps.minImageCount + 1, 3u);
  if (caps.maxImageCount) count = std::min(count, caps.maxImageCount);
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;  // always available: vsync
  if (!vsync_) {
    uint32_t n = 0;
    vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physicalDevice(), surface_, &n, nullptr);
    std::vector<VkPresentModeKHR> modes(n);
    vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physicalDevice(), surface_, &n, modes.data());
    for (VkPresentModeKHR m : modes)
      if (m == VK_PRESENT_MODE_MAILBOX_KHR ||
          (m == VK_PRESENT_MODE_IMMEDIATE_KHR && mode == VK_PRESENT_MODE_FIFO_KHR))
        mode = m;
  }
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = surface_;
  ci.minImageCount = count;
  ci.imageFormat = format_;
  ci.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  ci.imageExtent = extent_;
  ci.imageArrayLayers = 1;
  // Transfer destination where offered (nearly everywhere): the compute rasteriser copies its frame in.
  ci.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                  (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  acceptsCopies_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  ci.presentMode = mode;
  ci.clipped = VK_TRUE;
  VkBool32 supported = VK_FALSE;
  OE_VK(
      vkGetPhysicalDeviceSurfaceSupportKHR(ctx_.physicalDevice(), ctx_.queueFamily(), surface_, &supported));
  if (!supported) throw vk::VulkanError("the graphics queue cannot present to this window");
  OE_VK(vkCreateSwapchainKHR(dev, &ci, nullptr, &swapchain_));
  uint32_t n = 0;
  vkGetSwapchainImagesKHR(dev, swapchain_, &n, nullptr);
  images_.resize(n);
  vkGetSwapchainImagesKHR(dev, swapchain_, &n, images_.data());
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (VkImage im : images_) {
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = im;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format_;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView v;
    OE_VK(vkCreateImageView(dev, &vi, nullptr, &v));
    views_.push_back(v);
    VkSemaphore s;
    OE_VK(vkCreateSemaphore(dev, &si, nullptr, &s));
    rendered_.push_back(s);
  }
  outOfDate_ = false;
}

void SwapchainTarget::destroy() {
  VkDevice dev = ctx_.device();
  for (VkImageView v : views_) vkDestroyImageView(dev, v, nullptr);
  for (VkSemaphore s : rendered_) vkDestroySemaphore(dev, s, nullptr);
  views_.clear();
  rendered_.clear();
  images_.clear();
  if (swapchain_) vkDestroySwapchainKHR(dev, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

void SwapchainTarget::recreate(VkExtent2D extent) {
  vkDeviceWaitIdle(ctx_.device());
  destroy();
  // A fresh acquire semaphore per slot: an out-of-date acquire may have left one pending.
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (VkSemaphore& s : acquired_) {
    vkDestroySemaphore(ctx_.device(), s, nullptr);
    OE_VK(vkCreateSemaphore(ctx_.device(), &si, nullptr, &s));
  }
  create(extent);
}

bool SwapchainTarget::acquire(uint32_t slot, TargetImage& out) {
  if (outOfDate_ || extent_.width == 0 || extent_.height == 0) return false;
  VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, acquired_[slot & 1],
                                     VK_NULL_HANDLE, &current_);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    outOfDate_ = true;
    return false;
  }
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) vk::fail(r, "vkAcquireNextImageKHR");
  out = {};
  out.image = images_[current_];
  out.view = views_[current_];
  out.waitBeforeWriting = acquired_[slot & 1];
  out.signalWhenDone = rendered_[current_];
  out.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  return true;
}

void SwapchainTarget::finish(const TargetImage& image) {
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &image.signalWhenDone;
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain_;
  pi.pImageIndices = &current_;
  VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
    outOfDate_ = true;
  else if (r != VK_SUCCESS)
    vk::fail(r, "vkQueuePresentKHR");
}

}  // namespace oe::render
