#pragma once
// The editing modes (the thesis's oeEditingModes) and the settings of the tool in hand.
#include <cstdint>
#include <string>

#include "core/edit/BrushPresets.h"

namespace oe::editor {

enum class Mode : uint8_t { Sculpt, Paint, Place, Erase };
inline const char* modeName(Mode m) {
  switch (m) {
    case Mode::Sculpt:
      return "Sculpt";
    case Mode::Paint:
      return "Paint";
    case Mode::Place:
      return "Place";
    case Mode::Erase:
      return "Erase";
  }
  return "?";
}

struct ToolSettings {
  Mode mode = Mode::Sculpt;
  int brush = 1;  // index into brushPresets(): sphere-smooth
  Operation sculptOperation = Operation::Add;
  float radius = 6.0f, strength = 0.6f;
  Falloff falloff = Falloff::Cosine;
  MaterialId material = 2;  // rock
  uint32_t modelType = 0;
  bool scatter = false;           // Place: a scatter brush instead of single clicks
  float scatterDensity = -1;      // < 0: the type's default
  float spacingFraction = 0.25f;  // stroke stamps are this fraction of the radius apart
};

inline const BrushPreset& toolBrush(const ToolSettings& t) {
  return brushPresets()[size_t(t.brush)];
}
// The radius a stroke of the tool has: the brush's own where it has one (the drill sculpts a
// narrow tunnel), else the tool's.
inline float toolRadius(const ToolSettings& t) {
  const BrushPreset& b = toolBrush(t);
  return t.mode == Mode::Sculpt && b.fixedRadius > 0.0f ? b.fixedRadius : t.radius;
}

// The next (step 1) or previous (-1) choice of the mode in hand, wrapping around: the model type
// (Place, of `modelTypes`), the material (Paint) or the brush (Sculpt, Erase).
void cycleChoice(ToolSettings& t, int step, uint32_t modelTypes);

}  // namespace oe::editor
