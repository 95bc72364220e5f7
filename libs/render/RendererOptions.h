#pragma once
// What the renderer draws with: the caller chooses (the command line, the editor's settings);
// forDevice gives the measured defaults of a device.
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "render/vk/VulkanContext.h"

namespace oe::render {

// How the scene's terrain and models reach the target: the graphics pipeline, or compute shaders
// (ComputeRaster). Shadow and sky maps always use the graphics pipeline.
enum class RasterPath { Pipeline, Compute };
const char* rasterPathName(RasterPath path);  // "pipeline" or "compute"

struct RendererOptions {
  VkFormat targetFormat = VK_FORMAT_R8G8B8A8_SRGB;
  VkSampleCountFlagBits msaa = VK_SAMPLE_COUNT_4_BIT;  // of the graphics pipeline path only
  uint32_t shadowMapSize = 2048;
  int textureSize = 256;
  bool cheapSampling = false;   // one material sample per pixel (dominant axis), one shadow tap
  float lodDistance = 160.0f;   // chunks farther than this (voxels) draw their simplified mesh
  float lodFadeSeconds = 0.4f;  // a change of the terrain's levels cross-fades this long (0: swaps)
  // While levels stream in, the depth maps take their swaps at most this often (seconds): drawing
  // them costs a good part of a frame. They are redrawn at once for edits and a complete view.
  float lodMapsIntervalSeconds = 15.0f;
  // A frame whose scene shows nothing new copies the last one's picture instead of drawing it
  // (Renderer::render): a still view costs a copy, not a frame, and leaves the CPU to streaming.
  bool reuseUnchangedFrames = true;
  float detailDistance = 20.0f;    // trees beyond this draw their simplified level (cross-fading)
  float impostorDistance = 60.0f;  // trees beyond this are impostors (cross-fading over the last 20%)
  float grassDistance = 90.0f;     // grass and flowers thin out over the last 30% of this
  float modelDistance = 500.0f;    // other models fade out over the last 20% of this
  // Pipeline, or compute shaders (ComputeRaster) supersampled computeScale x computeScale per
  // pixel. Renderer::setRasterPath switches later. Compute needs
  // VulkanContext::computeRasterSupported.
  RasterPath raster = RasterPath::Pipeline;
  uint32_t computeScale = 2;
  bool computeShadeInResolve = false;  // ComputeRaster's shadeInResolve
  bool computeSmoothEdges = true;      // at computeScale 1: edges smoothed in the resolve
  // Triangles wider than this (pixels) go to the compute rasteriser's tile pass.
  uint32_t computeSmallLimit = 64;
  // The compute rasteriser draws the terrain and the full-detail models nearest first, in phases
  // that end at these distances (metres, rising); each phase hides what lies behind it from the
  // later ones. Everything else comes last. Doubling distances: in a forest, the trees a few
  // metres away hide most of those behind them (bench/RESULTS.md).
  std::vector<float> computePhaseMetres = {2.0f, 4.0f, 8.0f, 16.0f};

  // Defaults for this device: GPUs get the above; CPU devices (lavapipe), where every texture
  // sample is expensive and both sides of a branch run, get no MSAA, cheap sampling, a nearer
  // LOD distance and a smaller shadow map. Discrete GPUs get the compute rasteriser's fastest
  // small-triangle limit measured on an H100 (32 px, bench/RESULTS.md). The path stays the
  // graphics pipeline: the caller chooses (or times both, chooseRasterPath).
  static RendererOptions forDevice(const vk::VulkanContext& ctx,
                                   VkFormat targetFormat = VK_FORMAT_R8G8B8A8_SRGB);
};

}  // namespace oe::render
