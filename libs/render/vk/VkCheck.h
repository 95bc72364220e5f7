#pragma once
// Vulkan call checking: failures throw VulkanError with the call and the result code.
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace oe::vk {

struct VulkanError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* resultName(VkResult r);

[[noreturn]] void fail(VkResult r, const char* call);

}  // namespace oe::vk

#define OE_VK(call)                                                        \
  do {                                                                     \
    VkResult oe_vk_result_ = (call);                                       \
    if (oe_vk_result_ != VK_SUCCESS) ::oe::vk::fail(oe_vk_result_, #call); \
  } while (0)
