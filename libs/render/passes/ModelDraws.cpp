#include "render/passes/ModelDraws.h"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "render/passes/SceneBindings.h"

namespace oe::render {

void ModelDrawLists::prepare(std::span<const GpuModelType> types, const Frustum& frustum, glm::vec3 eye,
                             const glm::mat4& viewProj, const glm::mat4* lightViewProj,
                             const RendererOptions& options, FrameStats& stats) {
  frustum_ = &frustum;
  eye_ = eye;
  viewProj_ = viewProj;
  stream_.clear();
  view_.clear();
  shadow_.clear();
  for (const GpuModelType& g : types) {
    if (!g.uploaded || g.instances.empty()) continue;
    if (lightViewProj && !g.billboard) addShadowCasters(g, *lightViewProj);
    addViewDraws(g, viewProj, options, stats);
  }
  stats.modelDrawCalls = view_.size();
}

void ModelDrawLists::addShadowCasters(const GpuModelType& g, const glm::mat4& lightViewProj) {
  // Every instance but grass and flowers in the cells the map covers (over a large world, a
  // square about the camera: not every instance of the world); trees through their impostor
  // turned to the sun (a silhouette of the tree), the rest through their meshes.
  Frustum light(lightViewProj);
  uint32_t first = uint32_t(stream_.size());
  for (const InstanceCell& cell : g.cells)
    if (light.intersectsBox(cell.lo, cell.hi))
      stream_.insert(stream_.end(), g.instances.begin() + cell.first,
                     g.instances.begin() + cell.first + cell.count);
  uint32_t n = uint32_t(stream_.size()) - first;
  if (n == 0) return;
  if (g.impostor) {
    ModelPush p{lightViewProj, glm::vec4(g.impostorLayer, 0, 0, 0),
                glm::vec4(flags::kImpostor + flags::kShadowPass, g.impostorSize, float(kImpostorViews))};
    shadow_.push_back({DrawKind::Billboard, p, 6, 0, 0, false, n, first});
    return;
  }
  for (const GpuPart& part : g.parts) {
    ModelPush p{lightViewProj, glm::vec4(part.layer, g.leafCutoff, 0, 0),
                glm::vec4(flags::kShadowPass + (part.cutout ? flags::kCutout : 0.0f), 0, 0, 0)};
    shadow_.push_back({part.cutout ? DrawKind::Cutout : DrawKind::Opaque, p, part.indexCount, part.firstIndex,
                       part.vertexOffset, true, n, first});
  }
}

ModelDrawLists::Levels ModelDrawLists::levels(const GpuModelType& g, const RendererOptions& o) {
  bool isBillboard = g.billboard.has_value();
  Levels l;
  l.end = isBillboard ? o.grassDistance : g.impostor ? o.impostorDistance : o.modelDistance;
  l.start = l.end * (isBillboard ? 0.7f : 0.8f);
  l.midLevel = g.impostor && !g.lodParts.empty() && o.detailDistance < l.start;
  l.detailEnd = l.midLevel ? o.detailDistance : l.end;
  l.detailStart = 0.8f * l.detailEnd;
  return l;
}

void ModelDrawLists::addViewDraws(const GpuModelType& g, const glm::mat4& viewProj, const RendererOptions& o,
                                  FrameStats& stats) {
  Levels l = levels(g, o);
  listVisibleCells(g);
  collect(g, -1.0f, l.detailEnd, listNear_);
  if (!listNear_.empty()) {
    uint32_t first = emit(listNear_), n = uint32_t(listNear_.size());
    if (g.billboard) {
      ModelPush p{viewProj, glm::vec4(g.billboardLayer, 0, l.start, l.end),
                  glm::vec4(flags::kCutout + flags::kFadeOut, *g.billboard, 0)};
      view_.push_back({DrawKind::Billboard, p, 6, 0, 0, false, n, first});
      stats.billboardsDrawn += n;
    } else {
      addMeshDraws(g, g.parts, g.triangles, first, n, {l.detailStart, l.detailEnd}, std::nullopt, stats);
    }
  }
  if (l.midLevel) {
    collect(g, l.detailStart, l.end, listMid_);
    if (!listMid_.empty())
      addMeshDraws(g, g.lodParts, g.lodTriangles, emit(listMid_), uint32_t(listMid_.size()), {l.start, l.end},
                   glm::vec2(l.detailStart, l.detailEnd), stats);
  }
  if (g.impostor) {
    collect(g, l.start, 1e30f, listFar_);
    if (!listFar_.empty()) {
      uint32_t first = emit(listFar_), n = uint32_t(listFar_.size());
      ModelPush p{viewProj, glm::vec4(g.impostorLayer, 0, l.start, l.end),
                  glm::vec4(flags::kImpostor + flags::kCutout, g.impostorSize, float(kImpostorViews))};
      view_.push_back({DrawKind::Billboard, p, 6, 0, 0, false, n, first});
      stats.impostorsDrawn += n;
    }
  }
}

void ModelDrawLists::listVisibleCells(const GpuModelType& g) {
  // Nearest first, so the depth test rejects hidden foliage before it is shaded.
  visibleCells_.clear();
  for (const InstanceCell& cell : g.cells) {
    if (!frustum_->intersectsBox(cell.lo, cell.hi)) continue;
    float dNear = glm::length(glm::clamp(eye_, cell.lo, cell.hi) - eye_);
    glm::vec3 farCorner =
        glm::mix(cell.lo, cell.hi, glm::vec3(glm::lessThan(eye_, 0.5f * (cell.lo + cell.hi))));
    visibleCells_.push_back(
        {dNear, glm::length(farCorner - eye_), &cell, frustum_->containsBox(cell.lo, cell.hi)});
  }
  std::sort(visibleCells_.begin(), visibleCells_.end(),
            [](const auto& x, const auto& y) { return x.dNear < y.dNear; });
}

void ModelDrawLists::collect(const GpuModelType& g, float lo, float hi, std::vector<GpuInstance>& out) const {
  // Whole cells where they lie inside the range and the frustum, one by one elsewhere (beyond a
  // limit the shaders' fades hide them anyway).
  float radius = std::max(glm::length(g.boundsMin), glm::length(g.boundsMax));
  if (g.billboard) radius = std::max(radius, glm::length(glm::vec2(0.5f * g.billboard->x, g.billboard->y)));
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
        float d = glm::length(p - eye_);
        if (d <= lo || d >= hi) continue;
      }
      if (vc.inside || frustum_->intersectsSphere(p, radius * i->posScale.w)) out.push_back(*i);
    }
  }
}

uint32_t ModelDrawLists::emit(const std::vector<GpuInstance>& list) {
  uint32_t first = uint32_t(stream_.size());
  stream_.insert(stream_.end(), list.begin(), list.end());
  return first;
}

void ModelDrawLists::addMeshDraws(const GpuModelType& g, const std::vector<GpuPart>& parts, size_t triangles,
                                  uint32_t first, uint32_t n, glm::vec2 fadeOut,
                                  std::optional<glm::vec2> fadeIn, FrameStats& stats) {
  for (const GpuPart& part : parts) {
    float f = (part.cutout ? flags::kCutout : 0.0f) + (fadeIn ? flags::kFadeIn : 0.0f);
    glm::vec2 in = fadeIn.value_or(glm::vec2(0.0f));
    ModelPush p{viewProj_, glm::vec4(part.layer, g.leafCutoff, fadeOut.x, fadeOut.y),
                glm::vec4(f, in.x, in.y, 0)};
    view_.push_back({part.cutout ? DrawKind::Cutout : DrawKind::Opaque, p, part.indexCount, part.firstIndex,
                     part.vertexOffset, true, n, first, part.firstCluster});
  }
  stats.instancesDrawn += n;
  stats.modelTriangles += size_t(n) * triangles;
}

void recordModelDraws(VkCommandBuffer cmd, VkPipelineLayout layout, const GpuModels& models, VkBuffer stream,
                      std::span<const ModelDraw> draws, const ModelPipelines& pipelines) {
  if (draws.empty()) return;
  VkBuffer vbs[2] = {models.vertexBuffer(), stream};
  VkDeviceSize offs[2] = {0, 0};
  if (vbs[0] != VK_NULL_HANDLE) {
    vkCmdBindVertexBuffers(cmd, 0, 2, vbs, offs);
    vkCmdBindIndexBuffer(cmd, models.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
  } else {
    vkCmdBindVertexBuffers(cmd, 1, 1, &vbs[1], offs);
  }
  VkPipeline bound = VK_NULL_HANDLE;
  for (const ModelDraw& d : draws) {
    VkPipeline p = pipelines[size_t(d.kind)];
    if (p != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = p);
    vkCmdPushConstants(cmd, layout, kPushStages, 0, sizeof(ModelPush), &d.push);
    if (d.indexed)
      vkCmdDrawIndexed(cmd, d.count, d.instances, d.firstIndex, d.vertexOffset, d.firstInstance);
    else
      vkCmdDraw(cmd, d.count, d.instances, 0, d.firstInstance);
  }
}

}  // namespace oe::render
