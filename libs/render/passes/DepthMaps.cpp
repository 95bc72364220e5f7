#include "render/passes/DepthMaps.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "render/passes/ModelPipelines.h"
#include "render/passes/SceneBindings.h"
#include "render/vk/Pipelines.h"

namespace oe::render {
namespace {

const uint32_t kShadowVert[] = {
#include "shadow.vert.inc"
};

}  // namespace

DepthMaps::DepthMaps(const vk::VulkanContext& ctx, VkPipelineLayout layout, uint32_t shadowMapSize,
                     vk::DeletionQueue& deletion)
    : ctx_(ctx), layout_(layout) {
  vk::ImageDesc sd;
  sd.extent = {shadowMapSize, shadowMapSize};
  sd.format = kDepthFormat;
  sd.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
             VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  sd.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  shadowMap_ = vk::createImage(ctx, sd);
  vk::keep(deletion, ctx, shadowMap_);
  sd.extent = {kSkyMapSize, kSkyMapSize};
  skyMap_ = vk::createImage(ctx, sd);
  vk::keep(deletion, ctx, skyMap_);
  clearMaps();

  vk::PipelineDesc d;
  d.vertexSpirv = kShadowVert;
  d.bindings = {{0, sizeof(MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, position)}};
  d.layout = layout;
  d.depthFormat = kDepthFormat;
  d.cull = VK_CULL_MODE_NONE;  // the terrain is closed; both faces keep thin walls shadowing
  d.depthBias = true;
  d.depthBiasConstant = 1.5f;
  d.depthBiasSlope = 2.0f;
  terrainDepth_ = vk::keep(deletion, ctx.device(), vk::createGraphicsPipeline(ctx.device(), d));
  models_ = createShadowModelPipelines(ctx.device(), layout, deletion);
}

void DepthMaps::clearMaps() {
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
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
}

void DepthMaps::begin(VkCommandBuffer cmd, const vk::Image& map, const glm::mat4& viewProj) const {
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
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, terrainDepth_);
  ModelPush push{viewProj, glm::vec4(0.0f), glm::vec4(0.0f)};
  vkCmdPushConstants(cmd, layout_, kPushStages, 0, sizeof push, &push);
}

void DepthMaps::end(VkCommandBuffer cmd, const vk::Image& map) const {
  vkCmdEndRendering(cmd);
  vk::transition(cmd, map.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

void DepthMaps::recordShadowMap(VkCommandBuffer cmd, const glm::mat4& lightViewProj,
                                std::span<const ChunkDraw> chunks, const GpuModels& models, VkBuffer stream,
                                std::span<const ModelDraw> draws) const {
  begin(cmd, shadowMap_, lightViewProj);
  drawChunks(cmd, chunks);
  recordModelDraws(cmd, layout_, models, stream, draws, models_);
  end(cmd, shadowMap_);
}

void DepthMaps::recordSkyMap(VkCommandBuffer cmd, const glm::mat4& skyViewProj,
                             std::span<const ChunkDraw> chunks) const {
  begin(cmd, skyMap_, skyViewProj);
  drawChunks(cmd, chunks);
  end(cmd, skyMap_);
}

DepthMaps::Region DepthMaps::region(const GpuTerrain& terrain, glm::vec3 eye, glm::vec3 forward,
                                    const Region& previous) {
  Region r;
  terrain.bounds(&r.lo, &r.hi);
  constexpr float kStep = kMapReach / 4.0f;
  glm::vec2 ahead(forward.x, forward.z);
  float len = glm::length(ahead);
  glm::vec2 want =
      glm::vec2(eye.x, eye.z) + (len > 0.1f ? ahead / len * (0.5f * kMapReach) : glm::vec2(0.0f));
  want = glm::round(want / kStep) * kStep;
  for (int i = 0; i < 2; ++i) {
    int axis = 2 * i;  // x, then z
    if (r.hi[axis] - r.lo[axis] <= 2.0f * kMapReach) continue;
    // Kept while the wanted centre is at most a step short of half the reach away: with its
    // rounding, the eye then stays 48 m inside the square (192 + 48 + 96 < 384).
    float c = previous.follows && std::fabs(want[i] - previous.centre[i]) <= 0.5f * kMapReach - kStep
                  ? previous.centre[i]
                  : want[i];
    r.lo[axis] = c - kMapReach, r.hi[axis] = c + kMapReach;
    r.centre[i] = c;
    r.follows = true;
  }
  return r;
}

glm::mat4 DepthMaps::lightMatrix(const GpuTerrain& terrain, const Region& region, glm::vec3 sun) {
  const glm::vec3 lo = region.lo, hi = region.hi;
  glm::vec3 centre = 0.5f * (lo + hi);
  float radius = std::max(0.5f * glm::length(hi - lo), 1.0f);
  glm::vec3 up = std::fabs(sun.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  glm::mat4 view = glm::lookAtRH(centre + sun * radius * 2.0f, centre, up);
  // Fit the orthographic rectangle to the region as seen from the sun, and its depth to the whole
  // terrain, so that what lies outside the region towards the sun still casts its shadow in.
  auto fit = [&](glm::vec3 a, glm::vec3 b, glm::vec3& mn, glm::vec3& mx) {
    mn = glm::vec3(1e30f), mx = glm::vec3(-1e30f);
    for (int i = 0; i < 8; ++i) {
      glm::vec3 corner((i & 1) ? b.x : a.x, (i & 2) ? b.y : a.y, (i & 4) ? b.z : a.z);
      glm::vec3 p = glm::vec3(view * glm::vec4(corner, 1.0f));
      mn = glm::min(mn, p), mx = glm::max(mx, p);
    }
  };
  glm::vec3 mn, mx, allMn, allMx, tlo, thi;
  fit(lo, hi, mn, mx);
  terrain.bounds(&tlo, &thi);
  fit(tlo, thi, allMn, allMx);
  mn.z = std::min(mn.z, allMn.z), mx.z = std::max(mx.z, allMx.z);
  glm::mat4 proj = glm::orthoRH_ZO(mn.x, mx.x, mn.y, mx.y, -mx.z - 1.0f, -mn.z + 1.0f);
  return proj * view;
}

glm::mat4 DepthMaps::skyMatrix(const Region& region) {
  const glm::vec3 lo = region.lo, hi = region.hi;
  glm::vec3 c = 0.5f * (lo + hi);
  glm::mat4 view =
      glm::lookAtRH(glm::vec3(c.x, hi.y + 2.0f, c.z), glm::vec3(c.x, lo.y, c.z), glm::vec3(0, 0, -1));
  float hx = 0.5f * (hi.x - lo.x) + 1.0f, hz = 0.5f * (hi.z - lo.z) + 1.0f;
  return glm::orthoRH_ZO(-hx, hx, -hz, hz, 0.0f, hi.y - lo.y + 4.0f) * view;
}

}  // namespace oe::render
