#pragma once
#include "core/edit/BrushShapes.h"

namespace oe {
// A ball of the brush radius.
class SphereShape final : public BrushShapeFn {
 public:
  ShapeSample sample(glm::vec3 offset, float radius) const override;
};
}  // namespace oe
