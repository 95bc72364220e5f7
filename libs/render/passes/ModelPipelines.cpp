#include "render/passes/ModelPipelines.h"

#include <cstddef>

#include "render/passes/SceneBindings.h"
#include "render/vk/Pipelines.h"

namespace oe::render {
namespace {

const uint32_t kModelVert[] = {
#include "model.vert.inc"
};
const uint32_t kModelFrag[] = {
#include "model.frag.inc"
};
const uint32_t kBillboardVert[] = {
#include "billboard.vert.inc"
};
const uint32_t kBillboardFrag[] = {
#include "billboard.frag.inc"
};
const uint32_t kCutoutShadowFrag[] = {
#include "cutout_shadow.frag.inc"
};

// Per-instance attributes (binding 1): GpuInstance.
std::vector<VkVertexInputAttributeDescription> instanceAttributes() {
  return {{4, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(GpuInstance, posScale)},
          {5, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(GpuInstance, rotation)},
          {6, 1, VK_FORMAT_R32G32B32A32_UINT, offsetof(GpuInstance, extra)}};
}

// The same with a billboard's quad made in the vertex shader from the instance alone.
vk::PipelineDesc billboardDesc(vk::PipelineDesc d) {
  d.vertexSpirv = kBillboardVert;
  d.bindings = {{1, sizeof(GpuInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
  d.attributes = instanceAttributes();
  return d;
}

}  // namespace

vk::PipelineDesc modelMeshPipelineDesc(VkPipelineLayout layout) {
  vk::PipelineDesc m;
  m.vertexSpirv = kModelVert;
  m.fragmentSpirv = kModelFrag;
  m.bindings = {{0, sizeof(ModelGpuVertex), VK_VERTEX_INPUT_RATE_VERTEX},
                {1, sizeof(GpuInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
  m.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ModelGpuVertex, position)},
                  {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ModelGpuVertex, normal)},
                  {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ModelGpuVertex, uv)},
                  {3, 0, VK_FORMAT_R32_UINT, offsetof(ModelGpuVertex, card)}};
  std::vector<VkVertexInputAttributeDescription> inst = instanceAttributes();
  m.attributes.insert(m.attributes.end(), inst.begin(), inst.end());
  m.layout = layout;
  m.depthFormat = kDepthFormat;
  return m;
}

ModelPipelines createViewModelPipelines(VkDevice dev, VkPipelineLayout layout, VkFormat format,
                                        VkSampleCountFlagBits msaa, bool cheapSampling,
                                        vk::DeletionQueue& deletion) {
  vk::PipelineDesc m = modelMeshPipelineDesc(layout);
  m.colorFormat = format;
  m.samples = msaa;
  bool a2c = msaa != VK_SAMPLE_COUNT_1_BIT;
  m.fragmentSpecialization = cheapSampling ? 1 : 0;
  m.fragmentSpecialization1 = a2c ? 1 : 0;
  ModelPipelines p;
  p[size_t(DrawKind::Opaque)] = vk::keep(deletion, dev, vk::createGraphicsPipeline(dev, m));
  m.cull = VK_CULL_MODE_NONE;  // cards are seen from both sides
  m.alphaToCoverage = a2c;
  p[size_t(DrawKind::Cutout)] = vk::keep(deletion, dev, vk::createGraphicsPipeline(dev, m));
  vk::PipelineDesc b = billboardDesc(m);
  b.fragmentSpirv = kBillboardFrag;
  p[size_t(DrawKind::Billboard)] = vk::keep(deletion, dev, vk::createGraphicsPipeline(dev, b));
  return p;
}

ModelPipelines createShadowModelPipelines(VkDevice dev, VkPipelineLayout layout,
                                          vk::DeletionQueue& deletion) {
  vk::PipelineDesc sm = modelMeshPipelineDesc(layout);
  sm.fragmentSpirv = {};
  sm.cull = VK_CULL_MODE_NONE;
  sm.depthBias = true;
  sm.depthBiasConstant = 1.5f;
  sm.depthBiasSlope = 2.0f;
  ModelPipelines p;
  p[size_t(DrawKind::Opaque)] = vk::keep(deletion, dev, vk::createGraphicsPipeline(dev, sm));
  sm.fragmentSpirv = kCutoutShadowFrag;
  p[size_t(DrawKind::Cutout)] = vk::keep(deletion, dev, vk::createGraphicsPipeline(dev, sm));
  p[size_t(DrawKind::Billboard)] =
      vk::keep(deletion, dev, vk::createGraphicsPipeline(dev, billboardDesc(sm)));
  return p;
}

}  // namespace oe::render
