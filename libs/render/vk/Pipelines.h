#pragma once
// Graphics pipeline creation for dynamic rendering, with the defaults this renderer uses.
#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

namespace oe::vk {

struct PipelineDesc {
  std::span<const uint32_t> vertexSpirv;
  std::span<const uint32_t> fragmentSpirv;  // empty: depth-only
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;  // UNDEFINED: no colour attachment
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
  bool depthWrite = true;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
  int32_t fragmentSpecialization = -1;   // >= 0: value of the fragment shader's constant_id 0
  int32_t fragmentSpecialization1 = -1;  // >= 0 (with the above): value of constant_id 1
  bool alphaToCoverage = false;
  bool depthBias = false;
  float depthBiasConstant = 0.0f, depthBiasSlope = 0.0f;
};

VkShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> spirv);
VkPipeline createGraphicsPipeline(VkDevice device, const PipelineDesc& desc);
// constants[i]: the value of the shader's constant_id i.
VkPipeline createComputePipeline(VkDevice device, std::span<const uint32_t> spirv, VkPipelineLayout layout,
                                 std::span<const int32_t> constants);
// specialization >= 0: the value of the shader's constant_id 0; specialization1 (>= 0, with it)
// that of constant_id 1.
VkPipeline createComputePipeline(VkDevice device, std::span<const uint32_t> spirv, VkPipelineLayout layout,
                                 int32_t specialization = -1, int32_t specialization1 = -1);

}  // namespace oe::vk
