#include "core/scene/Resnap.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/scene/GroundProbe.h"

namespace oe {

void resnapInstances(const World& world, InstanceSet& instances, const Catalog& catalog, const Box& box,
                     InstanceDelta& delta) {
  if (box.empty()) return;
  // The surface an instance stands on is interpolated from samples up to one voxel away.
  float x0 = float(box.min.x) - 1.0f, x1 = float(box.max.x), z0 = float(box.min.z) - 1.0f,
        z1 = float(box.max.z);
  float y0 = float(box.min.y) - kResnapTolerance, y1 = float(box.max.y) + kResnapTolerance;
  glm::vec3 centre(0.5f * (x0 + x1), 0.5f * (y0 + y1), 0.5f * (z0 + z1));
  float reach = 0.5f * glm::length(glm::vec2(x1 - x0, z1 - z0));
  std::vector<Instance> candidates;
  instances.forEachNear(centre, reach, -1.0f, [&](const Instance& i) {
    if (i.position.x >= x0 && i.position.x <= x1 && i.position.z >= z0 && i.position.z <= z1 &&
        i.position.y >= y0 && i.position.y <= y1)
      candidates.push_back(i);
  });
  for (const Instance& before : candidates) {
    float lo = std::min(y0, before.position.y - kResnapTolerance),
          hi = std::max(y1, before.position.y + kResnapTolerance);
    auto hit = probeGround(world, before.position.x, before.position.z, before.position.y, lo, hi);
    if (!hit) {
      instances.remove(before.id);
      delta.removed.push_back(before);
      continue;
    }
    Instance after = before;
    after.position.y = hit->point.y;
    const ModelType* t = before.type < catalog.size() ? &catalog[before.type] : nullptr;
    if (t && t->alignToNormal) {
      // Turn by the change of the ground normal, keeping the instance's own yaw and tilt.
      glm::vec3 oldUp = glm::normalize(before.rotation * glm::vec3(0, 1, 0)), newUp = hit->normal;
      float d = glm::clamp(glm::dot(oldUp, newUp), -1.0f, 1.0f);
      glm::vec3 axis = glm::cross(oldUp, newUp);
      if (glm::length(axis) > 1e-5f)
        after.rotation = glm::normalize(glm::angleAxis(std::acos(d), glm::normalize(axis)) * before.rotation);
    }
    if (after == before) continue;
    instances.update(after);
    delta.moved.push_back({before, after});
  }
}

Result<SceneSculptResult> sculptScene(SceneRefs s, const BrushStroke& stroke, std::string label) {
  if (Status st = validateStroke(stroke); !st) return Error{st.error()};
  Box box = editableBox(s.world, strokeBounds(stroke));
  SceneSculptResult r;
  if (box.empty()) return r;
  thread_local std::vector<Voxel> before;
  before.resize(size_t(box.volume()));
  s.world.readVoxels(box, before.data());
  r.changed = applyStroke(s.world, stroke);
  InstanceDelta delta;
  resnapInstances(s.world, s.instances, s.catalog, r.changed, delta);
  r.moved = delta.moved.size();
  r.removed = delta.removed.size();
  s.undo.record(std::move(label), r.changed, before, s.world, std::move(delta));
  return r;
}

Box undoScene(SceneRefs s) {
  return s.undo.undo(s.world, &s.instances);
}
Box redoScene(SceneRefs s) {
  return s.undo.redo(s.world, &s.instances);
}

}  // namespace oe
