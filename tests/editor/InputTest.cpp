// The project's own key names, and the autosave timer's rule.
#include <gtest/gtest.h>

#include "editor/AutosaveTimer.h"
#include "editor/Input.h"

namespace oe::editor {
namespace {

TEST(Input, EveryKeyHasANameThatReadsBack) {
  for (int k = int(Key::A); k <= int(Key::Slash); ++k) {
    std::string name = keyName(Key(k));
    ASSERT_NE(name, "?") << k;
    EXPECT_EQ(keyFromName(name), Key(k)) << name;
  }
  EXPECT_EQ(keyFromName("pageup"), Key::PageUp);
  EXPECT_EQ(keyFromName("f12"), functionKey(12));
  EXPECT_EQ(letterKey('Q'), Key::Q);
  EXPECT_EQ(digitKey(7), Key::Num7);
  EXPECT_FALSE(keyFromName("F26"));
  EXPECT_FALSE(keyFromName("Hyper"));
  EXPECT_EQ(keyName(Key::Unknown), "?");
}

TEST(AutosaveTimer, IsDueEveryIntervalWhileThereAreEditsNotInACopy) {
  using namespace std::chrono_literals;
  auto t0 = AutosaveTimer::Clock::now();
  AutosaveTimer a(t0);
  EXPECT_FALSE(a.due(t0 + 5s, 2, true)) << "no edit yet";
  a.edited();
  EXPECT_FALSE(a.due(t0 + 5s, 0, true)) << "off";
  EXPECT_FALSE(a.due(t0 + 5s, 2, false)) << "nothing unsaved";
  EXPECT_FALSE(a.due(t0 + 1s, 2, true)) << "too soon";
  EXPECT_TRUE(a.due(t0 + 5s, 2, true));
  EXPECT_FALSE(a.due(t0 + 6s, 2, true)) << "the interval counts from the last copy";
  a.saved();
  EXPECT_FALSE(a.due(t0 + 10s, 2, true)) << "copied: nothing new";
  a.edited();
  EXPECT_TRUE(a.due(t0 + 10s, 2, true));
}

}  // namespace
}  // namespace oe::editor
