#pragma once
// A stroke on a scene that holds terrain only: sculptScene with no models, for tests of brushes and
// undo that need nothing else. Returns the box written.
#include <string>

#include "core/scene/Resnap.h"

namespace oe::test {

inline Result<Box> sculpt(World& world, UndoStack& undo, const BrushStroke& stroke,
                          std::string label = "sculpt") {
  static const Catalog catalog = Catalog::builtIn();
  InstanceSet none;
  auto r = sculptScene({world, none, catalog, undo}, stroke, std::move(label));
  if (!r) return Error{r.error()};
  return r.value().changed;
}

}  // namespace oe::test
