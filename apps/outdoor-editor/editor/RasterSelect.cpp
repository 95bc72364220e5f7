#include "editor/RasterSelect.h"

#include <cstdio>

#include "render/RasterChoice.h"
#include "render/vk/OffscreenTarget.h"

namespace oe::editor {

std::string rasterDeviceKey(const VkPhysicalDeviceProperties& p) {
  return std::string(p.deviceName) + " (vendor " + std::to_string(p.vendorID) + ", device " +
         std::to_string(p.deviceID) + ", driver " + std::to_string(p.driverVersion) + ")";
}

namespace {

render::RasterPath pathNamed(const std::string& name) {
  return name == "compute" ? render::RasterPath::Compute : render::RasterPath::Pipeline;
}

}  // namespace

void selectRasterPath(render::Renderer& renderer, const vk::VulkanContext& ctx, const std::string& asked,
                      const render::FrameParams& params, VkExtent2D extent, VkFormat format,
                      Settings& settings) {
  if (asked != "auto" || !renderer.computeRasterSupported()) {
    render::RasterPath path = asked == "auto" ? render::RasterPath::Pipeline : pathNamed(asked);
    if (path == render::RasterPath::Compute && !renderer.computeRasterSupported()) {
      std::fprintf(stderr,
                   "outdoor-editor: this device cannot run the compute rasteriser; drawing through the "
                   "graphics pipeline\n");
      path = render::RasterPath::Pipeline;
    }
    renderer.setRasterPath(path);
    std::printf("raster: %s (%s)\n", render::rasterPathName(path),
                asked == "auto" ? "the only path this device runs" : "asked for");
    return;
  }
  if (extent.width == 0 || extent.height == 0) {  // a window that opened minimised: time it next start
    renderer.setRasterPath(render::RasterPath::Pipeline);
    std::printf("raster: pipeline (the window has no size to time the two paths in)\n");
    return;
  }
  std::string key = rasterDeviceKey(ctx.properties());
  if (auto it = settings.rasterByDevice.find(key); it != settings.rasterByDevice.end()) {
    renderer.setRasterPath(pathNamed(it->second));
    std::printf("raster: %s (measured before on %s)\n", it->second.c_str(), key.c_str());
    return;
  }
  // Offscreen, so that the timed frames wait for no presentation (vsync would make both paths equal).
  // Two frames each: where the paths differ enough to matter they differ by several times (4 to 9
  // on an H100, 10 on lavapipe), and on a CPU device each compute frame takes a second.
  render::OffscreenTarget probe(ctx, extent, format);
  render::RasterTiming t = render::chooseRasterPath(renderer, params, probe, 2);
  if (settings.rasterByDevice.size() < kMaxRasterDevices)
    settings.rasterByDevice[key] = render::rasterPathName(t.faster);
  std::printf("raster: auto chose %s (pipeline %.2f ms, compute %.2f ms a frame on %s)\n",
              render::rasterPathName(t.faster), t.pipelineMs, t.computeMs, key.c_str());
}

}  // namespace oe::editor
