// Key bindings: defaults, names, rebinding from the settings file, and what is refused.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "editor/KeyBindings.h"
#include "editor/Settings.h"

namespace oe::editor {
namespace {

std::string idOf(const Command* c) {
  return c ? c->id : "(none)";
}

TEST(KeyBindings, ChordsParseAndPrintBothWays) {
  auto c = parseChord("Ctrl+Shift+Z");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->key, Key::Z);
  EXPECT_EQ(c->mods, kModCtrl | kModShift);
  EXPECT_EQ(chordName(*c), "Ctrl+Shift+Z");
  EXPECT_EQ(parseChord("f7")->key, Key::F7);
  EXPECT_EQ(parseChord("alt+pageup")->mods, kModAlt);
  EXPECT_EQ(chordName(*parseChord("alt+pageup")), "Alt+PageUp");
  EXPECT_EQ(parseChord("3")->key, Key::Num3);
  for (const char* bad : {"", "Ctrl+", "Hyper+Z", "F99", "Banana", "Ctrl+Shift"})
    EXPECT_FALSE(parseChord(bad)) << bad;
}

TEST(KeyBindings, DefaultsMatchTheEditorsShortcuts) {
  KeyBindings k;
  EXPECT_EQ(idOf(k.command(Key::Z, kModCtrl)), "undo");
  EXPECT_EQ(idOf(k.command(Key::Y, kModCtrl)), "redo");
  EXPECT_EQ(idOf(k.command(Key::Z, kModCtrl | kModShift)), "redo");
  EXPECT_EQ(idOf(k.command(Key::S, kModCtrl)), "save");
  EXPECT_EQ(idOf(k.command(Key::Q, kModCtrl)), "quit");
  EXPECT_EQ(idOf(k.command(Key::Num2, 0)), "mode_paint");
  EXPECT_FALSE(k.command(Key::S, 0));  // S alone flies back
  EXPECT_TRUE(k.holds(Move::Back, Key::S));
  EXPECT_TRUE(k.holds(Move::Faster, Key::RightShift));
  EXPECT_EQ(idOf(k.command(Key::Z, kModCtrl | 0x10)), "undo");  // caps lock and the like do not count
  EXPECT_EQ(k.label("undo"), "Ctrl+Z");
}

TEST(KeyBindings, TheSettingsRebindActionsAndReportWhatTheyCannotRead) {
  KeyBindings k;
  std::vector<std::string> problems;
  auto j = nlohmann::json::parse(R"({"undo": "Ctrl+U", "redo": ["Ctrl+R", "F9"], "forward": "Up",
      "mode_paint": "P", "save": "Ctrl+Banana", "teleport": "X", "frame": 7})");
  k.apply(j, &problems);
  EXPECT_EQ(idOf(k.command(Key::U, kModCtrl)), "undo");
  EXPECT_FALSE(k.command(Key::Z, kModCtrl));  // rebound, not added
  EXPECT_EQ(idOf(k.command(Key::F9, 0)), "redo");
  EXPECT_TRUE(k.holds(Move::Forward, Key::Up));
  EXPECT_FALSE(k.holds(Move::Forward, Key::W));
  EXPECT_EQ(idOf(k.command(Key::P, 0)), "mode_paint");
  EXPECT_EQ(idOf(k.command(Key::S, kModCtrl)), "save");  // the bad entry kept its default
  EXPECT_EQ(idOf(k.command(Key::F, 0)), "frame");
  ASSERT_EQ(problems.size(), 3u);
  // Written back out, the bindings read the same.
  KeyBindings again;
  again.apply(k.toJson(), nullptr);
  EXPECT_EQ(again.toJson(), k.toJson());
  problems.clear();
  k.apply(nlohmann::json::array(), &problems);
  EXPECT_EQ(problems.size(), 1u);
}

TEST(KeyBindings, SurviveASettingsFileRoundTrip) {
  // Not the process id alone: /tmp may be shared with processes of other PID namespaces.
  auto dir = std::filesystem::temp_directory_path() /
             ("oe-keys-" + std::to_string(::getpid()) + "-" +
              std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(dir / "outdoor-editor");
  setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  std::ofstream(dir / "outdoor-editor" / "settings.json")
      << R"({"windowWidth": 900, "keys": {"undo": "Ctrl+U"}})";
  Settings s = Settings::load();
  EXPECT_TRUE(s.problems.empty()) << (s.problems.empty() ? "" : s.problems[0]);
  EXPECT_EQ(s.windowWidth, 900);
  EXPECT_EQ(idOf(s.keys.command(Key::U, kModCtrl)), "undo");
  ASSERT_TRUE(s.save());
  Settings back = Settings::load();
  EXPECT_EQ(back.keys.toJson(), s.keys.toJson());
  std::ofstream(dir / "outdoor-editor" / "settings.json") << "{not json";
  Settings broken = Settings::load();
  EXPECT_EQ(broken.problems.size(), 1u);
  EXPECT_EQ(idOf(broken.keys.command(Key::Z, kModCtrl)), "undo");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace oe::editor
