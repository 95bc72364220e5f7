#pragma once
// One placed model: a type from the catalog, where it stands and how it is turned and scaled.
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace oe {

struct Instance {
  uint32_t id = 0;           // unique within a scene (0: not yet assigned)
  uint32_t type = 0;         // index into the scene's catalog
  glm::vec3 position{0.0f};  // the ground contact point (the type's ground offset is applied on top)
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  float scale = 1.0f;
  uint32_t seed = 0;  // per-instance variation, e.g. which leaf cards are dropped
  friend bool operator==(const Instance&, const Instance&) = default;
};

// What an edit did to the instances, enough to undo and redo it.
struct InstanceDelta {
  std::vector<Instance> removed, added;
  std::vector<std::pair<Instance, Instance>> moved;  // before, after
  bool empty() const { return removed.empty() && added.empty() && moved.empty(); }
  size_t bytes() const { return (removed.size() + added.size() + 2 * moved.size()) * sizeof(Instance); }
};

}  // namespace oe
