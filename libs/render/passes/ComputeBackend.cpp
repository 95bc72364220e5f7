#include "render/passes/ComputeBackend.h"

#include <glm/geometric.hpp>

namespace oe::render {

ComputeBackend::ComputeBackend(const vk::VulkanContext& ctx, const SceneBindings& bindings,
                               const RendererOptions& o)
    : phaseEnds_(o.computePhaseMetres),
      raster_(ctx, bindings.frameLayout(), bindings.modelLayout(), o.targetFormat,
              ComputeRaster::Options{o.computeScale, o.computeShadeInResolve, o.computeSmoothEdges,
                                     o.computeSmallLimit}) {
  phaseEnds_.push_back(1e30f);
}

void ComputeBackend::listWork(const SceneFrame& f) {
  lists_.clear();
  for (const ChunkDraw& d : f.chunks) {
    const GpuChunk& g = *d.chunk;
    lists_.addTerrain(g.buffer.address, g.buffer.address + d.indexOffset(), d.indexCount() / 3, d.fade);
  }
  // Nearest first, in phases that each hide what lies behind them from the next: the terrain and
  // the full-detail meshes nearer than the first distance, those in each band up to the next, the
  // remaining full-detail meshes, then the rest.
  auto fullDetail = [](const ModelDraw& d) {
    return d.indexed && (int(d.push.shape.x) & int(flags::kFadeIn)) == 0;
  };
  const std::vector<GpuInstance>& stream = f.draws.stream();
  const std::vector<ModelDraw>& draws = f.draws.viewDraws();
  float nearer = 0.0f;
  for (float farther : phaseEnds_) {
    auto inBand = [&](uint32_t i) {
      float d = glm::distance(glm::vec3(stream[i].posScale), f.eye);
      return d >= nearer && d < farther;
    };
    for (const ModelDraw& d : draws)
      if (fullDetail(d))
        lists_.addModels(d.push, d.indexed, d.count, d.firstIndex, d.vertexOffset, d.instances,
                         d.firstInstance, d.firstCluster, inBand);
    lists_.endPhase();
    nearer = farther;
  }
  for (const ModelDraw& d : draws)
    if (!fullDetail(d))
      lists_.addModels(d.push, d.indexed, d.count, d.firstIndex, d.vertexOffset, d.instances, d.firstInstance,
                       d.firstCluster);
}

void ComputeBackend::record(const SceneFrame& f) {
  listWork(f);
  raster_.record(f.cmd, f.slot, f.extent, lists_, f.frameSet, f.models.set(), f.stream,
                 f.models.vertexBuffer(), f.models.indexBuffer(), f.models.clusterBuffer(), f.pixelFootprint);
  raster_.resolve(f.cmd, f.slot, f.target.image, f.extent);
}

}  // namespace oe::render
