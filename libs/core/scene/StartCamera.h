#pragma once
// Where a view of a scene begins: its camera bookmark named "start" if it has one, else an
// overview of its whole world.
#include "core/pick/Camera.h"
#include "core/scene/Scene.h"

namespace oe {

inline constexpr const char* kStartBookmark = "start";

// fov: used for the overview (a bookmark keeps its own); aspect: the view's.
Camera startCamera(const Scene& scene, float fovYDegrees, float aspect);

}  // namespace oe
