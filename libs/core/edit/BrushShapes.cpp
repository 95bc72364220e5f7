#include "core/edit/BrushShapes.h"

#include "core/edit/falloffs/Falloffs.h"
#include "core/edit/shapes/CubeShape.h"
#include "core/edit/shapes/SphereShape.h"

namespace oe {

std::optional<BrushShape> brushShapeByName(std::string_view name) {
  for (size_t i = 0; i < kBrushShapeNames.size(); ++i)
    if (name == kBrushShapeNames[i]) return BrushShape(i);
  return std::nullopt;
}

std::optional<Falloff> falloffByName(std::string_view name) {
  for (size_t i = 0; i < kFalloffNames.size(); ++i)
    if (name == kFalloffNames[i]) return Falloff(i);
  return std::nullopt;
}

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
    case Falloff::Constant:
      return constant;
    case Falloff::Linear:
      return linear;
    case Falloff::Cosine:
      break;
  }
  return cosine;
}

}  // namespace oe
