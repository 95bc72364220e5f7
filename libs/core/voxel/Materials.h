#pragma once
// The built-in terrain materials. Ids are stored in voxels and files: never renumber, only append.
#include <optional>
#include <string_view>

#include "core/voxel/Voxel.h"

namespace oe {

enum class Material : MaterialId {
  Grass = 0,
  Dirt,
  Rock,
  Sand,
  Snow,
  Moss,
  Gravel,
  Mud,
  Clay,
  Sandstone,
  Granite,
  ForestFloor,
  Ice,
  Basalt,
  DryGrass,
  Pebbles,
  Count
};

inline constexpr int kMaterialCount = int(Material::Count);
inline constexpr MaterialId id(Material m) { return MaterialId(m); }

// Lower-case name ("grass", "forest-floor"), or "unknown" for ids past the built-in ones.
std::string_view materialName(MaterialId m);
std::optional<MaterialId> materialByName(std::string_view name);

}  // namespace oe
