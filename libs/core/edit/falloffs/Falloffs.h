#pragma once
// The built-in falloffs (each a few lines, so they share a file).
#include <cmath>

#include "core/edit/BrushShapes.h"

namespace oe {

class ConstantFalloff final : public FalloffFn {
 public:
  float weight(float) const override { return 1.0f; }
};

class LinearFalloff final : public FalloffFn {
 public:
  float weight(float t) const override { return 1.0f - t; }
};

// The thesis's smooth sphere: cosine from 1 at the centre to 0 at the radius.
class CosineFalloff final : public FalloffFn {
 public:
  float weight(float t) const override { return 0.5f * (1.0f + std::cos(3.14159265f * t)); }
};

}  // namespace oe
