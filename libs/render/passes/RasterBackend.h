#pragma once
// The one interface of the two ways a frame's view is drawn: the graphics pipeline
// (PipelineBackend) and the compute rasteriser (ComputeBackend). The renderer prepares the frame
// (uniforms, chunk and model lists, depth maps) and hands it to the chosen backend.
#include <span>

#include <glm/vec3.hpp>

#include "render/RendererOptions.h"
#include "render/passes/ChunkDraws.h"
#include "render/passes/ModelDraws.h"
#include "render/vk/RenderTarget.h"

namespace oe::render {

// What a backend draws this frame; the frame's descriptor sets 0 and 1 are bound for graphics.
struct SceneFrame {
  VkCommandBuffer cmd;
  uint32_t slot;  // frame slot, 0 or 1
  const TargetImage& target;
  VkExtent2D extent;
  VkDescriptorSet frameSet;
  const GpuModels& models;
  VkBuffer stream;  // the frame's copy of draws.stream()
  std::span<const ChunkDraw> chunks;
  const ModelDrawLists& draws;
  glm::vec3 eye;
  float pixelFootprint;  // metres a pixel spans at one metre of distance
};

class RasterBackend {
 public:
  virtual ~RasterBackend() = default;
  virtual RasterPath path() const = 0;
  // Records the view into frame.target.image (whatever it held), leaving it in
  // COLOR_ATTACHMENT_OPTIMAL.
  virtual void record(const SceneFrame& frame) = 0;
  // The target's size is now `extent`; no frame in flight uses this backend's buffers.
  virtual void resize(VkExtent2D extent) = 0;
};

}  // namespace oe::render
