#pragma once
// One voxel: a quantized signed density and a material id.
#include <cstdint>

namespace oe {

// Density is a signed distance to the surface, in voxels, times kDensityScale, clamped to
// [kDensityAir, kDensitySolid]. The surface is where density crosses kIsoValue; positive is solid.
inline constexpr int kDensityScale = 16;  // 1/16 voxel resolution, +-7.9 voxels of range
inline constexpr int8_t kDensityAir = -127;
inline constexpr int8_t kDensitySolid = 127;
inline constexpr int kIsoValue = 0;

using MaterialId = uint8_t;

struct Voxel {
  int8_t density = kDensityAir;
  MaterialId material = 0;

  bool solid() const { return density > kIsoValue; }
  friend bool operator==(const Voxel&, const Voxel&) = default;
};

inline constexpr Voxel kAirVoxel{kDensityAir, 0};

// Quantizes a distance in voxels (positive inside the solid) to a density value. NaN reads as air.
inline int8_t quantizeDensity(float distanceVoxels) {
  float d = distanceVoxels * float(kDensityScale);
  if (!(d > float(kDensityAir))) return kDensityAir;  // also catches NaN
  if (d >= float(kDensitySolid)) return kDensitySolid;
  return int8_t(d >= 0 ? d + 0.5f : d - 0.5f);
}

}  // namespace oe
