#pragma once
#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/edit/BrushShapes.h"

namespace oe {

// An axis-aligned cube whose half edge is the brush radius.
class CubeShape final : public BrushShapeFn {
 public:
  ShapeSample sample(glm::vec3 offset, float radius) const override {
    glm::vec3 a = glm::abs(offset);
    glm::vec3 q = a - glm::vec3(radius);
    float outside = glm::length(glm::max(q, glm::vec3(0.0f)));
    float inside = std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f);
    return {outside + inside, std::max(a.x, std::max(a.y, a.z)) / radius};
  }
};

}  // namespace oe
