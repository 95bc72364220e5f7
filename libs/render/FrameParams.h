#pragma once
// What one frame shows (the caller's view of it) and what drawing it did.
#include <cstddef>
#include <optional>

#include <glm/vec4.hpp>

#include "core/pick/Camera.h"

namespace oe::render {

struct FrameParams {
  Camera camera;
  float sunAzimuthDegrees = 135.0f;  // compass direction the sun shines from: 0 = -z (north), 90 = +x
  float sunElevationDegrees = 40.0f;
  std::optional<glm::vec4> brush;  // xyz centre, w radius (voxels)
  bool shadows = true;
  // The frame's time in seconds, for the cross-fades between levels of detail (LodFades); < 0:
  // the renderer's clock. Tests give it to see a fade at chosen moments.
  double timeSeconds = -1.0;

  bool operator==(const FrameParams&) const = default;
};

struct FrameStats {
  size_t chunksDrawn = 0, chunksCulled = 0, trianglesDrawn = 0, chunksSimplified = 0;
  bool shadowMapRendered = false;
  size_t instancesDrawn = 0, impostorsDrawn = 0, billboardsDrawn = 0, modelDrawCalls = 0, modelTriangles = 0;
  // Host time to cull, list, record and submit the frame after its fence (on lavapipe, whose
  // submission runs the work, it includes the drawing).
  double cpuMs = 0;
  // Nothing the scene shows had changed: the last frame's picture was copied, under a new overlay
  // (the counts above are the last drawn frame's; cpuMs is this frame's).
  bool sceneReused = false;
};

}  // namespace oe::render
