#include "render/passes/SceneBindings.h"

#include "render/passes/FrameUniforms.h"
#include "render/scene/GpuModels.h"
#include "render/vk/VkCheck.h"

namespace oe::render {

SceneBindings::SceneBindings(const vk::VulkanContext& ctx, vk::DeletionQueue& deletion) : ctx_(ctx) {
  createSamplers(deletion);
  createLayouts(deletion);
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2},
                                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 6}};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 2;
  dpi.poolSizeCount = 2;
  dpi.pPoolSizes = sizes;
  OE_VK(vkCreateDescriptorPool(ctx.device(), &dpi, nullptr, &pool_));
  vk::keep(deletion, ctx.device(), pool_);
}

void SceneBindings::createSamplers(vk::DeletionQueue& deletion) {
  VkDevice dev = ctx_.device();
  // Trilinear repeat for materials; a comparison sampler for the shadow and sky maps.
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  si.maxLod = VK_LOD_CLAMP_NONE;
  OE_VK(vkCreateSampler(dev, &si, nullptr, &textureSampler_));
  vk::keep(deletion, dev, textureSampler_);
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.compareEnable = VK_TRUE;
  si.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  si.maxLod = 0.0f;
  OE_VK(vkCreateSampler(dev, &si, nullptr, &shadowSampler_));
  vk::keep(deletion, dev, shadowSampler_);
}

void SceneBindings::createLayouts(vk::DeletionQueue& deletion) {
  VkDevice dev = ctx_.device();
  // Compute too: the compute rasteriser shades with the same constants, maps and textures.
  constexpr VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  VkDescriptorSetLayoutBinding b[4] = {};
  b[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | fragment, nullptr};
  for (uint32_t i = 1; i < 4; ++i)
    b[i] = {i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr};
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = 4;
  li.pBindings = b;
  OE_VK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &frameLayout_));
  vk::keep(deletion, dev, frameLayout_);
  // Set 1: the models' texture array and the impostors.
  VkDescriptorSetLayoutBinding mb[2] = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},
                                        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr}};
  li.bindingCount = 2;
  li.pBindings = mb;
  OE_VK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &modelLayout_));
  vk::keep(deletion, dev, modelLayout_);
  VkDescriptorSetLayout layouts[2] = {frameLayout_, modelLayout_};
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = 2;
  pli.pSetLayouts = layouts;
  // The depth passes' matrix, or a model draw's ModelPush.
  VkPushConstantRange push{kPushStages, 0, sizeof(ModelPush)};
  pli.pushConstantRangeCount = 1;
  pli.pPushConstantRanges = &push;
  OE_VK(vkCreatePipelineLayout(dev, &pli, nullptr, &pipelineLayout_));
  vk::keep(deletion, dev, pipelineLayout_);
}

VkDescriptorSet SceneBindings::createFrameSet(VkBuffer uniforms, VkImageView textures, VkImageView shadowMap,
                                              VkImageView skyMap) {
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkDescriptorSetAllocateInfo dai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dai.descriptorPool = pool_;
  dai.descriptorSetCount = 1;
  dai.pSetLayouts = &frameLayout_;
  OE_VK(vkAllocateDescriptorSets(ctx_.device(), &dai, &set));
  VkDescriptorBufferInfo ub{uniforms, 0, sizeof(FrameUniforms)};
  VkDescriptorImageInfo images[3] = {{textureSampler_, textures, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                                     {shadowSampler_, shadowMap, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                                     {shadowSampler_, skyMap, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
  VkWriteDescriptorSet w[4];
  for (uint32_t i = 0; i < 4; ++i) {
    w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w[i].dstSet = set;
    w[i].dstBinding = i;
    w[i].descriptorCount = 1;
    w[i].descriptorType =
        i == 0 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    if (i == 0)
      w[i].pBufferInfo = &ub;
    else
      w[i].pImageInfo = &images[i - 1];
  }
  vkUpdateDescriptorSets(ctx_.device(), 4, w, 0, nullptr);
  return set;
}

}  // namespace oe::render
