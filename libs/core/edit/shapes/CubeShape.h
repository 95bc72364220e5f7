#pragma once
#include "core/edit/BrushShapes.h"

namespace oe {
// An axis-aligned cube whose half edge is the brush radius.
class CubeShape final : public BrushShapeFn {
 public:
  ShapeSample sample(glm::vec3 offset, float radius) const override;
};
}  // namespace oe
