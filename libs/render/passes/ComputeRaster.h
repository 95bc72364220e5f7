#pragma once
// Draws the frame's terrain chunks, models, billboards and impostors with compute shaders instead
// of the graphics pipeline (shaders/raster.glsl), then resolves the result into the render target
// with the sky. Data-centre GPUs (the H100) run vertex, raster and fragment work on a few of their
// processors only; this path runs it on all of them. It may supersample (scale x scale samples a
// pixel), which replaces MSAA. The caller lists the work each frame; the lists use the same draw
// constants (ModelPush) as the graphics pipeline. Only the final copy into the target uses no
// shader; nothing runs on the graphics pipeline.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "render/scene/GpuModels.h"
#include "render/vk/GpuResources.h"

namespace oe::render {

// One draw for the compute rasteriser; mirrors Draw in shaders/raster.glsl.
struct RasterDraw {
  glm::uvec4 info;  // kind (0 terrain, 1 mesh part, 2 billboard), flags, first index, vertex offset
  glm::uvec4 addr;  // terrain: vertex and index buffer device addresses (low, high words); mesh
                    // part: its first cluster (GpuPart::firstCluster), 1 if it has clusters
  glm::vec4 draw;   // ModelPush::draw; terrain: its fade window (x, y)
  glm::vec4 shape;  // ModelPush::shape
};
static_assert(sizeof(RasterDraw) == 64);

// Mirrors RasterPush in shaders/raster.glsl and resolve.frag.
struct RasterPush {
  glm::uvec4 size;   // internal width, height, pass, batch count
  glm::vec4 params;  // pixel footprint per metre, 1 for rows stepped together, small-triangle limit, scale
  glm::uvec4 range;  // batches [x, y), test against the occluders (z), tiles from bigStart or hzb level (w)
};

// The frame's work: draws, and batches of up to kBatchTriangles triangles of one draw, in phases
// (nearest first: the terrain and near models): each phase skips the triangles and tiles that the
// phases before it hide.
struct RasterLists {
  std::vector<RasterDraw> draws;
  std::vector<glm::uvec4> batches;  // draw, instance, first triangle, triangle count
  size_t triangles = 0;
  std::vector<size_t> phaseEnds;  // batch counts at the end of each phase but the last
  void clear() { draws.clear(), batches.clear(), triangles = 0, phaseEnds.clear(); }
  // The batches added since the last phase end form a phase, drawn before those added next.
  void endPhase() { phaseEnds.push_back(batches.size()); }
  // A terrain chunk's triangles (indices at indexAddress, vertices at vertexAddress); fade: the
  // pixels drawn, by their dither threshold (ChunkDraw::fade).
  void addTerrain(VkDeviceAddress vertexAddress, VkDeviceAddress indexAddress, uint32_t triangleCount,
                  glm::vec2 fade = {0.0f, 1.0f});
  // An instanced model draw: a mesh part (indexed) or a billboard / impostor quad per instance;
  // of a mesh part, only the instances that `keep` (if given) accepts. firstCluster: the mesh
  // part's bounding spheres in GpuModels::clusterBuffer (kNoClusters: none, never culled whole).
  void addModels(const ModelPush& push, bool indexed, uint32_t indexCount, uint32_t firstIndex,
                 int32_t vertexOffset, uint32_t instances, uint32_t firstInstance,
                 uint32_t firstCluster = kNoClusters,
                 const std::function<bool(uint32_t instance)>& keep = {});
};

class ComputeRaster {
 public:
  static constexpr uint32_t kBatchTriangles = kClusterTriangles;  // a batch of a mesh part is a cluster
  struct Options {
    uint32_t scale = 2;  // samples a pixel along each axis, 1 to 4 (supersampling)
    // Shade in the resolve, once per distinct fragment of a pixel's samples (resolve_shade.comp),
    // instead of once per sample in a pass of its own (shade.comp).
    bool shadeInResolve = false;
    bool smoothEdges = true;  // at one sample a pixel: smooth edges in the resolve (resolve.comp)
    // Pixels across: larger triangles go to the tile pass. Measured on an H200 (forest view,
    // 1080p), when the tiles were 32x32 and set up by every thread: with 16, the leaf cards of
    // trees 20 to 60 m away went to tiles and the tile passes took 96 ms.
    uint32_t smallLimit = 64;
  };
  // frameLayout, modelLayout: the renderer's descriptor sets 0 and 1 (frame constants and maps;
  // model textures), which must be visible to compute shaders.
  ComputeRaster(const vk::VulkanContext& ctx, VkDescriptorSetLayout frameLayout,
                VkDescriptorSetLayout modelLayout, VkFormat targetFormat, const Options& options);
  ~ComputeRaster();
  ComputeRaster(const ComputeRaster&) = delete;
  ComputeRaster& operator=(const ComputeRaster&) = delete;

  uint32_t scale() const { return scale_; }
  // Depth and fragment id kept by one 64-bit atomic (no id pass; VulkanContext::bufferInt64Atomics).
  bool oneDepthPass() const { return atomic64_; }
  // Records both passes of frame slot `slot` (0 or 1) for a target of `extent`: call outside
  // rendering. pixelFootprint: metres a pixel spans at one metre of distance (at the target's size).
  void record(VkCommandBuffer cmd, uint32_t slot, VkExtent2D extent, const RasterLists& lists,
              VkDescriptorSet frameSet, VkDescriptorSet modelSet, VkBuffer instances, VkBuffer modelVertices,
              VkBuffer modelIndices, VkBuffer modelClusters, float pixelFootprint);
  // GPU milliseconds of the last frame whose timings are known: the occluders (every phase but the
  // last, with their depth pyramids), the depth pass of the last phase (small triangles, tiles), the id pass
  // (none with 64-bit atomics), shading (zero with shadeInResolve), resolve, copy into the target. Zero until
  // two frames have been drawn.
  static constexpr int kTimedSteps = 7;
  const std::array<double, kTimedSteps>& lastTimings() const { return timings_; }
  // Off by default: reading the timestamps can wait for the frame in flight (lavapipe holds its
  // queue while it draws), which would serialise the host and the device.
  void timeSteps(bool on) { timed_ = on; }
  // What a frame did (counted only while countWork is on, for benchmarks: it costs atomics), by
  // the small-triangle and tile passes: mesh clusters skipped whole (off screen or hidden),
  // triangles set up, of them drawn (not culled at set-up), 32x32 tiles drawn, candidate pixels
  // tested of small triangles and of tiles, fragments kept (nearer than the depth so far).
  struct WorkCounts {
    uint32_t clustersSkipped = 0, trianglesSetUp = 0, triangles = 0, tiles = 0;
    uint32_t smallCandidates = 0, tileCandidates = 0, fragments = 0;
  };
  void countWork(bool on);
  // Of the last frame drawn with counting whose results are known (two frames later).
  const WorkCounts& lastWork() const { return work_; }
  // Tuning, for benchmarks and tests: the small-triangle limit (pixels across), the tile pass's
  // workgroup count, whether a subgroup steps through a tile's rows together (GPU settings: 1)
  // or each thread through its column's own (CPU: 2), and the small-triangle pass's threads a
  // workgroup (GPU: 256, CPU: 64); 0 leaves a value as it is.
  void tune(uint32_t smallLimit, uint32_t bigWorkgroups, uint32_t rows = 0, uint32_t smallThreads = 0);
  // Writes the result of the slot's last record() (with the sky) into the whole target image
  // (contents discarded; it needs TRANSFER_DST usage and is left in COLOR_ATTACHMENT_OPTIMAL).
  void resolve(VkCommandBuffer cmd, uint32_t slot, VkImage target, VkExtent2D extent);

 private:
  struct Slot {
    vk::Buffer draws, batches;
    vk::Buffer tileCount;  // host-visible copy of the frame's tile count: the list grows to fit
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkDescriptorSet frameSet = VK_NULL_HANDLE, modelSet = VK_NULL_HANDLE;  // of the last record()
  };
  void createRasterPipelines();  // small_ and big_, counting work or not
  void timestamp(VkCommandBuffer cmd, uint32_t slot, uint32_t index, VkPipelineStageFlagBits stage);
  void resize(VkExtent2D extent);
  void growTiles(uint32_t capacity);
  void upload(Slot& s, const RasterLists& lists);
  // The steps of record(): the slot's last results (tile count, work, timestamps), its set 2,
  // the shared buffers cleared, push constants, one pass over batches, the depth pyramid.
  void readBack(VkCommandBuffer cmd, uint32_t slot);
  void writeSet(const Slot& s, VkBuffer instances, VkBuffer modelVertices, VkBuffer modelIndices,
                VkBuffer modelClusters);
  void clearShared(VkCommandBuffer cmd);
  void pushRange(VkCommandBuffer cmd, uint32_t pass, glm::uvec4 range) const;
  // Batches [first, last) of one pass, small triangles then tiles, timestamp `stamp` between them.
  void drawBatches(VkCommandBuffer cmd, uint32_t slot, uint32_t pass, uint32_t first, uint32_t last,
                   bool test, bool fromStart, uint32_t stamp);
  void buildPyramid(VkCommandBuffer cmd);
  static void shaderBarrier(VkCommandBuffer cmd);

  const vk::VulkanContext& ctx_;
  uint32_t scale_;
  bool shadeInResolve_, smoothEdges_;
  RasterPush resolvePush_{};  // the last record()'s sizes and batch count, for resolve()
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline small_ = VK_NULL_HANDLE, big_ = VK_NULL_HANDLE, shade_ = VK_NULL_HANDLE,
             resolve_ = VK_NULL_HANDLE, hzb_ = VK_NULL_HANDLE;
  vk::Buffer depth_, colour_, tiles_, dummy_;
  vk::Buffer hzbLevels_;  // the occluders' farthest depth per 8x8 and 32x32 block
  vk::Image output_;      // the target's size, RGBA8 holding sRGB values (copied into the target)
  bool bgra_ = false;
  bool atomic64_ = false;  // depth and fragment id in one word: no id pass
  VkExtent2D internal_{0, 0};
  uint32_t tileCapacity_ = 0;
  uint32_t bigWorkgroups_;
  uint32_t smallLimit_;          // Options::smallLimit
  uint32_t batchCount_ = 0;      // of the frame being recorded
  float footprint_ = 0.0f;       // its pixel footprint
  bool uniformRows_ = true;      // tile rows stepped together by a subgroup
  uint32_t smallThreads_ = 256;  // threads a workgroup of the small-triangle pass
  std::array<Slot, 2> slots_;
  VkQueryPool queries_ = VK_NULL_HANDLE;  // kTimedSteps + 1 timestamps a slot
  std::array<bool, 2> queried_{false, false};
  bool timed_ = false;
  bool countWork_ = false;
  std::array<bool, 2> counted_{false, false};  // the slot's last frame counted its work
  WorkCounts work_{};
  std::array<double, kTimedSteps> timings_{};
};

}  // namespace oe::render
