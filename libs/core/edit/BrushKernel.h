#pragma once
// Runs a brush's per-voxel loop with its shape and falloff known at compile time: one switch per
// stroke picks the concrete strategy types, so the loop makes no virtual call and the compiler
// inlines sample() and weight(). A new shape or falloff adds a case here.
#include "core/edit/BrushShapes.h"
#include "core/edit/falloffs/Falloffs.h"
#include "core/edit/shapes/CubeShape.h"
#include "core/edit/shapes/SphereShape.h"

namespace oe {

// Calls fn(shape, falloff) with the concrete (final) strategy objects of s and f.
template <class F>
void withBrushStrategies(BrushShape s, Falloff f, F&& fn) {
  auto withFalloff = [&](const auto& shape) {
    switch (f) {
      case Falloff::Constant:
        return fn(shape, ConstantFalloff{});
      case Falloff::Linear:
        return fn(shape, LinearFalloff{});
      case Falloff::Cosine:
        break;
    }
    return fn(shape, CosineFalloff{});
  };
  if (s == BrushShape::Cube) return withFalloff(CubeShape{});
  return withFalloff(SphereShape{});
}

}  // namespace oe
