#pragma once
// A cheaper level of detail of a model for the middle distance: opaque parts simplified
// (meshoptimizer, borders kept), and a share of the leaf cards kept, each grown so the crown
// keeps about the same covered area.
#include "core/scene/Model.h"

namespace oe {

// keepCards: share of leaf cards kept (by a fixed hash, the same for every instance);
// triangleRatio: target share of the opaque triangles.
Model simplifiedModel(const Model& m, float keepCards = 0.5f, float triangleRatio = 0.25f);

}  // namespace oe
