#include "core/edit/BrushPresets.h"

#include <array>

namespace oe {
namespace {

constexpr float kDrill = 1.5f;  // a narrow tunnel along the view ray

constexpr std::array<BrushPreset, 7> kPresets{{
    // name            shape               falloff            operation            fixed   add/sub
    {"sphere-full", BrushShape::Sphere, Falloff::Constant, Operation::Add, 0.0f, true},
    {"sphere-smooth", BrushShape::Sphere, Falloff::Cosine, Operation::Add, 0.0f, true},
    {"cube", BrushShape::Cube, Falloff::Constant, Operation::Add, 0.0f, true},
    {"drill", BrushShape::Sphere, Falloff::Constant, Operation::Subtract, kDrill, false},
    {"smooth", BrushShape::Sphere, Falloff::Cosine, Operation::Smooth, 0.0f, false},
    {"flatten", BrushShape::Sphere, Falloff::Cosine, Operation::Flatten, 0.0f, false},
    {"noise", BrushShape::Sphere, Falloff::Cosine, Operation::Noise, 0.0f, false},
}};

}  // namespace

std::span<const BrushPreset> brushPresets() {
  return kPresets;
}

const BrushPreset* findBrushPreset(std::string_view name) {
  for (const BrushPreset& p : kPresets)
    if (name == p.name) return &p;
  return nullptr;
}

BrushStroke presetStroke(const BrushPreset& p) {
  BrushStroke s;
  s.shape = p.shape;
  s.falloff = p.falloff;
  s.operation = p.operation;
  if (p.fixedRadius > 0.0f) s.radius = p.fixedRadius;
  return s;
}

}  // namespace oe
