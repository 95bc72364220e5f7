#include "render/scene/GpuModels.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "core/scene/ModelLod.h"
#include "core/scene/kit/KitTextures.h"
#include "core/scene/sources/ModelImport.h"
#include "render/passes/ModelPipelines.h"
#include "render/scene/ClusterBounds.h"
#include "render/vk/Pipelines.h"
#include "render/vk/VkCheck.h"

namespace oe::render {
namespace {

constexpr uint32_t kTextureSize = 256;
// Vertices and indices are also read as storage buffers by the compute rasteriser.
constexpr VkBufferUsageFlags kMeshUsage =
    VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
constexpr uint32_t kMipLevels = 9;  // 256 .. 1

// A barrier over some mips and layers of a colour image.
void barrier(VkCommandBuffer cmd, VkImage image, uint32_t mip, uint32_t mips, uint32_t layer, uint32_t layers,
             VkImageLayout from, VkImageLayout to) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  b.srcAccessMask = b.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, mip, mips, layer, layers};
  VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  di.imageMemoryBarrierCount = 1;
  di.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &di);
}

vk::Image createArray(const vk::VulkanContext& ctx, uint32_t layers, VkImageUsageFlags extra) {
  vk::ImageDesc d;
  d.extent = {kTextureSize, kTextureSize};
  d.format = VK_FORMAT_R8G8B8A8_SRGB;
  d.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | extra;
  d.mipLevels = kMipLevels;
  d.layers = layers;
  d.arrayView = true;
  return vk::createImage(ctx, d);
}

// Mean colour of the opaque texels of a model's cutout textures (impostor backgrounds take it, so
// filtering at their edges blends towards foliage, not black).
glm::vec3 foliageColour(const Model& m) {
  glm::dvec3 sum(0.0);
  double n = 0;
  for (const ModelPart& p : m.parts) {
    if (p.kind != PartKind::Cutout || p.texture < 0 || size_t(p.texture) >= m.textures.size()) continue;
    const Image8& t = m.textures[size_t(p.texture)];
    for (size_t i = 0; i + 3 < t.pixels.size(); i += 4)
      if (t.pixels[i + 3] > 127) sum += glm::dvec3(t.pixels[i], t.pixels[i + 1], t.pixels[i + 2]), n += 1;
  }
  if (n == 0) return glm::vec3(0.2f, 0.3f, 0.15f);
  glm::vec3 srgb = glm::vec3(sum / (n * 255.0));
  return glm::pow(srgb, glm::vec3(2.2f));
}

}  // namespace

GpuModels::GpuModels(const vk::VulkanContext& ctx, VkDescriptorSetLayout setLayout, VkPipelineLayout layout,
                     VkDescriptorSet frameSet, VkSampler sampler)
    : ctx_(ctx), layout_(layout), frameSet_(frameSet), sampler_(sampler) {
  VkDevice dev = ctx.device();
  textures_ = createArray(ctx, kModelTextureLayers, 0);
  impostors_ = createArray(ctx, kImpostorLayers, VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    VkClearColorValue zero{};
    for (const vk::Image* im : {&textures_, &impostors_}) {
      barrier(cmd, im->image, 0, kMipLevels, 0, im->desc.layers, VK_IMAGE_LAYOUT_UNDEFINED,
              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
      VkImageSubresourceRange r{VK_IMAGE_ASPECT_COLOR_BIT, 0, kMipLevels, 0, im->desc.layers};
      vkCmdClearColorImage(cmd, im->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &r);
      barrier(cmd, im->image, 0, kMipLevels, 0, im->desc.layers, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
  });
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 1;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = &size;
  OE_VK(vkCreateDescriptorPool(dev, &dpi, nullptr, &pool_));
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool_;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &setLayout;
  OE_VK(vkAllocateDescriptorSets(dev, &ai, &set_));
  VkDescriptorImageInfo ti{sampler_, textures_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorImageInfo ii{sampler_, impostors_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet w[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                               {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  for (uint32_t i = 0; i < 2; ++i) {
    w[i].dstSet = set_;
    w[i].dstBinding = i;
    w[i].descriptorCount = 1;
    w[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  }
  w[0].pImageInfo = &ti;
  w[1].pImageInfo = &ii;
  vkUpdateDescriptorSets(dev, 2, w, 0, nullptr);
  createCapturePipeline();
}

GpuModels::~GpuModels() {
  VkDevice dev = ctx_.device();
  vkDeviceWaitIdle(dev);
  vk::destroyBuffer(ctx_, vertices_);
  vk::destroyBuffer(ctx_, indices_);
  vk::destroyBuffer(ctx_, clusters_);
  vk::destroyImage(ctx_, textures_);
  vk::destroyImage(ctx_, impostors_);
  vkDestroyDescriptorPool(dev, pool_, nullptr);
  vkDestroyPipeline(dev, capture_, nullptr);
}

void GpuModels::createCapturePipeline() {
  vk::PipelineDesc d = modelMeshPipelineDesc(layout_);
  d.colorFormat = VK_FORMAT_R8G8B8A8_SRGB;
  d.depthFormat = VK_FORMAT_D32_SFLOAT;
  d.cull = VK_CULL_MODE_NONE;  // the capture projection mirrors y; both faces of a closed mesh are fine
  d.fragmentSpecialization = 0;
  d.fragmentSpecialization1 = 0;
  capture_ = vk::createGraphicsPipeline(ctx_.device(), d);
}

uint32_t GpuModels::uploadTexture(const Image8& image) {
  if (texturesUsed_ >= kModelTextureLayers) return kModelTextureLayers - 1;  // full: share the last layer
  Image8 level0 = image.width == int(kTextureSize) && image.height == int(kTextureSize) && image.channels == 4
                      ? image
                      : toModelTexture(image);
  std::vector<Image8> mips = buildCoverageMips(level0);
  uint32_t layer = texturesUsed_++;
  VkDeviceSize total = 0;
  for (const Image8& m : mips) total += m.pixels.size();
  vk::Buffer staging = vk::createBuffer(ctx_, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize off = 0;
  for (uint32_t level = 0; level < mips.size() && level < kMipLevels; ++level) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped) + off, mips[level].pixels.data(),
                mips[level].pixels.size());
    VkBufferImageCopy r{};
    r.bufferOffset = off;
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, layer, 1};
    r.imageExtent = {uint32_t(mips[level].width), uint32_t(mips[level].height), 1};
    regions.push_back(r);
    off += mips[level].pixels.size();
  }
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    barrier(cmd, textures_.image, 0, kMipLevels, layer, 1, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    vkCmdCopyBufferToImage(cmd, staging.buffer, textures_.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
    barrier(cmd, textures_.image, 0, kMipLevels, layer, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  });
  vk::destroyBuffer(ctx_, staging);
  return layer;
}

static_assert(kClusterTriangles <= 512, "meshopt_computeClusterBounds takes at most 512 triangles");

bool GpuModels::needsUpload(const Catalog& catalog, const std::set<uint32_t>& wanted) const {
  for (uint32_t t : wanted)
    if (t < catalog.size() && (t >= types_.size() || (!types_[t].uploaded && !types_[t].failed))) return true;
  return false;
}

bool GpuModels::uploadTypes(ModelLibrary& lib, const std::set<uint32_t>& wanted) {
  const Catalog& catalog = lib.catalog();
  if (types_.size() < catalog.size()) types_.resize(catalog.size());
  std::vector<std::pair<uint32_t, glm::vec3>> captures;
  bool added = false;
  for (uint32_t t : wanted) {
    if (t >= catalog.size() || types_[t].uploaded || types_[t].failed) continue;
    GpuModelType& g = types_[t];
    const Model* m = lib.model(t);
    if (!m) {
      g.failed = true;
      continue;
    }
    const ModelType& mt = catalog[t];
    g.category = mt.category;
    g.leafCutoff = mt.leafCutoff;
    g.groundOffset = mt.groundOffset;
    g.boundsMin = m->boundsMin, g.boundsMax = m->boundsMax;
    std::vector<uint32_t> layers;
    for (const Image8& tex : m->textures) layers.push_back(uploadTexture(tex));
    auto layerOf = [&](int i) {
      return i >= 0 && size_t(i) < layers.size() ? float(layers[size_t(i)]) : 0.0f;
    };
    if (m->billboard) {
      g.billboard = m->billboard->size;
      g.billboardLayer = layerOf(m->billboard->texture);
    } else {
      auto appendParts = [&](const Model& model, std::vector<GpuPart>& parts, size_t& triangles) {
        for (const ModelPart& p : model.parts) {
          if (p.indices.empty()) continue;
          GpuPart gp;
          gp.firstIndex = uint32_t(cpuIndices_.size());
          gp.indexCount = uint32_t(p.indices.size());
          gp.vertexOffset = int32_t(cpuVertices_.size());
          gp.layer = layerOf(p.texture);
          gp.cutout = p.kind == PartKind::Cutout;
          for (const ModelVertex& v : p.vertices)
            cpuVertices_.push_back({v.position, v.normal, v.uv, v.card});
          cpuIndices_.insert(cpuIndices_.end(), p.indices.begin(), p.indices.end());
          parts.push_back(gp);
          triangles += p.indices.size() / 3;
        }
      };
      appendParts(*m, g.parts, g.triangles);
      if (mt.impostor) appendParts(simplifiedModel(*m), g.lodParts, g.lodTriangles);
      if (mt.impostor && impostorsUsed_ + kImpostorViews <= kImpostorLayers)
        captures.push_back({t, foliageColour(*m)});
    }
    g.uploaded = true;
    added = true;
  }
  if (added) rebuildGeometry();
  for (auto& [t, colour] : captures) captureImpostor(t, colour);
  return added;
}

void GpuModels::rebuildGeometry() {
  vk::destroyBuffer(ctx_, vertices_);
  vk::destroyBuffer(ctx_, indices_);
  vk::destroyBuffer(ctx_, clusters_);
  if (cpuVertices_.empty()) return;
  std::vector<glm::vec4> clusters = clusterSpheres();
  VkDeviceSize vb = cpuVertices_.size() * sizeof(ModelGpuVertex), ib = cpuIndices_.size() * sizeof(uint32_t),
               cb = std::max<size_t>(clusters.size(), 1) * sizeof(glm::vec4);
  vertices_ = vk::createBuffer(ctx_, vb, kMeshUsage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, false);
  indices_ = vk::createBuffer(ctx_, ib, kMeshUsage | VK_BUFFER_USAGE_INDEX_BUFFER_BIT, false);
  clusters_ = vk::createBuffer(ctx_, cb, kMeshUsage, false);
  vk::Buffer staging = vk::createBuffer(ctx_, vb + ib + cb, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  auto* bytes = static_cast<uint8_t*>(staging.mapped);
  std::memcpy(bytes, cpuVertices_.data(), size_t(vb));
  std::memcpy(bytes + vb, cpuIndices_.data(), size_t(ib));
  std::memcpy(bytes + vb + ib, clusters.data(), clusters.size() * sizeof(glm::vec4));
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferCopy a{0, 0, vb}, b{vb, 0, ib}, c{vb + ib, 0, cb};
    vkCmdCopyBuffer(cmd, staging.buffer, vertices_.buffer, 1, &a);
    vkCmdCopyBuffer(cmd, staging.buffer, indices_.buffer, 1, &b);
    vkCmdCopyBuffer(cmd, staging.buffer, clusters_.buffer, 1, &c);
  });
  vk::destroyBuffer(ctx_, staging);
}

std::vector<glm::vec4> GpuModels::clusterSpheres() {
  std::vector<glm::vec4> spheres;
  auto add = [&](GpuPart& p) {
    p.firstCluster = uint32_t(spheres.size());
    const float* positions = &cpuVertices_[size_t(p.vertexOffset)].position.x;
    size_t vertexCount = cpuVertices_.size() - size_t(p.vertexOffset);
    for (uint32_t first = 0; first < p.indexCount; first += 3 * kClusterTriangles) {
      uint32_t count = std::min(p.indexCount - first, 3 * kClusterTriangles);
      spheres.push_back(boundingSphere(cpuIndices_.data() + p.firstIndex + first, count, positions,
                                       vertexCount, sizeof(ModelGpuVertex)));
    }
  };
  for (GpuModelType& g : types_) {
    for (GpuPart& p : g.parts) add(p);
    for (GpuPart& p : g.lodParts) add(p);
  }
  return spheres;
}

void GpuModels::captureImpostor(uint32_t t, const glm::vec3& background) {
  GpuModelType& g = types_[t];
  // The quad an impostor is drawn on: as wide as the model's widest horizontal reach, ground to top.
  float reach = 0.0f;
  for (const GpuPart& p : g.parts)
    for (uint32_t i = 0; i < p.indexCount; ++i) {
      const ModelGpuVertex& v = cpuVertices_[size_t(p.vertexOffset) + cpuIndices_[p.firstIndex + i]];
      reach = std::max(reach, glm::length(glm::vec2(v.position.x, v.position.z)));
    }
  float height = std::max(g.boundsMax.y, 0.1f);
  reach = std::max(reach, 0.1f);
  g.impostorSize = {2.0f * reach, height};
  g.impostorLayer = float(impostorsUsed_);
  uint32_t firstLayer = impostorsUsed_;
  impostorsUsed_ += kImpostorViews;

  CaptureTarget target = createCaptureTarget(kImpostorSize);
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    barrier(cmd, impostors_.image, 0, kMipLevels, 0, kImpostorLayers,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    for (uint32_t view = 0; view < kImpostorViews; ++view) {
      // Seen from azimuth a (the direction from the model to the viewer is (sin a, 0, cos a)),
      // orthographic, ground at the bottom row... of NDC y = -1 (billboard.vert samples v = height).
      float a = float(view) * 6.2831853f / float(kImpostorViews);
      glm::vec3 dir(std::sin(a), 0.0f, std::cos(a)), mid(0.0f, 0.5f * height, 0.0f);
      float dist = reach + 10.0f;
      glm::mat4 viewM = glm::lookAtRH(mid + dir * dist, mid, glm::vec3(0, 1, 0));
      glm::mat4 proj = glm::orthoRH_ZO(-reach, reach, -0.5f * height, 0.5f * height, 0.1f, 2.0f * dist);
      drawCapture(cmd, target, t, proj * viewM, glm::vec4(background, 0.0f));
      VkImageCopy copy{};
      copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      copy.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, firstLayer + view, 1};
      copy.extent = {kImpostorSize, kImpostorSize, 1};
      vkCmdCopyImage(cmd, target.colour.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, impostors_.image,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    }
    // The mip chain of the new views, by successive blits.
    for (uint32_t level = 1; level < kMipLevels; ++level) {
      barrier(cmd, impostors_.image, level - 1, 1, firstLayer, kImpostorViews,
              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      VkImageBlit b{};
      b.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, firstLayer, kImpostorViews};
      b.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, firstLayer, kImpostorViews};
      int32_t s = int32_t(kImpostorSize >> (level - 1)), d = std::max(1, s / 2);
      b.srcOffsets[1] = {s, s, 1};
      b.dstOffsets[1] = {d, d, 1};
      vkCmdBlitImage(cmd, impostors_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, impostors_.image,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &b, VK_FILTER_LINEAR);
    }
    barrier(cmd, impostors_.image, 0, kMipLevels - 1, firstLayer, kImpostorViews,
            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    barrier(cmd, impostors_.image, 0, kMipLevels, 0, kImpostorLayers, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  });
  destroyCaptureTarget(target);
  g.impostor = true;
}

void GpuModels::updateInstances(const InstanceSet& set, const Catalog& catalog,
                                const std::set<uint32_t>& types) {
  if (types_.size() < catalog.size()) types_.resize(catalog.size());
  std::map<uint32_t, std::vector<const Instance*>> byType;
  for (uint32_t t : types)
    if (t < types_.size()) byType[t];
  for (const Instance& i : set.all()) {
    auto it = byType.find(i.type);
    if (it != byType.end()) it->second.push_back(&i);
  }
  for (auto& [t, list] : byType) {
    GpuModelType& g = types_[t];
    float offset = t < catalog.size() ? catalog[t].groundOffset : 0.0f;
    float radius = std::max(glm::length(g.boundsMin), glm::length(g.boundsMax));
    if (g.billboard) radius = std::max(radius, glm::length(glm::vec2(0.5f * g.billboard->x, g.billboard->y)));
    auto cellOf = [](const Instance* i) {
      return std::pair<int, int>(int(std::floor(i->position.x / kInstanceCellSize)),
                                 int(std::floor(i->position.z / kInstanceCellSize)));
    };
    std::stable_sort(list.begin(), list.end(),
                     [&](const Instance* a, const Instance* b) { return cellOf(a) < cellOf(b); });
    g.instances.clear();
    g.cells.clear();
    g.instances.reserve(list.size());
    for (size_t k = 0; k < list.size(); ++k) {
      const Instance& i = *list[k];
      glm::vec3 p = i.position + i.rotation * glm::vec3(0.0f, offset, 0.0f);
      g.instances.push_back({glm::vec4(p, i.scale),
                             glm::vec4(i.rotation.x, i.rotation.y, i.rotation.z, i.rotation.w),
                             glm::uvec4(i.seed, 0, 0, 0)});
      glm::vec3 r(radius * i.scale);
      if (k == 0 || cellOf(list[k - 1]) != cellOf(list[k])) g.cells.push_back({p - r, p + r, uint32_t(k), 0});
      InstanceCell& c = g.cells.back();
      c.lo = glm::min(c.lo, p - r), c.hi = glm::max(c.hi, p + r);
      c.count++;
    }
  }
}

void GpuModels::clearInstances() {
  for (GpuModelType& g : types_) g.instances.clear(), g.cells.clear();
}

void GpuModels::clearTypes() {
  types_.clear();
  cpuVertices_.clear();
  cpuIndices_.clear();
  texturesUsed_ = impostorsUsed_ = 0;
  rebuildGeometry();
}

size_t GpuModels::instanceCount() const {
  size_t n = 0;
  for (const GpuModelType& g : types_) n += g.instances.size();
  return n;
}

}  // namespace oe::render
