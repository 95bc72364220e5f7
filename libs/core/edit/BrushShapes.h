#pragma once
// Strategy interfaces for brushes: a shape says how far a voxel is from the brush surface and
// centre; a falloff turns the normalized distance into a weight. Adding one is adding a file in
// shapes/ or falloffs/, an enum value with its name, and a case in withBrushStrategies
// (BrushKernel.h), which is where a stroke's enum values become strategy objects.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>

namespace oe {

enum class BrushShape : uint8_t { Sphere, Cube };
// Weight by normalized distance t from the centre (0 at the centre, 1 at the radius):
// Constant 1; Cosine 0.5 * (1 + cos(pi t)); Linear 1 - t.
enum class Falloff : uint8_t { Constant, Cosine, Linear };

struct ShapeSample {
  float sdf;  // signed distance to the shape's surface, voxels, negative inside
  float t;    // normalized distance from the centre: 0 at the centre, 1 on the surface
};

class BrushShapeFn {
 public:
  virtual ~BrushShapeFn() = default;
  virtual ShapeSample sample(glm::vec3 offsetFromCentre, float radius) const = 0;
};

class FalloffFn {
 public:
  virtual ~FalloffFn() = default;
  // t in [0, 1): the weight there, in [0, 1]. Callers give 0 weight for t >= 1.
  virtual float weight(float t) const = 0;
};

// Names for scripts and the editor, in enum order (lower case).
inline constexpr std::array<const char*, 2> kBrushShapeNames{"sphere", "cube"};
inline constexpr std::array<const char*, 3> kFalloffNames{"constant", "cosine", "linear"};
std::optional<BrushShape> brushShapeByName(std::string_view name);
std::optional<Falloff> falloffByName(std::string_view name);

}  // namespace oe
