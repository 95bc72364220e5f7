#include "render/vk/Pipelines.h"

#include <vector>

#include "render/vk/VkCheck.h"

namespace oe::vk {

VkShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> spirv) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = spirv.size_bytes();
  ci.pCode = spirv.data();
  VkShaderModule m;
  OE_VK(vkCreateShaderModule(device, &ci, nullptr, &m));
  return m;
}

VkPipeline createGraphicsPipeline(VkDevice device, const PipelineDesc& d) {
  VkShaderModule vs = createShaderModule(device, d.vertexSpirv);
  VkShaderModule fs = d.fragmentSpirv.empty() ? VK_NULL_HANDLE : createShaderModule(device, d.fragmentSpirv);
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vs;
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fs;
  stages[1].pName = "main";
  VkSpecializationMapEntry entries[2] = {{0, 0, sizeof(int32_t)}, {1, sizeof(int32_t), sizeof(int32_t)}};
  int32_t values[2] = {d.fragmentSpecialization, d.fragmentSpecialization1};
  VkSpecializationInfo spec{d.fragmentSpecialization1 >= 0 ? 2u : 1u, entries, sizeof values, values};
  if (d.fragmentSpecialization >= 0) stages[1].pSpecializationInfo = &spec;

  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = uint32_t(d.bindings.size());
  vi.pVertexBindingDescriptions = d.bindings.data();
  vi.vertexAttributeDescriptionCount = uint32_t(d.attributes.size());
  vi.pVertexAttributeDescriptions = d.attributes.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = d.cull;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  rs.depthBiasEnable = d.depthBias;
  rs.depthBiasConstantFactor = d.depthBiasConstant;
  rs.depthBiasSlopeFactor = d.depthBiasSlope;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = d.samples;
  ms.alphaToCoverageEnable = d.alphaToCoverage ? VK_TRUE : VK_FALSE;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = d.depthWrite;
  ds.depthCompareOp = d.depthCompare;
  VkPipelineColorBlendAttachmentState att{};
  att.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                       VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  bool color = d.colorFormat != VK_FORMAT_UNDEFINED;
  cb.attachmentCount = color ? 1 : 0;
  cb.pAttachments = &att;
  VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dy.dynamicStateCount = 2;
  dy.pDynamicStates = dyn;
  VkPipelineRenderingCreateInfo ri{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  ri.colorAttachmentCount = color ? 1 : 0;
  ri.pColorAttachmentFormats = &d.colorFormat;
  ri.depthAttachmentFormat = d.depthFormat;

  VkGraphicsPipelineCreateInfo pi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &ri};
  pi.stageCount = fs ? 2 : 1;
  pi.pStages = stages;
  pi.pVertexInputState = &vi;
  pi.pInputAssemblyState = &ia;
  pi.pViewportState = &vp;
  pi.pRasterizationState = &rs;
  pi.pMultisampleState = &ms;
  pi.pDepthStencilState = &ds;
  pi.pColorBlendState = &cb;
  pi.pDynamicState = &dy;
  pi.layout = d.layout;
  VkPipeline p;
  VkResult r = vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &pi, nullptr, &p);
  vkDestroyShaderModule(device, vs, nullptr);
  if (fs) vkDestroyShaderModule(device, fs, nullptr);
  if (r != VK_SUCCESS) fail(r, "vkCreateGraphicsPipelines");
  return p;
}

VkPipeline createComputePipeline(VkDevice device, std::span<const uint32_t> spirv, VkPipelineLayout layout,
                                 std::span<const int32_t> constants) {
  VkShaderModule m = createShaderModule(device, spirv);
  std::vector<VkSpecializationMapEntry> entries;
  for (uint32_t i = 0; i < constants.size(); ++i)
    entries.push_back({i, uint32_t(i * sizeof(int32_t)), sizeof(int32_t)});
  VkSpecializationInfo spec{uint32_t(entries.size()), entries.data(), constants.size_bytes(),
                            constants.data()};
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = m;
  ci.stage.pName = "main";
  if (!constants.empty()) ci.stage.pSpecializationInfo = &spec;
  ci.layout = layout;
  VkPipeline p;
  VkResult r = vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &ci, nullptr, &p);
  vkDestroyShaderModule(device, m, nullptr);
  if (r != VK_SUCCESS) fail(r, "vkCreateComputePipelines");
  return p;
}

VkPipeline createComputePipeline(VkDevice device, std::span<const uint32_t> spirv, VkPipelineLayout layout,
                                 int32_t specialization, int32_t specialization1) {
  int32_t values[2] = {specialization, specialization1};
  size_t n = specialization < 0 ? 0 : specialization1 < 0 ? 1 : 2;
  return createComputePipeline(device, spirv, layout, std::span<const int32_t>(values, n));
}

}  // namespace oe::vk
