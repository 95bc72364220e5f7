// Camera bookmarks: Ctrl+F5..F8 store the view in the scene, F5..F8 go back to it.
#include "EditorFixture.h"

namespace oe::editor::testing {
namespace {

TEST_F(EditorTest, BookmarksStoreAndRestoreTheView) {
  Camera& cam = editor->camera().camera();
  Camera stored = cam;
  EXPECT_FALSE(editor->doc().modified());
  key(Key::F5, kModCtrl);
  EXPECT_EQ(editor->status, "camera bookmark F5 stored");
  EXPECT_TRUE(editor->doc().modified()) << "a bookmark is saved with the scene";
  ASSERT_EQ(editor->doc().settings().cameras.size(), 1u);
  EXPECT_EQ(editor->doc().settings().cameras[0].name, "F5");
  cam.position += glm::vec3(10, 5, -3), cam.yaw += 1.0f, cam.pitch -= 0.2f;
  key(Key::F5, kModCtrl);  // stored again: replaced, not added
  EXPECT_EQ(editor->doc().settings().cameras.size(), 1u);
  Camera moved = cam;
  cam = stored;
  key(Key::F5);
  EXPECT_EQ(cam.position, moved.position);
  EXPECT_EQ(cam.yaw, moved.yaw);
  EXPECT_EQ(cam.pitch, moved.pitch);
  key(Key::F6);
  EXPECT_EQ(cam.position, moved.position) << "no bookmark F6: the camera stays";
  EXPECT_EQ(editor->status, "no bookmark F6 (Ctrl+F6 stores one)");
}

}  // namespace
}  // namespace oe::editor::testing
