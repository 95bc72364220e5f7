#pragma once
// The one camera model shared by rendering and picking, so the pixel a user clicks and the ray the
// core casts agree exactly. Right-handed world, +y up; yaw 0 looks along -z, positive yaw turns
// toward -x (counter-clockwise seen from above); pitch positive looks up. Projection follows
// Vulkan: clip depth 0..1, pixel row 0 at the top of the image.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/voxel/Coords.h"

namespace oe {

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  // unit length
};

struct Camera {
  glm::vec3 position{0.0f};
  float yaw = 0.0f;    // radians
  float pitch = 0.0f;  // radians, clamped to +-89 degrees by lookAt
  float fovYDegrees = 60.0f;
  float aspect = 16.0f / 9.0f;  // width / height
  float nearPlane = 0.2f;
  float farPlane = 3000.0f;

  // A camera at eye looking at target (which must differ from eye).
  static Camera lookAt(glm::vec3 eye, glm::vec3 target, float fovYDegrees, float aspect);
  // The overview of a world's box from the south-west, above it: the view a scene opens with and
  // the render command's default.
  static Camera overview(const Box& world, float fovYDegrees, float aspect);
  // Where the overview stands and what it looks at.
  struct Framing {
    glm::vec3 eye, target;
  };
  static Framing overviewFraming(const Box& world);

  glm::vec3 forward() const;
  glm::vec3 right() const;
  glm::vec3 up() const;
  glm::mat4 view() const;
  glm::mat4 projection() const;
  glm::mat4 viewProjection() const { return projection() * view(); }

  // The ray from the eye through the centre of pixel (px, py) of a width x height image; pixel
  // centres are at +0.5 (so px = 0 and py = 0 is the top-left pixel).
  Ray rayThroughPixel(float px, float py, int width, int height) const;

  bool operator==(const Camera&) const = default;
};

}  // namespace oe
