#pragma once
// A frame's model draws, listed before recording: instanced draws of mesh parts, billboards and
// impostors for the view (nearest cells first, levels of detail by distance) and for the shadow
// map, with the frame's visible instances gathered into one stream (GpuInstance each).
#include <array>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/pick/Frustum.h"
#include "render/FrameParams.h"
#include "render/RendererOptions.h"
#include "render/scene/GpuModels.h"

namespace oe::render {

// Which of a pass's three model pipelines a draw uses.
enum class DrawKind { Opaque, Cutout, Billboard };
using ModelPipelines = std::array<VkPipeline, 3>;  // by DrawKind

// One instanced draw of models, billboards or impostors.
struct ModelDraw {
  DrawKind kind;
  ModelPush push;
  uint32_t count;  // indices (indexed) or vertices
  uint32_t firstIndex = 0;
  int32_t vertexOffset = 0;
  bool indexed;
  uint32_t instances, firstInstance;    // in the frame's stream
  uint32_t firstCluster = kNoClusters;  // of a mesh part: GpuPart::firstCluster
};

class ModelDrawLists {
 public:
  // Lists the view's draws of every uploaded type with instances and, with lightViewProj, the
  // shadow map's; counts them into stats.
  void prepare(std::span<const GpuModelType> types, const Frustum& frustum, glm::vec3 eye,
               const glm::mat4& viewProj, const glm::mat4* lightViewProj, const RendererOptions& options,
               FrameStats& stats);
  const std::vector<GpuInstance>& stream() const { return stream_; }
  const std::vector<ModelDraw>& viewDraws() const { return view_; }
  const std::vector<ModelDraw>& shadowDraws() const { return shadow_; }

 private:
  struct VisibleCell {
    float dNear, dFar;
    const InstanceCell* cell;
    bool inside;  // wholly inside the frustum: its instances need no test of their own
  };
  // The distances a type's levels fade at.
  struct Levels {
    float start, end;              // the whole type fades out over [start, end]
    float detailStart, detailEnd;  // its full detail, when a middle level follows
    bool midLevel;
  };
  void addShadowCasters(const GpuModelType& g, const glm::mat4& lightViewProj);
  void addViewDraws(const GpuModelType& g, const glm::mat4& viewProj, const RendererOptions& options,
                    FrameStats& stats);
  void listVisibleCells(const GpuModelType& g);
  // The visible instances at distances in (lo, hi) into out.
  void collect(const GpuModelType& g, float lo, float hi, std::vector<GpuInstance>& out) const;
  uint32_t emit(const std::vector<GpuInstance>& list);  // appends to the stream; returns the first
  void addMeshDraws(const GpuModelType& g, const std::vector<GpuPart>& parts, size_t triangles,
                    uint32_t first, uint32_t n, glm::vec2 fadeOut, std::optional<glm::vec2> fadeIn,
                    FrameStats& stats);
  static Levels levels(const GpuModelType& g, const RendererOptions& options);

  const Frustum* frustum_ = nullptr;
  glm::vec3 eye_{0.0f};
  glm::mat4 viewProj_{1.0f};
  std::vector<GpuInstance> stream_;
  std::vector<ModelDraw> view_, shadow_;
  std::vector<VisibleCell> visibleCells_;
  std::vector<GpuInstance> listNear_, listMid_, listFar_;  // per type, reused every frame
};

// Records draws (instances from `stream`, the frame's copy of ModelDrawLists::stream) with the
// pass's pipelines; the descriptor sets are bound.
void recordModelDraws(VkCommandBuffer cmd, VkPipelineLayout layout, const GpuModels& models, VkBuffer stream,
                      std::span<const ModelDraw> draws, const ModelPipelines& pipelines);

}  // namespace oe::render
