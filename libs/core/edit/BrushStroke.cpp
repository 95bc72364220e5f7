#include "core/edit/BrushStroke.h"

#include "core/edit/BrushPresets.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "core/util/Noise.h"

namespace oe {
namespace {

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

int clampDensity(float v) {
  return int(std::lround(std::clamp(v, float(kDensityAir), float(kDensitySolid))));
}

// Deterministic dither threshold in [0, 1) per voxel, for soft paint edges.
float dither(IVec3 p, uint32_t seed) {
  return float(noise::hash(p.x, p.y, p.z, seed ^ 0x5EEDu) >> 8) / 16777216.0f;
}

// How much a falloff brush adds per stroke at full weight and strength: 3 voxels.
constexpr float kAddRate = 3.0f * kDensityScale;

}  // namespace

const char* strokeLabel(Operation op) {
  switch (op) {
    case Operation::Paint:
      return "paint";
    case Operation::Smooth:
      return "smooth";
    case Operation::Flatten:
      return "flatten";
    case Operation::Noise:
      return "noise";
    default:
      return "sculpt";
  }
}

std::optional<Operation> operationByName(std::string_view n) {
  if (n == "add") return Operation::Add;
  if (n == "subtract") return Operation::Subtract;
  if (n == "paint") return Operation::Paint;
  if (n == "smooth") return Operation::Smooth;
  if (n == "flatten") return Operation::Flatten;
  if (n == "noise") return Operation::Noise;
  return std::nullopt;
}

std::optional<BrushStroke> brushPreset(std::string_view name) {
  const BrushPreset* p = findBrushPreset(name);
  if (!p) return std::nullopt;
  return presetStroke(*p);
}

Status validateStroke(const BrushStroke& s) {
  if (!finite(s.centre)) return Error{"brush centre must be finite numbers"};
  if (!std::isfinite(s.radius) || s.radius < kMinBrushRadius || s.radius > kMaxBrushRadius)
    return Error{"brush radius must be between 0.5 and 64 voxels"};
  if (!std::isfinite(s.strength) || s.strength < 0.0f || s.strength > 1.0f)
    return Error{"brush strength must be between 0 and 1"};
  if (s.operation == Operation::Flatten && (!finite(s.planeNormal) || glm::length(s.planeNormal) < 1e-6f))
    return Error{"flatten normal must be a finite, non-zero vector"};
  if (std::fabs(s.centre.x) > 1e7f || std::fabs(s.centre.y) > 1e7f || std::fabs(s.centre.z) > 1e7f)
    return Error{"brush centre is too far from the world"};
  return {};
}

Box strokeBounds(const BrushStroke& s) {
  // A cube's corners reach radius * sqrt(3) from the centre only along diagonals; its box is
  // centre +- radius either way.
  IVec3 lo(int(std::floor(s.centre.x - s.radius)) - 1, int(std::floor(s.centre.y - s.radius)) - 1,
           int(std::floor(s.centre.z - s.radius)) - 1);
  IVec3 hi(int(std::ceil(s.centre.x + s.radius)) + 2, int(std::ceil(s.centre.y + s.radius)) + 2,
           int(std::ceil(s.centre.z + s.radius)) + 2);
  return {lo, hi};
}

Box editableBox(const World& world, const Box& b) {
  Box editable{world.bounds().min + IVec3(1), world.bounds().max};
  return b.intersect(editable);
}

Box applyStroke(World& world, const BrushStroke& s) {
  assert(validateStroke(s).ok());
  Box box = editableBox(world, strokeBounds(s));
  if (box.empty()) return box;
  // Smoothing reads one voxel around the box.
  Box src = s.operation == Operation::Smooth ? Box{box.min - IVec3(1), box.max + IVec3(1)} : box;
  IVec3 n = src.size();
  thread_local std::vector<Voxel> in, out;
  in.resize(size_t(src.volume()));
  world.readVoxels(src, in.data());
  out.resize(size_t(box.volume()));
  glm::vec3 normal = s.operation == Operation::Flatten ? glm::normalize(s.planeNormal) : glm::vec3(0, 1, 0);
  auto at = [&](int x, int y, int z) -> const Voxel& {
    return in[size_t(x - src.min.x) +
              size_t(n.x) * (size_t(y - src.min.y) + size_t(n.y) * size_t(z - src.min.z))];
  };
  size_t o = 0;
  // Inlined into each of the kernel's shape and falloff variants (GCC would otherwise call it per voxel).
  forEachWeightedVoxel(
      s, box, [&](IVec3 ip, float w, const ShapeSample& sh) __attribute__((always_inline)) {
        const int x = ip.x, y = ip.y, z = ip.z;
        Voxel v = at(x, y, z);
        glm::vec3 p{float(x), float(y), float(z)};
        float d = float(v.density);
        switch (s.operation) {
          case Operation::Add:
          case Operation::Subtract: {
            bool add = s.operation == Operation::Add;
            float nd;
            if (s.falloff == Falloff::Constant) {
              // Union with (or removal of) the shape itself: its signed distance keeps the surface smooth.
              float shapeD =
                  std::clamp(-sh.sdf * float(kDensityScale), float(kDensityAir), float(kDensitySolid));
              float target = add ? std::max(d, shapeD) : std::min(d, -shapeD);
              nd = d + (target - d) * s.strength;
            } else {
              nd = d + (add ? 1.0f : -1.0f) * w * kAddRate;
            }
            int q = clampDensity(nd);
            if (add && q > kIsoValue && v.density <= kIsoValue) v.material = s.material;
            v.density = int8_t(q);
            break;
          }
          case Operation::Paint:
            if (w > 0.0f && w > dither({x, y, z}, s.seed)) v.material = s.material;
            break;
          case Operation::Smooth: {
            if (w <= 0.0f) break;
            int sum = 0;
            for (int dz = -1; dz <= 1; ++dz)
              for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) sum += at(x + dx, y + dy, z + dz).density;
            v.density = int8_t(clampDensity(d + (float(sum) / 27.0f - d) * w));
            break;
          }
          case Operation::Flatten: {
            if (w <= 0.0f) break;
            float plane = -glm::dot(p - s.centre, normal) * float(kDensityScale);  // solid below the plane
            float target = std::clamp(plane, float(kDensityAir), float(kDensitySolid));
            v.density = int8_t(clampDensity(d + (target - d) * w));
            break;
          }
          case Operation::Noise: {
            if (w <= 0.0f) break;
            float nz = noise::gradient3(p.x / 5.0f, p.y / 5.0f, p.z / 5.0f, s.seed);
            v.density = int8_t(clampDensity(d + w * nz * 2.5f * float(kDensityScale)));
            break;
          }
        }
        out[o++] = v;
      });
  world.writeVoxels(box, out.data());
  return box;
}

}  // namespace oe
