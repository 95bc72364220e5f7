#pragma once
// Ray tests against simple bounding shapes (for picking placed models) and triangles.
#include <optional>

#include <glm/vec3.hpp>

#include "core/pick/Camera.h"

namespace oe {

// Distance along the ray to the first intersection at or after t = 0, if any.
std::optional<float> intersectSphere(const Ray& ray, glm::vec3 centre, float radius);
std::optional<float> intersectBox(const Ray& ray, glm::vec3 lo, glm::vec3 hi);
// Both faces of the triangle count. Returns t > 0 only.
std::optional<float> intersectTriangle(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c);

}  // namespace oe
