#include "render/passes/PipelineBackend.h"

#include "render/passes/ModelPipelines.h"
#include "render/vk/Pipelines.h"

namespace oe::render {
namespace {

const uint32_t kTerrainVert[] = {
#include "terrain.vert.inc"
};
const uint32_t kTerrainFrag[] = {
#include "terrain.frag.inc"
};
const uint32_t kSkyVert[] = {
#include "sky.vert.inc"
};
const uint32_t kSkyFrag[] = {
#include "sky.frag.inc"
};

}  // namespace

PipelineBackend::PipelineBackend(const vk::VulkanContext& ctx, const SceneBindings& bindings,
                                 const RendererOptions& options)
    : ctx_(ctx), layout_(bindings.pipelineLayout()), format_(options.targetFormat), msaa_(options.msaa) {
  createPipelines(options);
}

PipelineBackend::~PipelineBackend() {
  vk::destroyImage(ctx_, msaaColor_);
  vk::destroyImage(ctx_, depth_);
}

void PipelineBackend::createPipelines(const RendererOptions& o) {
  VkDevice dev = ctx_.device();
  vk::PipelineDesc terrain;
  terrain.vertexSpirv = kTerrainVert;
  terrain.fragmentSpirv = kTerrainFrag;
  terrain.bindings = {{0, sizeof(MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  terrain.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, position)},
                        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, normal)},
                        {2, 0, VK_FORMAT_R32_UINT, offsetof(MeshVertex, material)}};
  terrain.layout = layout_;
  terrain.colorFormat = o.targetFormat;
  terrain.depthFormat = kDepthFormat;
  terrain.samples = o.msaa;
  terrain.fragmentSpecialization = o.cheapSampling ? 1 : 0;
  terrain_ = vk::keep(pipelines_, dev, vk::createGraphicsPipeline(dev, terrain));
  terrain.fragmentSpecialization1 = 1;  // kFades
  terrainFading_ = vk::keep(pipelines_, dev, vk::createGraphicsPipeline(dev, terrain));

  vk::PipelineDesc sky;
  sky.vertexSpirv = kSkyVert;
  sky.fragmentSpirv = kSkyFrag;
  sky.layout = layout_;
  sky.colorFormat = o.targetFormat;
  sky.depthFormat = kDepthFormat;
  sky.samples = o.msaa;
  sky.cull = VK_CULL_MODE_NONE;
  sky.depthWrite = false;
  sky.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;  // only where no terrain was drawn
  sky_ = vk::keep(pipelines_, dev, vk::createGraphicsPipeline(dev, sky));
  models_ = createViewModelPipelines(dev, layout_, o.targetFormat, o.msaa, o.cheapSampling, pipelines_);
}

void PipelineBackend::resize(VkExtent2D e) {
  vk::destroyImage(ctx_, msaaColor_);
  vk::destroyImage(ctx_, depth_);
  vk::ImageDesc c;
  c.extent = e;
  c.format = format_;
  c.samples = msaa_;
  c.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
  if (msaa_ != VK_SAMPLE_COUNT_1_BIT) msaaColor_ = vk::createImage(ctx_, c);  // else draw into the target
  vk::ImageDesc d = c;
  d.format = kDepthFormat;
  d.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
  d.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  depth_ = vk::createImage(ctx_, d);
}

void PipelineBackend::beginRendering(VkCommandBuffer cmd, const TargetImage& ti, VkExtent2D e) {
  bool msaa = msaaColor_.image != VK_NULL_HANDLE;
  if (msaa)
    vk::transition(cmd, msaaColor_.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  vk::transition(cmd, depth_.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  vk::transition(cmd, ti.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  ca.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // the sky covers every pixel the terrain does not
  if (msaa) {
    ca.imageView = msaaColor_.view;
    ca.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    ca.resolveImageView = ti.view;
    ca.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  } else {
    ca.imageView = ti.view;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  }
  VkRenderingAttachmentInfo da = vk::clearedDepthAttachment(depth_.view, VK_ATTACHMENT_STORE_OP_DONT_CARE);
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, e};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &ca;
  ri.pDepthAttachment = &da;
  vkCmdBeginRendering(cmd, &ri);
  vk::setViewportAndScissor(cmd, e);
}

void PipelineBackend::record(const SceneFrame& f) {
  beginRendering(f.cmd, f.target, f.extent);
  whole_.clear(), fading_.clear();
  for (const ChunkDraw& d : f.chunks) (d.fade == glm::vec2(0.0f, 1.0f) ? whole_ : fading_).push_back(d);
  vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, terrain_);
  drawChunks(f.cmd, whole_);
  if (!fading_.empty()) {
    vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, terrainFading_);
    drawChunks(f.cmd, fading_, layout_);
  }
  recordModelDraws(f.cmd, layout_, f.models, f.stream, f.draws.viewDraws(), models_);
  vkCmdBindPipeline(f.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, sky_);
  vkCmdDraw(f.cmd, 3, 1, 0, 0);
  vkCmdEndRendering(f.cmd);
}

}  // namespace oe::render
