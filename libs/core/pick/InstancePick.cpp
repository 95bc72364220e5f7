#include "core/pick/InstancePick.h"

#include "core/pick/RayShapes.h"

namespace oe {

std::optional<InstanceHit> pickInstance(std::span<const PickBounds> bounds, const Ray& ray, float maxDistance) {
  std::optional<InstanceHit> best;
  for (size_t i = 0; i < bounds.size(); ++i) {
    const PickBounds& b = bounds[i];
    auto t = b.radius > 0 ? intersectSphere(ray, 0.5f * (b.lo + b.hi), b.radius) : intersectBox(ray, b.lo, b.hi);
    if (t && *t <= maxDistance && (!best || *t < best->distance)) best = InstanceHit{i, *t};
  }
  return best;
}

}  // namespace oe
