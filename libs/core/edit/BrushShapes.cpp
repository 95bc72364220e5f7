#include "core/edit/BrushShapes.h"

#include "core/edit/falloffs/Falloffs.h"
#include "core/edit/shapes/CubeShape.h"
#include "core/edit/shapes/SphereShape.h"

namespace oe {

const BrushShapeFn& brushShape(BrushShape s) {
  static const SphereShape sphere;
  static const CubeShape cube;
  return s == BrushShape::Cube ? static_cast<const BrushShapeFn&>(cube) : sphere;
}

const FalloffFn& falloff(Falloff f) {
  static const ConstantFalloff constant;
  static const CosineFalloff cosine;
  static const LinearFalloff linear;
  switch (f) {
    case Falloff::Constant: return constant;
    case Falloff::Linear: return linear;
    case Falloff::Cosine: break;
  }
  return cosine;
}

}  // namespace oe
