#pragma once
// Placing models on the terrain: one at a click, many with the scatter brush, and erasing. Each
// call is one undo step; bad parameters change nothing and say why.
#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "core/scene/SceneRefs.h"

namespace oe {

// An instance of `type` standing at `point` on ground with `normal`: upright or along the normal,
// with the type's random scale and tilt, and facing along `viewDirection` (types that face away
// from the viewer) or a random yaw. Deterministic for a seed.
Instance makeInstance(const ModelType& type, uint32_t typeIndex, glm::vec3 point, glm::vec3 normal,
                      glm::vec3 viewDirection, uint32_t seed);

struct PlaceParams {
  uint32_t type = 0;
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec3 viewDirection{0.0f, 0.0f, -1.0f};  // from the eye towards the point
  uint32_t seed = 1;
};
// Adds one instance; returns its id.
Result<uint32_t> placeModel(SceneRefs scene, const PlaceParams& p);

struct ScatterParams {
  uint32_t type = 0;
  glm::vec3 centre{0.0f};
  float radius = 8.0f;
  float density = -1.0f;  // instances per square metre; < 0: the type's default
  float spacing = -1.0f;  // minimum distance between instances of the type; < 0: the type's
  float slopeMinDegrees = 0.0f, slopeMaxDegrees = -1.0f;  // < 0: the type's maximum
  float heightMin = -1e9f, heightMax = 1e9f;
  uint32_t materialMask = 0;  // bit m set: material m allowed; 0: any material
  uint32_t seed = 1;
};
inline constexpr size_t kMaxScatterPerStroke = 1'000'000;
inline constexpr float kMaxScatterRadius = 512.0f;  // metres
// Fills the brush disc (on the ground nearest the centre's height, within one radius above or
// below) with instances by dart throwing: Poisson-disk spacing, no overlapping footprints, the
// slope, height and material filters. Returns how many were added (0 is not an error).
Result<size_t> scatter(SceneRefs scene, const ScatterParams& p);

struct EraseParams {
  glm::vec3 centre{0.0f};
  float radius = 8.0f;
  std::optional<uint32_t> type;  // only this type
};
// Removes the instances within the sphere; returns how many.
Result<size_t> eraseInstances(SceneRefs scene, const EraseParams& p);

}  // namespace oe
