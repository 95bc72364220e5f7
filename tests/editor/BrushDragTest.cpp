// Brush drags through the editor's input, headless: real picks under the cursor, real edits.
#include "EditorFixture.h"

namespace oe::editor::testing {
namespace {

int stampsIn(const std::string& label) {
  size_t open = label.find('(');
  return open == std::string::npos ? 1 : std::atoi(label.c_str() + open + 1);
}

TEST_F(EditorTest, ADragOfStampsIsOneUndoStepAndLogsOnce) {
  key(Key::Num1);  // Sculpt
  moveTo({-24, kGround, 5});
  press();
  for (int i = 1; i <= 12; ++i) moveTo({-24.0f + 4.0f * float(i), kGround, 5});  // 4 m > the 1.5 m spacing
  release();
  ASSERT_EQ(history().size(), 1u);
  EXPECT_EQ(history().label(0), "sculpt (13 stamps)");
  EXPECT_EQ(log, std::vector<std::string>{"history: sculpt (13 stamps)"});
  for (float x = -20; x <= 20; x += 8) EXPECT_GT(groundAt(x, 5), kGround + 1.0f) << x;
  EXPECT_GT(view.chunkUpdates, 0) << "the view was told which chunks changed";
  key(Key::Z, kModCtrl);
  for (float x = -20; x <= 20; x += 8) EXPECT_NEAR(groundAt(x, 5), kGround, 0.3f) << "one undo takes it all";
}

TEST_F(EditorTest, StampsAlongADragAreSpacedByAFractionOfTheRadius) {
  key(Key::Num2);              // Paint: the ground stays where it is, so does the point picked
  editor->tool.radius = 6.0f;  // stamps 1.5 m apart
  moveTo({-6, kGround, 0});
  press();
  for (int i = 1; i <= 24; ++i) moveTo({-6.0f + 0.5f * float(i), kGround, 0});  // 12 m in 0.5 m steps
  release();
  ASSERT_EQ(history().size(), 1u);
  // The press, then one stamp each 1.5 m or so: a pick lands within a few cm of the point asked,
  // so a stamp may wait for the next 0.5 m step.
  int n = stampsIn(history().label(0));
  EXPECT_GE(n, 7) << history().label(0);
  EXPECT_LE(n, 9) << history().label(0);
  editor->tool.spacingFraction = 0.0f;
  moveTo({-6, kGround, 20});
  press();
  for (int i = 1; i <= 6; ++i) moveTo({-6.0f + 0.5f * float(i), kGround, 20});
  release();
  EXPECT_EQ(history().label(1), "paint (7 stamps)") << "no spacing: every move stamps";
}

TEST_F(EditorTest, ShiftInvertsTheClickAndAPlaceDragPlacesOnce) {
  click({-20, kGround, -5});
  click({20, kGround, -5}, kModShift);
  EXPECT_GT(groundAt(-20, -5), kGround + 1.0f) << "a hill";
  EXPECT_LT(groundAt(20, -5), kGround - 1.0f) << "Shift: a hole";
  key(Key::Num3);  // Place
  moveTo({-10, kGround, 10});
  press();
  for (int i = 1; i <= 5; ++i) moveTo({-10.0f + 3.0f * float(i), kGround, 10});
  release();
  EXPECT_EQ(editor->doc().instances().size(), 1u) << "single placements need a click each";
  EXPECT_EQ(history().size(), 3u);
}

TEST_F(EditorTest, AClickOffTheTerrainChangesNothing) {
  input->onCursor({5, 5}, 0);  // the sky
  EXPECT_FALSE(editor->hover);
  press();
  release();
  EXPECT_EQ(history().size(), 0u);
  EXPECT_TRUE(log.empty());
}

}  // namespace
}  // namespace oe::editor::testing
