#pragma once
// One application of a brush: a shape and falloff (which voxels, with what weight), an operation
// (what happens to them) and parameters. validateStroke checks untrusted strokes; applyStroke
// changes the world.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "core/edit/BrushKernel.h"
#include "core/edit/BrushShapes.h"
#include "core/util/Result.h"
#include "core/voxel/World.h"

namespace oe {

enum class Operation : uint8_t { Add, Subtract, Paint, Smooth, Flatten, Noise };

inline constexpr float kMinBrushRadius = 0.5f;
inline constexpr float kMaxBrushRadius = 64.0f;

struct BrushStroke {
  Operation operation = Operation::Add;
  BrushShape shape = BrushShape::Sphere;
  Falloff falloff = Falloff::Cosine;
  glm::vec3 centre{0.0f};
  float radius = 8.0f;                      // voxels, kMinBrushRadius..kMaxBrushRadius
  float strength = 1.0f;                    // 0..1
  MaterialId material = 0;                  // Add: material of voxels that become solid; Paint: the paint
  glm::vec3 planeNormal{0.0f, 1.0f, 0.0f};  // Flatten: the plane through centre (need not be unit)
  uint32_t seed = 1;                        // Noise
};

// The stroke of a named brush (a row of the table in BrushPresets.cpp). Unknown names: nullopt.
std::optional<BrushStroke> brushPreset(std::string_view name);
std::optional<Operation> operationByName(std::string_view name);
// How an undo history names a stroke of the operation: "sculpt" (add, subtract), "paint", "smooth", ...
const char* strokeLabel(Operation op);

// Finite numbers, radius and strength in range, a non-zero flatten normal. The message names the
// offending parameter.
Status validateStroke(const BrushStroke& s);

// The voxels a stroke may change, before clipping: a box around the shape.
Box strokeBounds(const BrushStroke& s);
// Edits stay inside the world less its minimum-side faces, which are kept air so the terrain stays
// a closed solid (see generateWorld). The part of strokeBounds that is edited:
Box editableBox(const World& world, const Box& b);

// The brush's footprint: calls f(voxel, weight, shape sample) for every voxel of box (x fastest),
// weight = strength * falloff, 0 outside the shape. Operations are written on top of this.
template <class F>
void forEachWeightedVoxel(const BrushStroke& s, const Box& box, F&& f) {
  withBrushStrategies(s.shape, s.falloff, [&](const auto& shape, const auto& fall) {
    for (int z = box.min.z; z < box.max.z; ++z)
      for (int y = box.min.y; y < box.max.y; ++y)
        for (int x = box.min.x; x < box.max.x; ++x) {
          glm::vec3 p{float(x), float(y), float(z)};
          ShapeSample sh = shape.sample(p - s.centre, s.radius);
          float w = sh.t < 1.0f ? s.strength * fall.weight(sh.t) : 0.0f;
          f(IVec3(x, y, z), w, sh);
        }
  });
}

// Applies a valid stroke (asserted). Returns the box of voxels written (empty if the stroke lies
// outside the editable world). Marks the affected chunks dirty.
Box applyStroke(World& world, const BrushStroke& s);

}  // namespace oe
