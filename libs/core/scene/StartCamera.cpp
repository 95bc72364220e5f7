#include "core/scene/StartCamera.h"

namespace oe {

Camera startCamera(const Scene& scene, float fovYDegrees, float aspect) {
  Camera c = Camera::overview(scene.world->bounds(), fovYDegrees, aspect);
  for (const CameraBookmark& b : scene.settings.cameras)
    if (b.name == kStartBookmark) {
      c.position = b.position, c.yaw = b.yaw, c.pitch = b.pitch, c.fovYDegrees = b.fovYDegrees;
      break;
    }
  return c;
}

}  // namespace oe
