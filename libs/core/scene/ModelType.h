#pragma once
// A kind of model that can be placed (the type object pattern): where its mesh comes from and the
// rules every instance of it follows. Instances store only what varies.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/util/Result.h"

namespace oe {

// Where a type's model comes from (a strategy: see ModelSource.h).
struct ModelSourceSpec {
  enum class Kind : uint8_t { Procedural, File, Composite };
  struct Part;
  Kind kind = Kind::Procedural;
  std::string generator;    // Procedural: a built-in generator (NatureKit.h)
  uint32_t seed = 1;        // Procedural
  std::string path;         // File: relative to the catalog's (the scene's) folder
  std::vector<Part> parts;  // Composite
};

struct ModelSourceSpec::Part {
  ModelSourceSpec source;
  glm::vec3 offset{0.0f};
  float scale = 1.0f;
  float yawDegrees = 0.0f;
};

enum class Facing : uint8_t {
  Random,          // a random yaw per instance
  AwayFromViewer,  // looks along the view direction when placed by a click (animals)
};

struct ModelType {
  std::string name;
  std::string category = "plant";  // tree, plant, rock, animal, user (for palettes)
  ModelSourceSpec source;
  float baseScale = 1.0f;
  float scaleMin = 0.85f, scaleMax = 1.15f;  // times baseScale, uniform per instance
  float tiltDegrees = 0.0f;                  // random lean away from the up direction, at most
  Facing facing = Facing::Random;
  bool alignToNormal = false;    // stand along the ground normal (rocks, grass) or upright (trees)
  float groundOffset = 0.0f;     // metres along the up direction; negative sinks into the ground
  float footprintRadius = 0.5f;  // metres; scattered instances do not overlap footprints
  float leafCutoff = 0.0f;       // share of leaf cards dropped per instance, 0..1
  bool impostor = false;         // far instances are drawn as a billboard impostor (trees)
  // Defaults for the scatter brush.
  float slopeMaxDegrees = 35.0f;
  float spacing = 1.0f;   // metres between instances of this type
  float density = 0.05f;  // instances per square metre
};

// Checks names, ranges and finiteness; the message names the field.
Status validateModelType(const ModelType& t);
// A name users may type: 1..64 characters of a-z, 0-9, '_', '-', ' '.
bool isValidTypeName(const std::string& name);

}  // namespace oe
