#pragma once
// Picking placed models by their bounding shapes: the nearest shape a ray meets.
#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "core/pick/Camera.h"

namespace oe {

struct PickBounds {
  glm::vec3 lo, hi;  // axis-aligned box in world space
  float radius = 0;  // > 0: test the sphere around the box centre with this radius instead
};

struct InstanceHit {
  size_t index;    // into the span given
  float distance;  // along the ray
};

// The nearest of `bounds` hit within maxDistance, if any.
std::optional<InstanceHit> pickInstance(std::span<const PickBounds> bounds, const Ray& ray, float maxDistance = 2000.0f);

}  // namespace oe
