#include "render/Renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <glm/common.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "render/passes/FrameUniforms.h"
#include "render/scene/TerrainTextures.h"
#include "render/vk/Pipelines.h"
#include "render/vk/VkCheck.h"

namespace oe::render {
namespace {

const uint32_t kTerrainVert[] = {
#include "terrain.vert.inc"
};
const uint32_t kTerrainFrag[] = {
#include "terrain.frag.inc"
};
const uint32_t kShadowVert[] = {
#include "shadow.vert.inc"
};
const uint32_t kSkyVert[] = {
#include "sky.vert.inc"
};
const uint32_t kSkyFrag[] = {
#include "sky.frag.inc"
};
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

constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

}  // namespace

RendererOptions RendererOptions::forDevice(const vk::VulkanContext& ctx, VkFormat targetFormat) {
  RendererOptions o;
  o.targetFormat = targetFormat;
  if (ctx.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) {
    o.msaa = VK_SAMPLE_COUNT_1_BIT;
    o.cheapSampling = true;
    o.lodDistance = 90.0f;
    o.shadowMapSize = 1024;  // 4 MiB instead of 16: shadow lookups stay in the CPU's caches
    o.impostorDistance = 60.0f;
    o.detailDistance = 15.0f;
    o.grassDistance = 55.0f;
    o.modelDistance = 300.0f;
  }
  // The compute rasteriser is opt-in until its current form has been timed on a GPU (see
  // bench/RESULTS.md); the graphics pipeline is the measured default.
  if (const char* r = std::getenv("OE_RASTER")) {
    if (std::strcmp(r, "pipeline") == 0) o.computeRaster = false;
    if (std::strcmp(r, "compute") == 0) o.computeRaster = ctx.computeRasterSupported();
  }
  if (const char* r = std::getenv("OE_RASTER_SHADE"))
    o.computeShadeInResolve = std::strcmp(r, "resolve") == 0;
  if (o.computeRaster) o.msaa = VK_SAMPLE_COUNT_1_BIT;
  return o;
}

glm::vec3 Renderer::sunDirection(float az, float el) {
  float a = glm::radians(az), e = glm::radians(el);
  return glm::normalize(glm::vec3(std::sin(a) * std::cos(e), std::sin(e), -std::cos(a) * std::cos(e)));
}

Renderer::Renderer(const vk::VulkanContext& ctx, const RendererOptions& opt)
    : ctx_(ctx), opt_(opt), terrain_(ctx) {
  VkDevice dev = ctx.device();
  // Samplers: trilinear repeat for materials; comparison sampler for the shadow map.
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  si.maxLod = VK_LOD_CLAMP_NONE;
  OE_VK(vkCreateSampler(dev, &si, nullptr, &textureSampler_));
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.compareEnable = VK_TRUE;
  si.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  si.maxLod = 0.0f;
  OE_VK(vkCreateSampler(dev, &si, nullptr, &shadowSampler_));

  VkDescriptorSetLayoutBinding b[4] = {};
  // Compute too: the compute rasteriser shades with the same constants, maps and textures.
  constexpr VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  b[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | fragment, nullptr};
  b[1] = {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr};
  b[2] = {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr};
  b[3] = {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr};
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = 4;
  li.pBindings = b;
  OE_VK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &setLayout_));
  // Set 1: the models' texture array and the impostors.
  VkDescriptorSetLayoutBinding mb[2] = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr},
                                        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, fragment, nullptr}};
  li.bindingCount = 2;
  li.pBindings = mb;
  OE_VK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &modelSetLayout_));
  VkDescriptorSetLayout layouts[2] = {setLayout_, modelSetLayout_};
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = 2;
  pli.pSetLayouts = layouts;
  // The depth passes' matrix, or a model draw's ModelPush.
  VkPushConstantRange push{kPushStages, 0, sizeof(ModelPush)};
  pli.pushConstantRangeCount = 1;
  pli.pPushConstantRanges = &push;
  OE_VK(vkCreatePipelineLayout(dev, &pli, nullptr, &pipelineLayout_));
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2},
                                   {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 6}};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 2;
  dpi.poolSizeCount = 2;
  dpi.pPoolSizes = sizes;
  OE_VK(vkCreateDescriptorPool(dev, &dpi, nullptr, &descriptorPool_));

  // Pipelines.
  vk::PipelineDesc terrain;
  terrain.vertexSpirv = kTerrainVert;
  terrain.fragmentSpirv = kTerrainFrag;
  terrain.bindings = {{0, sizeof(MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  terrain.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, position)},
                        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, normal)},
                        {2, 0, VK_FORMAT_R32_UINT, offsetof(MeshVertex, material)}};
  terrain.layout = pipelineLayout_;
  terrain.colorFormat = opt.targetFormat;
  terrain.depthFormat = kDepthFormat;
  terrain.samples = opt.msaa;
  terrain.fragmentSpecialization = opt.cheapSampling ? 1 : 0;
  terrainPipeline_ = vk::createGraphicsPipeline(dev, terrain);

  vk::PipelineDesc shadow;
  shadow.vertexSpirv = kShadowVert;
  shadow.bindings = terrain.bindings;
  shadow.attributes = {terrain.attributes[0]};
  shadow.layout = pipelineLayout_;
  shadow.depthFormat = kDepthFormat;
  shadow.cull = VK_CULL_MODE_NONE;  // the terrain is closed; both faces keep thin walls shadowing
  shadow.depthBias = true;
  shadow.depthBiasConstant = 1.5f;
  shadow.depthBiasSlope = 2.0f;
  shadowPipeline_ = vk::createGraphicsPipeline(dev, shadow);

  vk::PipelineDesc sky;
  sky.vertexSpirv = kSkyVert;
  sky.fragmentSpirv = kSkyFrag;
  sky.layout = pipelineLayout_;
  sky.colorFormat = opt.targetFormat;
  sky.depthFormat = kDepthFormat;
  sky.samples = opt.msaa;
  sky.cull = VK_CULL_MODE_NONE;
  sky.depthWrite = false;
  sky.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;  // only where no terrain was drawn
  skyPipeline_ = vk::createGraphicsPipeline(dev, sky);

  // Shadow map and material textures.
  vk::ImageDesc sd;
  sd.extent = {opt.shadowMapSize, opt.shadowMapSize};
  sd.format = kDepthFormat;
  sd.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
             VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  sd.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  shadowMap_ = vk::createImage(ctx, sd);
  sd.extent = {kSkyMapSize, kSkyMapSize};
  skyMap_ = vk::createImage(ctx, sd);
  uploadTextures();

  for (Frame& f : frames_) {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = ctx.commandPool();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    OE_VK(vkAllocateCommandBuffers(dev, &ai, &f.cmd));
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    OE_VK(vkCreateFence(dev, &fi, nullptr, &f.fence));
    f.uniforms = vk::createStreamBuffer(ctx, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    VkDescriptorSetAllocateInfo dai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dai.descriptorPool = descriptorPool_;
    dai.descriptorSetCount = 1;
    dai.pSetLayouts = &setLayout_;
    OE_VK(vkAllocateDescriptorSets(dev, &dai, &f.set));
    VkDescriptorBufferInfo ub{f.uniforms.buffer, 0, sizeof(FrameUniforms)};
    VkDescriptorImageInfo tex{textureSampler_, textures_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo sh{shadowSampler_, shadowMap_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo sk{shadowSampler_, skyMap_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet w[4] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                 {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                 {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                 {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
    for (uint32_t i = 0; i < 4; ++i) {
      w[i].dstSet = f.set;
      w[i].dstBinding = i;
      w[i].descriptorCount = 1;
      w[i].descriptorType =
          i == 0 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    }
    w[0].pBufferInfo = &ub;
    w[1].pImageInfo = &tex;
    w[2].pImageInfo = &sh;
    w[3].pImageInfo = &sk;
    vkUpdateDescriptorSets(dev, 4, w, 0, nullptr);
  }
  models_ =
      std::make_unique<GpuModels>(ctx, modelSetLayout_, pipelineLayout_, frames_[0].set, textureSampler_);
  createModelPipelines();
  if (opt_.computeRaster)
    raster_ = std::make_unique<ComputeRaster>(
        ctx, setLayout_, modelSetLayout_, opt.targetFormat,
        ComputeRaster::Options{opt.computeScale, opt.computeShadeInResolve, opt.computeSmoothEdges});
}

void Renderer::createModelPipelines() {
  VkDevice dev = ctx_.device();
  vk::PipelineDesc m;
  m.vertexSpirv = kModelVert;
  m.fragmentSpirv = kModelFrag;
  m.bindings = {{0, sizeof(ModelGpuVertex), VK_VERTEX_INPUT_RATE_VERTEX},
                {1, sizeof(GpuInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
  std::vector<VkVertexInputAttributeDescription> inst = {
      {4, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(GpuInstance, posScale)},
      {5, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(GpuInstance, rotation)},
      {6, 1, VK_FORMAT_R32G32B32A32_UINT, offsetof(GpuInstance, extra)}};
  m.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ModelGpuVertex, position)},
                  {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ModelGpuVertex, normal)},
                  {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ModelGpuVertex, uv)},
                  {3, 0, VK_FORMAT_R32_UINT, offsetof(ModelGpuVertex, card)}};
  m.attributes.insert(m.attributes.end(), inst.begin(), inst.end());
  m.layout = pipelineLayout_;
  m.colorFormat = opt_.targetFormat;
  m.depthFormat = kDepthFormat;
  m.samples = opt_.msaa;
  bool a2c = opt_.msaa != VK_SAMPLE_COUNT_1_BIT;
  m.fragmentSpecialization = opt_.cheapSampling ? 1 : 0;
  m.fragmentSpecialization1 = a2c ? 1 : 0;
  modelOpaque_ = vk::createGraphicsPipeline(dev, m);
  m.cull = VK_CULL_MODE_NONE;  // cards are seen from both sides
  m.alphaToCoverage = a2c;
  modelCutout_ = vk::createGraphicsPipeline(dev, m);

  vk::PipelineDesc b = m;
  b.vertexSpirv = kBillboardVert;
  b.fragmentSpirv = kBillboardFrag;
  b.bindings = {{1, sizeof(GpuInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
  b.attributes = inst;
  billboard_ = vk::createGraphicsPipeline(dev, b);

  // Shadow map: depth only; cutouts and billboards keep their alpha test.
  vk::PipelineDesc sm = m;
  sm.fragmentSpirv = {};
  sm.colorFormat = VK_FORMAT_UNDEFINED;
  sm.samples = VK_SAMPLE_COUNT_1_BIT;
  sm.alphaToCoverage = false;
  sm.fragmentSpecialization = sm.fragmentSpecialization1 = -1;
  sm.cull = VK_CULL_MODE_NONE;
  sm.depthBias = true;
  sm.depthBiasConstant = 1.5f;
  sm.depthBiasSlope = 2.0f;
  shadowModel_ = vk::createGraphicsPipeline(dev, sm);
  sm.fragmentSpirv = kCutoutShadowFrag;
  shadowCutout_ = vk::createGraphicsPipeline(dev, sm);
  vk::PipelineDesc sb = sm;
  sb.vertexSpirv = kBillboardVert;
  sb.bindings = b.bindings;
  sb.attributes = inst;
  shadowBillboard_ = vk::createGraphicsPipeline(dev, sb);
}

Renderer::~Renderer() {
  VkDevice dev = ctx_.device();
  vkDeviceWaitIdle(dev);
  raster_.reset();
  terrain_.clear();
  models_.reset();
  for (Frame& f : frames_) {
    vkDestroyFence(dev, f.fence, nullptr);
    vkFreeCommandBuffers(dev, ctx_.commandPool(), 1, &f.cmd);
    vk::destroyBuffer(ctx_, f.uniforms);
    vk::destroyBuffer(ctx_, f.stream);
  }
  for (VkPipeline p : {modelOpaque_, modelCutout_, billboard_, shadowModel_, shadowCutout_, shadowBillboard_})
    vkDestroyPipeline(dev, p, nullptr);
  vkDestroyDescriptorSetLayout(dev, modelSetLayout_, nullptr);
  destroyTargets();
  vk::destroyImage(ctx_, textures_);
  vk::destroyImage(ctx_, shadowMap_);
  vk::destroyImage(ctx_, skyMap_);
  vkDestroyPipeline(dev, terrainPipeline_, nullptr);
  vkDestroyPipeline(dev, shadowPipeline_, nullptr);
  vkDestroyPipeline(dev, skyPipeline_, nullptr);
  vkDestroyPipelineLayout(dev, pipelineLayout_, nullptr);
  vkDestroyDescriptorPool(dev, descriptorPool_, nullptr);
  vkDestroyDescriptorSetLayout(dev, setLayout_, nullptr);
  vkDestroySampler(dev, textureSampler_, nullptr);
  vkDestroySampler(dev, shadowSampler_, nullptr);
}

void Renderer::uploadTextures() {
  TextureArray t = makeTerrainTextures(opt_.textureSize);
  std::vector<glm::vec3> mean = meanAlbedo(t);
  for (size_t layer = 0; layer < mean.size() && layer < 16; ++layer)
    materialAverage_[layer] = glm::vec4(mean[layer], 1.0f);
  vk::ImageDesc d;
  d.extent = {uint32_t(t.size), uint32_t(t.size)};
  d.format = VK_FORMAT_R8G8B8A8_SRGB;
  d.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  d.mipLevels = uint32_t(t.mipLevels);
  d.layers = uint32_t(t.layers);
  textures_ = vk::createImage(ctx_, d);
  VkDeviceSize total = 0;
  for (auto& m : t.mips) total += m.size();
  vk::Buffer staging = vk::createBuffer(ctx_, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize off = 0;
  for (int level = 0; level < t.mipLevels; ++level) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped) + off, t.mips[size_t(level)].data(),
                t.mips[size_t(level)].size());
    VkBufferImageCopy r{};
    r.bufferOffset = off;
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, uint32_t(level), 0, uint32_t(t.layers)};
    uint32_t s = uint32_t(t.size >> level);
    r.imageExtent = {s, s, 1};
    regions.push_back(r);
    off += t.mips[size_t(level)].size();
  }
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    vk::transition(cmd, textures_.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, d.mipLevels, d.layers);
    vkCmdCopyBufferToImage(cmd, staging.buffer, textures_.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
    vk::transition(cmd, textures_.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, d.mipLevels, d.layers);
    // The shadow map starts cleared to "no occluder" so frames without shadows can sample it.
    for (VkImage im : {shadowMap_.image, skyMap_.image}) {
      vk::transition(cmd, im, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
      VkClearDepthStencilValue one{1.0f, 0};
      VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
      vkCmdClearDepthStencilImage(cmd, im, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &one, 1, &range);
      vk::transition(cmd, im, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
  });
  vk::destroyBuffer(ctx_, staging);
}

void Renderer::createTargets(VkExtent2D e) {
  destroyTargets();
  targetExtent_ = e;
  if (raster_) return;  // it keeps its own buffers
  vk::ImageDesc c;
  c.extent = e;
  c.format = opt_.targetFormat;
  c.samples = opt_.msaa;
  c.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
  if (opt_.msaa != VK_SAMPLE_COUNT_1_BIT) msaaColor_ = vk::createImage(ctx_, c);  // else draw into the target
  vk::ImageDesc d = c;
  d.format = kDepthFormat;
  d.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
  d.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  depth_ = vk::createImage(ctx_, d);
}

void Renderer::destroyTargets() {
  vk::destroyImage(ctx_, msaaColor_);
  vk::destroyImage(ctx_, depth_);
  targetExtent_ = {0, 0};
}

void Renderer::waitIdle() const {
  vkDeviceWaitIdle(ctx_.device());
}

void Renderer::updateChunks(const World& world, const TerrainMesh& mesh,
                            std::span<const ChunkCoord> changed) {
  if (changed.empty()) return;
  for (Frame& f : frames_) OE_VK(vkWaitForFences(ctx_.device(), 1, &f.fence, VK_TRUE, UINT64_MAX));
  terrain_.update(world, mesh, changed, hasEye_ ? &lastEye_ : nullptr, opt_.lodDistance * 0.8f);
  shadowDirty_ = skyDirty_ = true;
}

void Renderer::updateInstances(const InstanceSet& set, ModelLibrary& library,
                               const std::set<uint32_t>& changed) {
  if (changed.empty()) return;
  for (Frame& f : frames_) OE_VK(vkWaitForFences(ctx_.device(), 1, &f.fence, VK_TRUE, UINT64_MAX));
  models_->uploadTypes(library, changed);
  models_->updateInstances(set, library.catalog(), changed);
  shadowDirty_ = true;
}

Image8 Renderer::modelThumbnail(ModelLibrary& library, uint32_t type, uint32_t size) {
  waitIdle();  // uploading a type replaces the model buffers frames in flight may read
  return models_->renderThumbnail(library, type, size);
}

void Renderer::clearModels() {
  waitIdle();
  models_->clearInstances();
  models_->clearTypes();
  shadowDirty_ = true;
}

void Renderer::clearInstances() {
  waitIdle();
  models_->clearInstances();
  shadowDirty_ = true;
}

void Renderer::prepareModelDraws(const Frustum& frustum, glm::vec3 eye, const glm::mat4& viewProj,
                                 bool shadowPass, const glm::mat4& lightViewProj) {
  stream_.clear();
  mainDraws_.clear();
  shadowDraws_.clear();
  const auto& types = models_->types();
  for (const GpuModelType& g : types) {
    if (!g.uploaded || g.instances.empty()) continue;
    bool isBillboard = g.billboard.has_value();
    // Shadow casters: every instance but grass and flowers; trees through their impostor turned to
    // the sun (a silhouette of the tree), the rest through their meshes.
    if (shadowPass && !isBillboard) {
      uint32_t first = uint32_t(stream_.size());
      stream_.insert(stream_.end(), g.instances.begin(), g.instances.end());
      uint32_t n = uint32_t(g.instances.size());
      if (g.impostor) {
        ModelPush p{lightViewProj, glm::vec4(g.impostorLayer, 0, 0, 0),
                    glm::vec4(flags::kImpostor + flags::kShadowPass, g.impostorSize, float(kImpostorViews))};
        shadowDraws_.push_back({shadowBillboard_, p, 6, 0, 0, false, n, first});
      } else {
        for (const GpuPart& part : g.parts) {
          ModelPush p{lightViewProj, glm::vec4(part.layer, g.leafCutoff, 0, 0),
                      glm::vec4(flags::kShadowPass + (part.cutout ? flags::kCutout : 0.0f), 0, 0, 0)};
          shadowDraws_.push_back({part.cutout ? shadowCutout_ : shadowModel_, p, part.indexCount,
                                  part.firstIndex, part.vertexOffset, true, n, first});
        }
      }
    }
    float end = isBillboard ? opt_.grassDistance : g.impostor ? opt_.impostorDistance : opt_.modelDistance;
    float start = end * (isBillboard ? 0.7f : 0.8f);
    bool midLevel = g.impostor && !g.lodParts.empty() && opt_.detailDistance < start;
    float detailEnd = midLevel ? opt_.detailDistance : end, detailStart = 0.8f * detailEnd;
    // Visible cells nearest first, so the depth test rejects hidden foliage before it is shaded.
    visibleCells_.clear();
    for (const InstanceCell& cell : g.cells) {
      if (!frustum.intersectsBox(cell.lo, cell.hi)) continue;
      float dNear = glm::length(glm::clamp(eye, cell.lo, cell.hi) - eye);
      glm::vec3 farCorner =
          glm::mix(cell.lo, cell.hi, glm::vec3(glm::lessThan(eye, 0.5f * (cell.lo + cell.hi))));
      visibleCells_.push_back(
          {dNear, glm::length(farCorner - eye), &cell, frustum.containsBox(cell.lo, cell.hi)});
    }
    std::sort(visibleCells_.begin(), visibleCells_.end(),
              [](const auto& x, const auto& y) { return x.dNear < y.dNear; });
    // The visible instances at distances in (lo, hi): whole cells where they lie inside the range
    // and the frustum, one by one elsewhere (beyond a limit the shaders' fades hide them anyway).
    float radius = std::max(glm::length(g.boundsMin), glm::length(g.boundsMax));
    if (g.billboard) radius = std::max(radius, glm::length(glm::vec2(0.5f * g.billboard->x, g.billboard->y)));
    auto collect = [&](float lo, float hi, std::vector<GpuInstance>& out) {
      out.clear();
      for (const VisibleCell& vc : visibleCells_) {
        if (vc.dFar <= lo || vc.dNear >= hi) continue;
        const GpuInstance* first = g.instances.data() + vc.cell->first;
        const GpuInstance* last = first + vc.cell->count;
        bool inRange = vc.dNear >= lo && vc.dFar <= hi;
        if (inRange && vc.inside) {
          out.insert(out.end(), first, last);
          continue;
        }
        for (const GpuInstance* i = first; i != last; ++i) {
          glm::vec3 p(i->posScale);
          if (!inRange) {
            float d = glm::length(p - eye);
            if (d <= lo || d >= hi) continue;
          }
          if (vc.inside || frustum.intersectsSphere(p, radius * i->posScale.w)) out.push_back(*i);
        }
      }
    };
    auto emit = [&](const std::vector<GpuInstance>& list) {
      uint32_t first = uint32_t(stream_.size());
      stream_.insert(stream_.end(), list.begin(), list.end());
      return first;
    };
    auto meshDraws = [&](const std::vector<GpuPart>& parts, size_t triangles, uint32_t first, uint32_t n,
                         glm::vec2 fadeOut, std::optional<glm::vec2> fadeIn) {
      for (const GpuPart& part : parts) {
        float f = (part.cutout ? flags::kCutout : 0.0f) + (fadeIn ? flags::kFadeIn : 0.0f);
        glm::vec2 in = fadeIn.value_or(glm::vec2(0.0f));
        ModelPush p{viewProj, glm::vec4(part.layer, g.leafCutoff, fadeOut.x, fadeOut.y),
                    glm::vec4(f, in.x, in.y, 0)};
        mainDraws_.push_back({part.cutout ? modelCutout_ : modelOpaque_, p, part.indexCount, part.firstIndex,
                              part.vertexOffset, true, n, first, part.firstCluster});
      }
      stats_.instancesDrawn += n;
      stats_.modelTriangles += size_t(n) * triangles;
    };
    collect(-1.0f, detailEnd, listNear_);
    if (!listNear_.empty()) {
      uint32_t first = emit(listNear_), n = uint32_t(listNear_.size());
      if (isBillboard) {
        ModelPush p{viewProj, glm::vec4(g.billboardLayer, 0, start, end),
                    glm::vec4(flags::kCutout + flags::kFadeOut, *g.billboard, 0)};
        mainDraws_.push_back({billboard_, p, 6, 0, 0, false, n, first});
        stats_.billboardsDrawn += n;
      } else {
        meshDraws(g.parts, g.triangles, first, n, {detailStart, detailEnd}, std::nullopt);
      }
    }
    if (midLevel) {
      collect(detailStart, end, listMid_);
      if (!listMid_.empty())
        meshDraws(g.lodParts, g.lodTriangles, emit(listMid_), uint32_t(listMid_.size()), {start, end},
                  glm::vec2(detailStart, detailEnd));
    }
    if (g.impostor) {
      collect(start, 1e30f, listFar_);
      if (!listFar_.empty()) {
        uint32_t first = emit(listFar_), n = uint32_t(listFar_.size());
        ModelPush p{viewProj, glm::vec4(g.impostorLayer, 0, start, end),
                    glm::vec4(flags::kImpostor + flags::kCutout, g.impostorSize, float(kImpostorViews))};
        mainDraws_.push_back({billboard_, p, 6, 0, 0, false, n, first});
        stats_.impostorsDrawn += n;
      }
    }
  }
  stats_.modelDrawCalls = mainDraws_.size();
}

void Renderer::streamInstances(Frame& f) {
  VkDeviceSize bytes = stream_.size() * sizeof(GpuInstance);
  if (bytes == 0) return;
  if (f.stream.size < bytes) {
    vk::destroyBuffer(ctx_, f.stream);  // this frame's fence was waited for: the GPU is done with it
    f.stream = vk::createStreamBuffer(ctx_, std::max<VkDeviceSize>(bytes + bytes / 2, VkDeviceSize(1) << 16),
                                      VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  }
  std::memcpy(f.stream.mapped, stream_.data(), size_t(bytes));
}

void Renderer::recordModelDraws(VkCommandBuffer cmd, const Frame& f, const std::vector<ModelDraw>& draws) {
  if (draws.empty()) return;
  VkBuffer vbs[2] = {models_->vertexBuffer(), f.stream.buffer};
  VkDeviceSize offs[2] = {0, 0};
  if (vbs[0] != VK_NULL_HANDLE) {
    vkCmdBindVertexBuffers(cmd, 0, 2, vbs, offs);
    vkCmdBindIndexBuffer(cmd, models_->indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
  } else {
    vkCmdBindVertexBuffers(cmd, 1, 1, &vbs[1], offs);
  }
  VkPipeline bound = VK_NULL_HANDLE;
  for (const ModelDraw& d : draws) {
    if (d.pipeline != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = d.pipeline);
    vkCmdPushConstants(cmd, pipelineLayout_, kPushStages, 0, sizeof(ModelPush), &d.push);
    if (d.indexed)
      vkCmdDrawIndexed(cmd, d.count, d.instances, d.firstIndex, d.vertexOffset, d.firstInstance);
    else
      vkCmdDraw(cmd, d.count, d.instances, 0, d.firstInstance);
  }
}

void Renderer::clearChunks() {
  waitIdle();
  terrain_.clear();
  shadowDirty_ = skyDirty_ = true;
}

glm::mat4 Renderer::lightMatrix(glm::vec3 sun) const {
  glm::vec3 lo, hi;
  terrain_.bounds(&lo, &hi);
  glm::vec3 centre = 0.5f * (lo + hi);
  float radius = std::max(0.5f * glm::length(hi - lo), 1.0f);
  glm::vec3 up = std::fabs(sun.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  glm::mat4 view = glm::lookAtRH(centre + sun * radius * 2.0f, centre, up);
  // Fit the orthographic box to the terrain's bounds as seen from the sun.
  glm::vec3 mn(1e30f), mx(-1e30f);
  for (int i = 0; i < 8; ++i) {
    glm::vec3 corner((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    glm::vec3 p = glm::vec3(view * glm::vec4(corner, 1.0f));
    mn = glm::min(mn, p), mx = glm::max(mx, p);
  }
  glm::mat4 proj = glm::orthoRH_ZO(mn.x, mx.x, mn.y, mx.y, -mx.z - 1.0f, -mn.z + 1.0f);
  return proj * view;
}

void Renderer::renderDepthMap(VkCommandBuffer cmd, const vk::Image& map, const glm::mat4& viewProj) {
  VkExtent2D e = map.desc.extent;
  vk::transition(cmd, map.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo da = vk::clearedDepthAttachment(map.view, VK_ATTACHMENT_STORE_OP_STORE);
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, e};
  ri.layerCount = 1;
  ri.pDepthAttachment = &da;
  vkCmdBeginRendering(cmd, &ri);
  vk::setViewportAndScissor(cmd, e);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, shadowPipeline_);
  ModelPush push{viewProj, glm::vec4(0.0f), glm::vec4(0.0f)};
  vkCmdPushConstants(cmd, pipelineLayout_, kPushStages, 0, sizeof push, &push);
  drawChunks(cmd, nullptr, nullptr);
  if (&map == &shadowMap_) recordModelDraws(cmd, frames_[frameIndex_], shadowDraws_);
  vkCmdEndRendering(cmd);
  vk::transition(cmd, map.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

glm::mat4 Renderer::skyMatrix() const {
  glm::vec3 lo, hi;
  terrain_.bounds(&lo, &hi);
  glm::vec3 c = 0.5f * (lo + hi);
  glm::mat4 view =
      glm::lookAtRH(glm::vec3(c.x, hi.y + 2.0f, c.z), glm::vec3(c.x, lo.y, c.z), glm::vec3(0, 0, -1));
  float hx = 0.5f * (hi.x - lo.x) + 1.0f, hz = 0.5f * (hi.z - lo.z) + 1.0f;
  return glm::orthoRH_ZO(-hx, hx, -hz, hz, 0.0f, hi.y - lo.y + 4.0f) * view;
}

void Renderer::selectChunks(const Frustum* cull, const glm::vec3* eye) {
  // Visible chunks, nearest first, so the depth test rejects hidden fragments before shading them.
  drawList_.clear();
  for (auto& [c, g] : terrain_.chunks()) {
    if (cull && (!cull->intersectsBox(g.lo, g.hi) || (eye && facesAwayFrom(g, *eye)))) {
      stats_.chunksCulled++;
      continue;
    }
    // Distance from the eye to the nearest point of the chunk's box.
    float d = eye ? glm::length(glm::clamp(*eye, g.lo, g.hi) - *eye) : 0.0f;
    drawList_.push_back({d, &g, eye && d > opt_.lodDistance && g.lodIndexCount > 0});
  }
  if (eye)
    std::sort(drawList_.begin(), drawList_.end(),
              [](const ChunkDraw& a, const ChunkDraw& b) { return a.distance < b.distance; });
  if (cull)
    for (const ChunkDraw& d : drawList_) {
      stats_.chunksDrawn++;
      stats_.chunksSimplified += d.simplified ? 1 : 0;
      stats_.trianglesDrawn += (d.simplified ? d.chunk->lodIndexCount : d.chunk->indexCount) / 3;
    }
}

void Renderer::drawChunks(VkCommandBuffer cmd, const Frustum* cull, const glm::vec3* eye) {
  selectChunks(cull, eye);
  for (const ChunkDraw& d : drawList_) {
    const GpuChunk& g = *d.chunk;
    VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &g.buffer.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, g.buffer.buffer, d.simplified ? g.lodIndexOffset : g.indexOffset,
                         VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, d.simplified ? g.lodIndexCount : g.indexCount, 1, 0, 0, 0);
  }
}

void Renderer::listComputeWork() {
  rasterLists_.clear();
  for (const ChunkDraw& d : drawList_) {
    const GpuChunk& g = *d.chunk;
    VkDeviceSize indices = d.simplified ? g.lodIndexOffset : g.indexOffset;
    rasterLists_.addTerrain(g.buffer.address, g.buffer.address + indices,
                            (d.simplified ? g.lodIndexCount : g.indexCount) / 3);
  }
  // Nearest first, in phases that each hide what lies behind them from the next: the terrain and
  // the full-detail meshes nearer than the first distance, those in each band up to the next, the
  // remaining full-detail meshes, then the rest.
  std::vector<float> phaseEnds = opt_.computePhaseMetres;
  phaseEnds.push_back(1e30f);
  auto fullDetail = [](const ModelDraw& d) {
    return d.indexed && (int(d.push.shape.x) & int(flags::kFadeIn)) == 0;
  };
  float nearer = 0.0f;
  for (float farther : phaseEnds) {
    auto inBand = [&](uint32_t i) {
      float d = glm::distance(glm::vec3(stream_[i].posScale), lastEye_);
      return d >= nearer && d < farther;
    };
    for (const ModelDraw& d : mainDraws_)
      if (fullDetail(d))
        rasterLists_.addModels(d.push, d.indexed, d.count, d.firstIndex, d.vertexOffset, d.instances,
                               d.firstInstance, d.firstCluster, inBand);
    rasterLists_.endPhase();
    nearer = farther;
  }
  for (const ModelDraw& d : mainDraws_)
    if (!fullDetail(d))
      rasterLists_.addModels(d.push, d.indexed, d.count, d.firstIndex, d.vertexOffset, d.instances,
                             d.firstInstance, d.firstCluster);
}

void Renderer::recordPipelineFrame(VkCommandBuffer cmd, const Frame& f, const TargetImage& ti, VkExtent2D e,
                                   const Frustum& frustum, glm::vec3 eye) {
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
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, terrainPipeline_);
  drawChunks(cmd, &frustum, &eye);
  recordModelDraws(cmd, f, mainDraws_);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, skyPipeline_);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

bool Renderer::render(const FrameParams& p, RenderTarget& target, const Overlay& overlay) {
  Frame& f = frames_[frameIndex_];
  VkDevice dev = ctx_.device();
  OE_VK(vkWaitForFences(dev, 1, &f.fence, VK_TRUE, UINT64_MAX));
  auto cpuStart = std::chrono::steady_clock::now();
  TargetImage ti;
  if (!target.acquire(frameIndex_, ti)) return false;
  VkExtent2D e = target.extent();
  if (e.width != targetExtent_.width || e.height != targetExtent_.height) {
    for (Frame& other : frames_) OE_VK(vkWaitForFences(dev, 1, &other.fence, VK_TRUE, UINT64_MAX));
    createTargets(e);
  }
  stats_ = {};

  glm::vec3 sun = sunDirection(p.sunAzimuthDegrees, p.sunElevationDegrees);
  bool renderShadow = p.shadows && (shadowDirty_ || glm::length(sun - shadowSun_) > 1e-5f);
  FrameUniforms u{};
  Camera cam = p.camera;
  cam.aspect = float(e.width) / float(e.height);
  lastEye_ = cam.position;
  hasEye_ = true;
  u.viewProj = cam.viewProjection();
  u.invViewProj = glm::inverse(u.viewProj);
  u.lightViewProj = lightMatrix(sun);
  u.skyViewProj = skyMatrix();
  u.cameraPos = glm::vec4(cam.position, 1.0f);
  u.sunDir = glm::vec4(sun, p.shadows ? 1.0f : 0.0f);
  float warm = std::clamp(p.sunElevationDegrees / 30.0f, 0.0f, 1.0f);
  u.sunColor = glm::vec4(glm::mix(glm::vec3(1.9f, 1.1f, 0.6f), glm::vec3(2.2f, 2.05f, 1.85f), warm), 1.0f);
  u.skyZenith = glm::vec4(0.16f, 0.32f, 0.75f, 1.0f);
  u.skyHorizon = glm::vec4(0.62f, 0.74f, 0.90f, 1.0f);
  u.groundColor = glm::vec4(0.28f, 0.25f, 0.20f, 1.0f);
  u.fog = glm::vec4(0.0016f, 0.0f, 1.0f, 0.0f);
  u.brush = p.brush.value_or(glm::vec4(0.0f));
  u.brushColor = glm::vec4(0.9f, 0.05f, 0.03f, 0.35f);  // linear display colour after tone mapping
  // Normal offset covers the simplified meshes of distant chunks (up to 0.5 voxel off the surface).
  u.shadowParams = glm::vec4(1.0f / float(opt_.shadowMapSize), 0.9f, 0.0f, 1.0f / float(kSkyMapSize));
  for (int i = 0; i < kMaterialLayers; ++i) {
    u.materialScale[i] = glm::vec4(materialTiling(MaterialId(i)), 0, 0, 0);
    u.materialAverage[i] = materialAverage_[i];
  }
  std::memcpy(f.uniforms.mapped, &u, sizeof u);
  Frustum frustum(u.viewProj);
  prepareModelDraws(frustum, cam.position, u.viewProj, renderShadow, u.lightViewProj);
  streamInstances(f);

  OE_VK(vkResetFences(dev, 1, &f.fence));
  OE_VK(vkResetCommandBuffer(f.cmd, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  OE_VK(vkBeginCommandBuffer(f.cmd, &bi));
  VkCommandBuffer cmd = f.cmd;
  VkDescriptorSet sets[2] = {f.set, models_->set()};
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 2, sets, 0, nullptr);

  if (renderShadow || skyDirty_) {
    // Both frames in flight sample these maps: wait for the other one before overwriting them.
    Frame& other = frames_[frameIndex_ ^ 1];
    OE_VK(vkWaitForFences(dev, 1, &other.fence, VK_TRUE, UINT64_MAX));
  }
  if (renderShadow) {
    renderDepthMap(cmd, shadowMap_, u.lightViewProj);
    shadowDirty_ = false;
    shadowSun_ = sun;
    stats_.shadowMapRendered = true;
  }
  if (skyDirty_) {
    renderDepthMap(cmd, skyMap_, u.skyViewProj);
    skyDirty_ = false;
  }

  if (raster_) {
    selectChunks(&frustum, &cam.position);
    listComputeWork();
    float footprint = 2.0f * std::tan(glm::radians(cam.fovYDegrees) * 0.5f) / float(e.height);
    raster_->record(cmd, frameIndex_, e, rasterLists_, f.set, models_->set(), f.stream.buffer,
                    models_->vertexBuffer(), models_->indexBuffer(), models_->clusterBuffer(), footprint);
    raster_->resolve(cmd, frameIndex_, ti.image, e);
  } else {
    recordPipelineFrame(cmd, f, ti, e, frustum, cam.position);
  }
  if (overlay) overlay(cmd, ti, e);
  vk::transition(cmd, ti.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 ti.finalLayout);
  OE_VK(vkEndCommandBuffer(cmd));

  VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSubmitInfo s{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  s.waitSemaphoreCount = ti.waitBeforeWriting ? 1 : 0;
  s.pWaitSemaphores = &ti.waitBeforeWriting;
  s.pWaitDstStageMask = &waitStage;
  s.commandBufferCount = 1;
  s.pCommandBuffers = &cmd;
  s.signalSemaphoreCount = ti.signalWhenDone ? 1 : 0;
  s.pSignalSemaphores = &ti.signalWhenDone;
  OE_VK(vkQueueSubmit(ctx_.queue(), 1, &s, f.fence));
  stats_.cpuMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpuStart).count();
  target.finish(ti);
  frameIndex_ ^= 1;
  return true;
}

}  // namespace oe::render
