#include "core/edit/shapes/SphereShape.h"

#include <glm/geometric.hpp>

namespace oe {
ShapeSample SphereShape::sample(glm::vec3 offset, float radius) const {
  float d = glm::length(offset);
  return {d - radius, d / radius};
}
}  // namespace oe
