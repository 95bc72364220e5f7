// The command table serves the menus, the key bindings and input scripts alike.
#include <set>

#include <nlohmann/json.hpp>

#include "EditorFixture.h"
#include "editor/InputScript.h"

namespace oe::editor::testing {
namespace {

TEST(Commands, IdsAreUniqueAndTheFileMenuKeepsItsOrder) {
  std::set<std::string> ids;
  std::vector<std::string> file;
  for (const Command& c : commands()) {
    EXPECT_TRUE(ids.insert(c.id).second) << c.id;
    EXPECT_TRUE(c.run || c.submenu != Submenu::None) << c.id;
    if (c.menu == Menu::File) file.push_back(c.label);
  }
  EXPECT_EQ(file,
            (std::vector<std::string>{"New...", "Open...", "Open Recent", "Save", "Save As...", "Recover",
                                      "Export glTF...", "Import heightmap...", "Import model...", "Quit"}));
  ASSERT_TRUE(findCommand("saveAs"));
  EXPECT_EQ(findCommand("saveAs")->input, CommandInput::Path);
  EXPECT_FALSE(findCommand("format-disk"));
}

TEST_F(EditorTest, KeysRunTheirCommandsUndoAndRedoLogTheHistory) {
  click({0, kGround, 0});
  key(Key::Z, kModCtrl);
  EXPECT_EQ(editor->status, "undone");
  key(Key::Z, kModCtrl | kModShift);
  EXPECT_EQ(editor->status, "redone");
  EXPECT_EQ(
      log, (std::vector<std::string>{"history: sculpt", "history: undone sculpt", "history: redone sculpt"}));
  key(Key::Num2);
  EXPECT_EQ(editor->tool.mode, Mode::Paint);
  key(Key::T);
  EXPECT_TRUE(editor->tool.scatter);
  key(Key::Q, kModCtrl);
  EXPECT_EQ(ui.quits, 1);
}

TEST_F(EditorTest, UndoIsDisabledWithNothingToUndo) {
  const Command& undo = *findCommand("undo");
  EXPECT_FALSE(commandEnabled(undo, *ctx));
  EXPECT_FALSE(runCommand(undo, *ctx));
  click({0, kGround, 0});
  EXPECT_TRUE(commandEnabled(undo, *ctx));
}

TEST_F(EditorTest, FileCommandsAskForWhatTheyWereNotGiven) {
  ASSERT_TRUE(editor->doc().path().empty());
  key(Key::S, kModCtrl);  // an untitled scene: Save asks where
  runCommand(*findCommand("open"), *ctx);
  runCommand(*findCommand("new"), *ctx);
  EXPECT_EQ(ui.asked, (std::vector<FileQuestion>{FileQuestion::SaveAs, FileQuestion::Open}));
  EXPECT_EQ(ui.newScene, 1);
  EXPECT_FALSE(editor->tasks().busy()) << "nothing started before the user answers";
  CommandArgs a;
  a.given = true, a.preset = "hills", a.size = {64, 64, 64}, a.seed = 3;
  runCommand(*findCommand("new"), *ctx, a);
  EXPECT_TRUE(editor->tasks().busy());
  finishTask();
  EXPECT_EQ(editor->doc().world().bounds().size(), IVec3(64, 64, 64));
  EXPECT_EQ(editor->doc().settings().generator, "hills");
  EXPECT_EQ(view.replaced, 2);
}

TEST_F(EditorTest, AScriptRunsCommandsByTheirIds) {
  click({0, kGround, 0});
  auto s = InputScript::parse(R"({"events": [{"menu": "undo"}, {"key": "3"}, {"key": "m"}, {"key": "n"},
      {"key": "n"}]})");
  ASSERT_TRUE(s) << s.error();
  ScriptHandlers h;
  h.key = [&](Key k, KeyAction a, int mods) { input->onKey(k, a, mods); };
  h.command = [&](const Command& c, const CommandArgs& a) { runCommand(c, *ctx, a); };
  for (int i = 0; i < 5 && !s.value().finished(); ++i) s.value().step(h);
  EXPECT_TRUE(s.value().finished());
  EXPECT_FALSE(history().canUndo()) << "undone by the script";
  EXPECT_EQ(editor->tool.mode, Mode::Place);
  EXPECT_EQ(editor->tool.modelType, uint32_t(editor->doc().catalog().size() - 1))
      << "M, N, N: one before the first";
}

TEST_F(EditorTest, AnyCommandCanBeRebound) {
  std::vector<std::string> problems;
  settings.keys.apply(nlohmann::json::parse(R"({"saveAs": "Ctrl+Shift+S", "undo": "F9"})"), &problems);
  EXPECT_TRUE(problems.empty());
  key(Key::S, kModCtrl | kModShift);
  EXPECT_EQ(ui.asked, std::vector<FileQuestion>{FileQuestion::SaveAs});
  EXPECT_EQ(settings.keys.label("saveAs"), "Ctrl+Shift+S");
  click({0, kGround, 0});
  key(Key::Z, kModCtrl);
  EXPECT_TRUE(history().canUndo()) << "Ctrl+Z no longer undoes";
  key(Key::F9);
  EXPECT_FALSE(history().canUndo());
}

}  // namespace
}  // namespace oe::editor::testing
