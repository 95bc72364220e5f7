#pragma once
// The view through the compute rasteriser (ComputeRaster): lists the frame's chunks and model
// draws in nearest-first phases, rasterises them and resolves the result into the target.
#include <memory>

#include "render/passes/ComputeRaster.h"
#include "render/passes/RasterBackend.h"
#include "render/passes/SceneBindings.h"

namespace oe::render {

class ComputeBackend final : public RasterBackend {
 public:
  // Needs VulkanContext::computeRasterSupported.
  ComputeBackend(const vk::VulkanContext& ctx, const SceneBindings& bindings, const RendererOptions& options);

  RasterPath path() const override { return RasterPath::Compute; }
  void record(const SceneFrame& frame) override;
  void resize(VkExtent2D) override {}  // the rasteriser sizes its buffers as it records

  ComputeRaster& raster() { return raster_; }
  const ComputeRaster& raster() const { return raster_; }

 private:
  // This frame's lists: the chunks, then the models nearest first in phases.
  void listWork(const SceneFrame& frame);

  std::vector<float> phaseEnds_;  // RendererOptions::computePhaseMetres, then "everything else"
  ComputeRaster raster_;
  RasterLists lists_;
};

}  // namespace oe::render
