#include "core/voxel/Materials.h"

#include <array>

namespace oe {
namespace {
constexpr std::array<std::string_view, kMaterialCount> kNames = {
    "grass", "dirt",    "rock",         "sand", "snow",   "moss",      "gravel", "mud",
    "clay",  "sandstone", "granite", "forest-floor", "ice",  "basalt", "dry-grass", "pebbles"};
}

std::string_view materialName(MaterialId m) { return m < kMaterialCount ? kNames[m] : std::string_view("unknown"); }

std::optional<MaterialId> materialByName(std::string_view name) {
  for (int i = 0; i < kMaterialCount; ++i)
    if (kNames[size_t(i)] == name) return MaterialId(i);
  return std::nullopt;
}

}  // namespace oe
