// The stroke the tool in hand makes: the settings that turn a brush preset into an edit.
#include <gtest/gtest.h>

#include "core/voxel/Materials.h"
#include "editor/ToolStroke.h"

namespace oe::editor {
namespace {

const TerrainHit kHit{{1, 2, 3}, {0, 0.8f, 0.6f}, 10.0f, {0, 0, 0}};

int presetNamed(const char* name) {
  for (size_t i = 0; i < brushPresets().size(); ++i)
    if (std::string(brushPresets()[i].name) == name) return int(i);
  ADD_FAILURE() << name;
  return 0;
}

TEST(ToolStroke, TakesTheToolsSettingsAtTheHitPoint) {
  ToolSettings t;
  t.radius = 7.5f, t.strength = 0.3f, t.falloff = Falloff::Linear, t.material = 5;
  BrushStroke s = toolStroke(t, kHit, false);
  EXPECT_EQ(s.centre, kHit.position);
  EXPECT_EQ(s.radius, 7.5f);
  EXPECT_EQ(s.strength, 0.3f);
  EXPECT_EQ(s.falloff, Falloff::Linear);
  EXPECT_EQ(s.material, 5);
}

TEST(ToolStroke, ShiftSwapsAddAndSubtract) {
  ToolSettings t;
  t.brush = presetNamed("sphere-smooth");
  t.sculptOperation = Operation::Add;
  ASSERT_TRUE(toolBrush(t).sculptChoosesOperation);
  EXPECT_EQ(toolStroke(t, kHit, false).operation, Operation::Add);
  EXPECT_EQ(toolStroke(t, kHit, true).operation, Operation::Subtract);
  t.sculptOperation = Operation::Subtract;
  EXPECT_EQ(toolStroke(t, kHit, true).operation, Operation::Add);
}

TEST(ToolStroke, PaintAlwaysPaintsAndShiftDoesNotChangeIt) {
  ToolSettings t;
  t.mode = Mode::Paint;
  for (size_t b = 0; b < brushPresets().size(); ++b) {
    t.brush = int(b);
    EXPECT_EQ(toolStroke(t, kHit, false).operation, Operation::Paint) << brushPresets()[b].name;
    EXPECT_EQ(toolStroke(t, kHit, true).operation, Operation::Paint) << brushPresets()[b].name;
  }
}

TEST(ToolStroke, FlattenTakesThePlaneOfTheSurfaceHit) {
  ToolSettings t;
  for (size_t b = 0; b < brushPresets().size(); ++b) {
    t.brush = int(b);
    BrushStroke s = toolStroke(t, kHit, false);
    if (s.operation == Operation::Flatten) {
      EXPECT_EQ(s.planeNormal, kHit.normal);
      return;
    }
  }
  ADD_FAILURE() << "no flatten brush";
}

TEST(ToolStroke, CyclingWrapsAroundInEachMode) {
  ToolSettings t;
  t.mode = Mode::Place;
  cycleChoice(t, -1, 12);
  EXPECT_EQ(t.modelType, 11u);
  cycleChoice(t, 1, 12);
  EXPECT_EQ(t.modelType, 0u);
  t.mode = Mode::Sculpt;
  t.brush = int(brushPresets().size()) - 1;
  cycleChoice(t, 1, 12);
  EXPECT_EQ(t.brush, 0);
  t.mode = Mode::Paint;
  t.material = 0;
  cycleChoice(t, -1, 12);
  EXPECT_EQ(int(t.material), kMaterialCount - 1);
}

}  // namespace
}  // namespace oe::editor
