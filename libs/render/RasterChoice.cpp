#include "render/RasterChoice.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace oe::render {
namespace {

double msPerFrame(Renderer& r, RasterPath path, const FrameParams& params, RenderTarget& target, int frames) {
  r.setRasterPath(path);
  r.render(params, target);
  r.waitIdle();
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) {
    r.redrawNextFrame();  // timed frames are drawn, not copies of the last
    r.render(params, target);
  }
  r.waitIdle();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
}

}  // namespace

RasterTiming chooseRasterPath(Renderer& r, const FrameParams& params, RenderTarget& target, int frames) {
  frames = std::max(frames, 1);
  RasterTiming t;
  t.pipelineMs = msPerFrame(r, RasterPath::Pipeline, params, target, frames);
  t.computeMs = r.computeRasterSupported() ? msPerFrame(r, RasterPath::Compute, params, target, frames)
                                           : std::numeric_limits<double>::infinity();
  t.faster = t.computeMs < t.pipelineMs ? RasterPath::Compute : RasterPath::Pipeline;
  r.setRasterPath(t.faster);
  return t;
}

}  // namespace oe::render
