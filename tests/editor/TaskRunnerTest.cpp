// One long operation at a time: while it runs, edits and other operations are refused and say why.
#include <atomic>

#include "EditorFixture.h"

namespace oe::editor::testing {
namespace {

TEST_F(EditorTest, ABusyTaskRefusesAnotherAndEveryEdit) {
  std::atomic<bool> go{false};
  ASSERT_TRUE(editor->startTask("Waiting", [&](Progress&) {
    while (!go) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return BackgroundTask::Finish([this] { editor->status = "waited"; });
  }));
  EXPECT_FALSE(editor->startTask("Second", [](Progress&) { return BackgroundTask::Finish(); }));
  EXPECT_EQ(editor->status, "busy: Waiting (wait for it to finish)");
  editor->status.clear();
  click({0, kGround, 0});
  EXPECT_EQ(history().size(), 0u) << "no edit while a task runs";
  EXPECT_EQ(editor->status, "busy: Waiting (wait for it to finish)");
  editor->files().saveAs("/nonexistent/never.oescene");
  key(Key::F5, kModCtrl);  // storing a bookmark changes the scene too
  EXPECT_TRUE(editor->doc().settings().cameras.empty());
  EXPECT_FALSE(editor->pollTask());
  go = true;
  finishTask();
  EXPECT_FALSE(editor->tasks().busy());
  EXPECT_EQ(editor->status, "waited");
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0].rfind("task \"Waiting\" finished in ", 0), 0u) << log[0];
  click({0, kGround, 0});
  EXPECT_EQ(history().size(), 1u) << "edits again once it is done";
}

TEST_F(EditorTest, ATaskStartedMidDragEndsTheDragAsOneStep) {
  moveTo({-10, kGround, 0});
  press();
  moveTo({-4, kGround, 0});
  editor->files().saveAs((std::filesystem::temp_directory_path() / "oe-mid-drag.oescene").string());
  EXPECT_FALSE(editor->drag().active());
  moveTo({4, kGround, 0});  // no stamp: the drag ended
  release();
  finishTask();
  ASSERT_EQ(history().size(), 1u);
  EXPECT_EQ(history().label(0), "sculpt (2 stamps)");
  std::filesystem::remove(std::filesystem::temp_directory_path() / "oe-mid-drag.oescene");
}

TEST_F(EditorTest, OpeningAFileThatFailsKeepsTheDocument) {
  Document* before = &editor->doc();
  editor->files().open("/nonexistent/missing.oescene");
  EXPECT_TRUE(editor->tasks().busy());
  finishTask();
  EXPECT_EQ(&editor->doc(), before);
  EXPECT_EQ(view.replaced, 1) << "only the first document";
  EXPECT_FALSE(editor->status.empty());
}

}  // namespace
}  // namespace oe::editor::testing
