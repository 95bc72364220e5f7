#pragma once
// The catalog's models on the GPU: every type's parts in one vertex and one index buffer, their
// textures in one texture array, impostor views of trees (captured here, offscreen) in another,
// and each type's instances sorted into x/z cells so a frame culls cells, not instances.
#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/scene/Catalog.h"
#include "core/scene/InstanceSet.h"
#include "core/scene/ModelLibrary.h"
#include "render/vk/GpuResources.h"

namespace oe::render {

// Per-instance vertex data (binding 1, instance rate); mirrors instance.glsl.
struct GpuInstance {
  glm::vec4 posScale;  // ground point with the type's offset applied; scale
  glm::vec4 rotation;  // quaternion x, y, z, w
  glm::uvec4 extra;    // x: seed
};
static_assert(sizeof(GpuInstance) == 48);

// Push constants of the model, billboard and impostor pipelines; mirrors ModelPush in instance.glsl.
struct ModelPush {
  glm::mat4 viewProj;
  glm::vec4 draw;   // texture layer, leaf cut-off, fade start, fade end
  glm::vec4 shape;  // flags, billboard width, height, impostor views
};
static_assert(sizeof(ModelPush) == 96);

namespace flags {
inline constexpr float kCutout = 1, kUnlit = 2, kShadowPass = 4, kFadeOut = 8, kImpostor = 16, kFadeIn = 32;
}

struct ModelGpuVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  uint32_t card;
};

// Triangles a cluster: each part's triangles in runs of this many, each with a bounding sphere
// (GpuModels::clusterBuffer), so the compute rasteriser can skip a run that nearer surfaces hide.
inline constexpr uint32_t kClusterTriangles = 256;
inline constexpr uint32_t kNoClusters = 0xFFFFFFFFu;

struct GpuPart {
  uint32_t firstIndex = 0, indexCount = 0;
  int32_t vertexOffset = 0;
  uint32_t firstCluster = 0;  // in clusterBuffer()
  float layer = 0;
  bool cutout = false;
};

struct InstanceCell {
  glm::vec3 lo, hi;       // bounds of the models of its instances
  uint32_t first, count;  // range in GpuModelType::instances
};

struct GpuModelType {
  bool uploaded = false, failed = false;
  std::vector<GpuPart> parts;
  std::vector<GpuPart> lodParts;       // the middle-distance level (trees): simplified, fewer larger cards
  std::optional<glm::vec2> billboard;  // size (metres)
  float billboardLayer = 0;
  bool impostor = false;
  float impostorLayer = 0;
  glm::vec2 impostorSize{0.0f};
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
  float leafCutoff = 0, groundOffset = 0;
  std::string category;
  std::vector<GpuInstance> instances;  // sorted by cell
  std::vector<InstanceCell> cells;
  size_t triangles = 0, lodTriangles = 0;
};

inline constexpr uint32_t kImpostorViews = 8;
inline constexpr uint32_t kImpostorSize = 256;
inline constexpr uint32_t kModelTextureLayers = 96;
inline constexpr uint32_t kImpostorLayers = 16 * kImpostorViews;
inline constexpr float kInstanceCellSize = 32.0f;

class GpuModels {
 public:
  // sampler: trilinear, repeating (the renderer's material sampler), used for both arrays.
  GpuModels(const vk::VulkanContext& ctx, VkDescriptorSetLayout setLayout, VkPipelineLayout layout,
            VkDescriptorSet frameSet, VkSampler sampler);
  ~GpuModels();
  GpuModels(const GpuModels&) = delete;
  GpuModels& operator=(const GpuModels&) = delete;

  // Uploads the models of the types in `types` that are not on the GPU yet (capturing impostors
  // for trees). Types whose model fails to load stay empty. Returns true if anything was added.
  bool uploadTypes(ModelLibrary& library, const std::set<uint32_t>& types);
  // Whether uploadTypes would add any of `types` (it then replaces buffers and writes images that
  // frames in flight read).
  bool needsUpload(const Catalog& catalog, const std::set<uint32_t>& types) const;
  // Rebuilds the instance cells of the given types from the set.
  void updateInstances(const InstanceSet& set, const Catalog& catalog, const std::set<uint32_t>& types);
  void clearInstances();
  // Forgets every uploaded type (a new scene's catalog may number its types differently).
  void clearTypes();

  // A size x size RGBA picture (sRGB, transparent around the model) of a type, for palettes;
  // uploads the type first if needed. Transparent if its model does not load.
  Image8 renderThumbnail(ModelLibrary& library, uint32_t type, uint32_t size);

  const std::vector<GpuModelType>& types() const { return types_; }
  VkBuffer vertexBuffer() const { return vertices_.buffer; }
  VkBuffer indexBuffer() const { return indices_.buffer; }
  // A vec4 a cluster of every part (model space: centre, radius), from GpuPart::firstCluster.
  VkBuffer clusterBuffer() const { return clusters_.buffer; }
  VkDescriptorSet set() const { return set_; }
  size_t instanceCount() const;

 private:
  void rebuildGeometry();
  // The bounding spheres of every part's clusters (setting GpuPart::firstCluster).
  std::vector<glm::vec4> clusterSpheres();
  uint32_t uploadTexture(const Image8& image);
  void captureImpostor(uint32_t type, const glm::vec3& averageColour);
  // An offscreen sRGB colour and depth target, and an instance buffer holding one instance at the
  // origin, for drawing a single type (impostor views, thumbnails). ModelCapture.cpp.
  struct CaptureTarget {
    vk::Image colour, depth;
    vk::Buffer instance;
    uint32_t size = 0;
  };
  CaptureTarget createCaptureTarget(uint32_t size);
  void destroyCaptureTarget(CaptureTarget& target);
  // Clears the target, draws the type's parts unlit with viewProj and leaves the colour image in
  // TRANSFER_SRC_OPTIMAL for copying.
  void drawCapture(VkCommandBuffer cmd, const CaptureTarget& target, uint32_t type, const glm::mat4& viewProj,
                   glm::vec4 clear);
  void createCapturePipeline();

  const vk::VulkanContext& ctx_;
  VkPipelineLayout layout_;
  VkDescriptorSet frameSet_;
  std::vector<GpuModelType> types_;
  std::vector<ModelGpuVertex> cpuVertices_;
  std::vector<uint32_t> cpuIndices_;
  vk::Buffer vertices_, indices_, clusters_;
  vk::Image textures_, impostors_;
  uint32_t texturesUsed_ = 0, impostorsUsed_ = 0;
  VkSampler sampler_ = VK_NULL_HANDLE;  // the renderer's, not owned
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  VkPipeline capture_ = VK_NULL_HANDLE;  // unlit, single-sampled, both faces
};

}  // namespace oe::render
