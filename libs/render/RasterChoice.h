#pragma once
// Which raster path is faster for the current scene on this device: times frames of each.
#include "render/Renderer.h"

namespace oe::render {

struct RasterTiming {
  double pipelineMs = 0;  // milliseconds a frame through the graphics pipeline
  double computeMs = 0;   // through the compute rasteriser; infinity where the device cannot run it
  RasterPath faster = RasterPath::Pipeline;
};

// Renders `frames` frames of `params` into `target` through each path, after one frame each that
// is not timed (pipeline creation, shadow and sky maps), and leaves the renderer on the faster
// path. Wall time from the first submission until the device is idle after the last, divided by
// the frame count: the graphics pipeline has no GPU timestamps, and this also counts the host's
// share (culling, listing, recording) that a frame costs either way.
RasterTiming chooseRasterPath(Renderer& renderer, const FrameParams& params, RenderTarget& target,
                              int frames = 8);

}  // namespace oe::render
