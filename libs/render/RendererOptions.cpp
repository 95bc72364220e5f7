#include "render/RendererOptions.h"

namespace oe::render {

const char* rasterPathName(RasterPath path) {
  return path == RasterPath::Compute ? "compute" : "pipeline";
}

RendererOptions RendererOptions::forDevice(const vk::VulkanContext& ctx, VkFormat targetFormat) {
  RendererOptions o;
  o.targetFormat = targetFormat;
  VkPhysicalDeviceType type = ctx.properties().deviceType;
  if (type == VK_PHYSICAL_DEVICE_TYPE_CPU) {
    o.msaa = VK_SAMPLE_COUNT_1_BIT;
    o.cheapSampling = true;
    o.lodDistance = 90.0f;
    o.shadowMapSize = 1024;  // 4 MiB instead of 16: shadow lookups stay in the CPU's caches
    o.impostorDistance = 60.0f;
    o.detailDistance = 15.0f;
    o.grassDistance = 55.0f;
    o.modelDistance = 300.0f;
  }
  // The compute rasteriser's best measured settings on a discrete GPU (H100, 1920x1080, forest
  // of 20,000 trees: bench/RESULTS.md): one sample a pixel with smoothed edges (2x2 samples ran
  // at 108-135 fps against 284-326), and a 32 px small-triangle limit, since a thread walks a
  // small triangle alone (the overview's small-triangle pass took a quarter of its 64 px time).
  if (type == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) {
    o.computeSmallLimit = 32;
    o.computeScale = 1;
  }
  return o;
}

}  // namespace oe::render
