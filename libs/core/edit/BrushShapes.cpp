#include "core/edit/BrushShapes.h"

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

}  // namespace oe
