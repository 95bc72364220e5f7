#pragma once
#include <glm/geometric.hpp>

#include "core/edit/BrushShapes.h"

namespace oe {

// A ball of the brush radius.
class SphereShape final : public BrushShapeFn {
 public:
  ShapeSample sample(glm::vec3 offset, float radius) const override {
    float d = glm::length(offset);
    return {d - radius, d / radius};
  }
};

}  // namespace oe
