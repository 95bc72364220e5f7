#pragma once
// Draws the terrain (tri-planar, shadowed, fogged, with a brush ring) and the sky into a render
// target. It reads core meshes and never edits the scene: the caller tells it which chunks changed.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "core/mesh/TerrainMesh.h"
#include "core/pick/Camera.h"
#include "core/pick/Frustum.h"
#include "core/scene/InstanceSet.h"
#include "core/scene/ModelLibrary.h"
#include "render/passes/ComputeRaster.h"
#include "render/scene/GpuModels.h"
#include "render/scene/GpuTerrain.h"
#include "render/vk/GpuResources.h"
#include "render/vk/RenderTarget.h"

namespace oe::render {

struct RendererOptions {
  VkFormat targetFormat = VK_FORMAT_R8G8B8A8_SRGB;
  VkSampleCountFlagBits msaa = VK_SAMPLE_COUNT_4_BIT;
  uint32_t shadowMapSize = 2048;
  int textureSize = 256;
  bool cheapSampling = false;      // one material sample per pixel (dominant axis), one shadow tap
  float lodDistance = 160.0f;      // chunks farther than this (voxels) draw their simplified mesh
  float detailDistance = 20.0f;    // trees beyond this draw their simplified level (cross-fading)
  float impostorDistance = 60.0f;  // trees beyond this are impostors (cross-fading over the last 20%)
  float grassDistance = 90.0f;     // grass and flowers thin out over the last 30% of this
  float modelDistance = 500.0f;    // other models fade out over the last 20% of this
  // Terrain and models drawn by compute shaders (ComputeRaster) instead of the graphics pipeline,
  // supersampled computeScale x computeScale per pixel (msaa is then unused).
  bool computeRaster = false;
  uint32_t computeScale = 2;
  bool computeShadeInResolve = false;  // ComputeRaster's shadeInResolve (OE_RASTER_SHADE=resolve)
  bool computeSmoothEdges = true;      // at computeScale 1: edges smoothed in the resolve
  // The compute rasteriser draws the terrain and the full-detail models nearest first, in phases
  // that end at these distances (metres, rising); each phase hides what lies behind it from the
  // later ones. Everything else comes last. Doubling distances: in a forest, the trees a few
  // metres away hide most of those behind them (bench/RESULTS.md).
  std::vector<float> computePhaseMetres = {2.0f, 4.0f, 8.0f, 16.0f};

  // Defaults for this device: GPUs get the above; CPU devices (lavapipe), where every texture
  // sample is expensive and both sides of a branch run, get no MSAA, cheap sampling, a nearer
  // LOD distance and a smaller shadow map. The environment variable OE_RASTER=compute (or
  // =pipeline) chooses the compute rasteriser (or the graphics pipeline, the default).
  static RendererOptions forDevice(const vk::VulkanContext& ctx,
                                   VkFormat targetFormat = VK_FORMAT_R8G8B8A8_SRGB);
};

struct FrameParams {
  Camera camera;
  float sunAzimuthDegrees = 135.0f;  // compass direction the sun shines from: 0 = -z (north), 90 = +x
  float sunElevationDegrees = 40.0f;
  std::optional<glm::vec4> brush;  // xyz centre, w radius (voxels)
  bool shadows = true;
};

struct FrameStats {
  size_t chunksDrawn = 0, chunksCulled = 0, trianglesDrawn = 0, chunksSimplified = 0;
  bool shadowMapRendered = false;
  size_t instancesDrawn = 0, impostorsDrawn = 0, billboardsDrawn = 0, modelDrawCalls = 0, modelTriangles = 0;
  // Host time to cull, list, record and submit the frame after its fence (on lavapipe, whose
  // submission runs the work, it includes the drawing).
  double cpuMs = 0;
};

class Renderer {
 public:
  Renderer(const vk::VulkanContext& ctx, const RendererOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads the meshes of `changed` chunks; waits for frames in flight first. All of them appear
  // together in the next frame. Chunks near the last frame's eye get no simplified mesh (they are
  // drawn in full detail until their next update).
  void updateChunks(const World& world, const TerrainMesh& mesh, std::span<const ChunkCoord> changed);
  void clearChunks();

  // Uploads the models of the types in `changedTypes` (the first time each is seen, through the
  // library) and those types' instances. Waits for frames in flight first.
  void updateInstances(const InstanceSet& set, ModelLibrary& library, const std::set<uint32_t>& changedTypes);
  void clearInstances();
  // Drops the instances and every uploaded model type (for a scene with another catalog).
  void clearModels();
  const GpuModels& models() const { return *models_; }
  // A picture of a model type for the editor's palette (see GpuModels::renderThumbnail).
  Image8 modelThumbnail(ModelLibrary& library, uint32_t type, uint32_t size);

  // Records more commands into a frame after the scene (the editor's GUI): the image is in
  // COLOR_ATTACHMENT_OPTIMAL and must be left so.
  using Overlay = std::function<void(VkCommandBuffer cmd, const TargetImage& image, VkExtent2D extent)>;

  // Records and submits one frame. Returns false (drawing nothing) when the target is out of date.
  bool render(const FrameParams& params, RenderTarget& target, const Overlay& overlay = {});
  void waitIdle() const;

  const FrameStats& lastFrame() const { return stats_; }
  const GpuTerrain& terrain() const { return terrain_; }
  // The compute rasteriser, when the options chose it (its GPU timings: ComputeRaster::lastTimings).
  const ComputeRaster* computeRaster() const { return raster_.get(); }
  ComputeRaster* computeRaster() { return raster_.get(); }

  // The unit vector towards the sun for an azimuth and elevation in degrees.
  static glm::vec3 sunDirection(float azimuthDegrees, float elevationDegrees);

 private:
  struct Frame {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    vk::Buffer uniforms;
    VkDescriptorSet set = VK_NULL_HANDLE;
    vk::Buffer stream;  // this frame's visible instances
  };
  // One instanced draw of models, billboards or impostors, prepared before recording.
  struct ModelDraw {
    VkPipeline pipeline;
    ModelPush push;
    uint32_t count;  // indices (indexed) or vertices
    uint32_t firstIndex = 0;
    int32_t vertexOffset = 0;
    bool indexed;
    uint32_t instances, firstInstance;
    uint32_t firstCluster = kNoClusters;  // of a mesh part: GpuPart::firstCluster
  };
  void prepareModelDraws(const Frustum& frustum, glm::vec3 eye, const glm::mat4& viewProj, bool shadowPass,
                         const glm::mat4& lightViewProj);
  void streamInstances(Frame& f);
  void recordModelDraws(VkCommandBuffer cmd, const Frame& f, const std::vector<ModelDraw>& draws);
  void createModelPipelines();
  void createTargets(VkExtent2D extent);
  void destroyTargets();
  void uploadTextures();
  // The uploaded chunks to draw (drawList_); with cull, only those in the frustum, sorted near to
  // far from eye, with the simplified mesh beyond the LOD distance.
  void selectChunks(const Frustum* cull, const glm::vec3* eye);
  void drawChunks(VkCommandBuffer cmd, const Frustum* cull, const glm::vec3* eye);
  // The frame's terrain, models and sky through the graphics pipeline (MSAA resolved into ti).
  void recordPipelineFrame(VkCommandBuffer cmd, const Frame& f, const TargetImage& ti, VkExtent2D extent,
                           const Frustum& frustum, glm::vec3 eye);
  // The compute rasteriser's lists for this frame: the selected chunks and mainDraws_.
  void listComputeWork();
  glm::mat4 lightMatrix(glm::vec3 sunDir) const;
  glm::mat4 skyMatrix() const;  // top-down orthographic view over the terrain
  void renderDepthMap(VkCommandBuffer cmd, const vk::Image& map, const glm::mat4& viewProj);
  static constexpr uint32_t kSkyMapSize = 1024;

  const vk::VulkanContext& ctx_;
  RendererOptions opt_;
  GpuTerrain terrain_;
  vk::Image textures_, shadowMap_, skyMap_, msaaColor_, depth_;
  VkExtent2D targetExtent_{0, 0};
  VkSampler textureSampler_ = VK_NULL_HANDLE, shadowSampler_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE, modelSetLayout_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
  VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
  VkPipeline terrainPipeline_ = VK_NULL_HANDLE, shadowPipeline_ = VK_NULL_HANDLE,
             skyPipeline_ = VK_NULL_HANDLE;
  VkPipeline modelOpaque_ = VK_NULL_HANDLE, modelCutout_ = VK_NULL_HANDLE, billboard_ = VK_NULL_HANDLE;
  VkPipeline shadowModel_ = VK_NULL_HANDLE, shadowCutout_ = VK_NULL_HANDLE, shadowBillboard_ = VK_NULL_HANDLE;
  std::unique_ptr<GpuModels> models_;
  std::vector<GpuInstance> stream_;  // instances of this frame's draws, copied into Frame::stream
  std::vector<ModelDraw> mainDraws_, shadowDraws_;
  struct VisibleCell {
    float dNear, dFar;
    const InstanceCell* cell;
    bool inside;  // wholly inside the frustum: its instances need no test of their own
  };
  std::vector<VisibleCell> visibleCells_;
  std::vector<GpuInstance> listNear_, listMid_, listFar_;  // per type, reused every frame
  std::array<Frame, 2> frames_;
  uint32_t frameIndex_ = 0;
  bool shadowDirty_ = true;
  bool skyDirty_ = true;
  glm::vec3 shadowSun_{0.0f};
  FrameStats stats_;
  struct ChunkDraw {
    float distance;
    const GpuChunk* chunk;
    bool simplified;
  };
  std::vector<ChunkDraw> drawList_;        // reused every frame
  std::unique_ptr<ComputeRaster> raster_;  // with RendererOptions::computeRaster
  RasterLists rasterLists_;
  glm::vec4 materialAverage_[16];
  glm::vec3 lastEye_{0.0f};  // where the last frame was seen from: uploads near it skip LODs
  bool hasEye_ = false;
};

}  // namespace oe::render
