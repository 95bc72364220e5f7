// Which terrain nodes cross-fade when the levels of detail change (render/scene/LodFades): a node
// replaced by its children, or children by their parent, fade over each other in complementary
// pixels; a node remade at its own level or with nothing under it swaps at once.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/scene/LodFades.h"

namespace oe::render {
namespace {

std::vector<LodNode> childrenOf(const LodNode& n) {
  std::vector<LodNode> out;
  for (int dz = 0; dz < 2; ++dz)
    for (int dx = 0; dx < 2; ++dx) out.push_back({n.level - 1, 2 * n.x + dx, 2 * n.z + dz});
  return out;
}

TEST(LodFades, ASplitFadesTheChildrenInAndTheParentOutInComplementaryPixels) {
  LodFades f(0.4);
  LodNode parent{3, 1, -2};
  std::vector<LodNode> kids = childrenOf(parent), removed{parent};
  EXPECT_TRUE(f.update(kids, removed, 10.0).empty()) << "the parent stays while it fades out";
  EXPECT_TRUE(f.active());
  for (double t : {10.0, 10.1, 10.2, 10.3}) {
    glm::vec2 in = f.window(LodFades::keyOf(kids[0]), t), out = f.window(LodFades::keyOf(parent), t);
    EXPECT_EQ(in.x, 0.0f);
    EXPECT_EQ(in.y, out.x) << "every threshold drawn by exactly one of them";
    EXPECT_EQ(out.y, 1.0f);
    EXPECT_NEAR(in.y, (t - 10.0) / 0.4, 1e-5);
  }
  EXPECT_TRUE(f.expired(10.39).empty());
  std::vector<ChunkCoord> gone = f.expired(10.4);
  EXPECT_EQ(gone, std::vector<ChunkCoord>{LodFades::keyOf(parent)});
  EXPECT_FALSE(f.active());
  EXPECT_EQ(f.window(LodFades::keyOf(kids[0]), 10.5), glm::vec2(0.0f, 1.0f));
}

TEST(LodFades, AMergeFadesTheParentIn) {
  LodFades f(0.4);
  LodNode parent{2, 0, 0};
  std::vector<LodNode> kids = childrenOf(parent), added{parent};
  EXPECT_TRUE(f.update(added, kids, 0.0).empty());
  EXPECT_EQ(f.window(LodFades::keyOf(parent), 0.2), glm::vec2(0.0f, 0.5f));
  EXPECT_EQ(f.window(LodFades::keyOf(kids[3]), 0.2), glm::vec2(0.5f, 1.0f));
  std::vector<ChunkCoord> gone = f.expired(1.0), want;
  for (const LodNode& k : kids) want.push_back(LodFades::keyOf(k));
  std::sort(gone.begin(), gone.end()), std::sort(want.begin(), want.end());
  EXPECT_EQ(gone, want);
}

TEST(LodFades, RemakesAndGroundWithNothingUnderItSwapAtOnce) {
  LodFades f(0.4);
  LodNode a{1, 4, 4}, far{1, 40, 40}, fresh{1, -9, 7};
  std::vector<LodNode> added{a, fresh}, removed{a, far};
  std::vector<ChunkCoord> now = f.update(added, removed, 0.0);
  EXPECT_EQ(now, std::vector<ChunkCoord>{LodFades::keyOf(far)}) << "nothing replaces it there";
  EXPECT_FALSE(f.active()) << "a remade at its own level, fresh over nothing";
  EXPECT_EQ(f.window(LodFades::keyOf(a), 0.1), glm::vec2(0.0f, 1.0f));
  EXPECT_EQ(f.window(LodFades::keyOf(fresh), 0.1), glm::vec2(0.0f, 1.0f));
}

TEST(LodFades, TurningBackMidwayFadesBackWithoutDroppingAnything) {
  LodFades f(0.4);
  LodNode parent{3, 0, 0};
  std::vector<LodNode> kids = childrenOf(parent), p{parent};
  f.update(kids, p, 0.0);
  // A quarter of the way, the camera turns back: the fade starts again the other way (the parent,
  // fading out, stays; the children fade out over it as it fades back in).
  EXPECT_TRUE(f.update(p, kids, 0.1).empty());
  EXPECT_EQ(f.window(LodFades::keyOf(parent), 0.2), glm::vec2(0.0f, 0.25f));
  EXPECT_EQ(f.window(LodFades::keyOf(kids[1]), 0.2), glm::vec2(0.25f, 1.0f));
  EXPECT_TRUE(f.expired(0.49).empty());
  std::vector<ChunkCoord> gone = f.expired(5.0);
  EXPECT_EQ(std::count(gone.begin(), gone.end(), LodFades::keyOf(parent)), 0) << "it is drawn again";
  EXPECT_EQ(gone.size(), 4u) << "the children went";
}

// A split while the last one still fades: the older fades under it end first (the parent goes,
// the other children are whole), so every pixel is drawn by one node throughout.
TEST(LodFades, AChangeOverARunningFadeEndsItFirst) {
  LodFades f(0.4);
  LodNode parent{3, 0, 0};
  std::vector<LodNode> kids = childrenOf(parent), p{parent};
  f.update(kids, p, 0.0);
  std::vector<LodNode> grandkids = childrenOf(kids[0]), k0{kids[0]};
  std::vector<ChunkCoord> gone = f.update(grandkids, k0, 0.2);
  EXPECT_EQ(gone, std::vector<ChunkCoord>{LodFades::keyOf(parent)});
  EXPECT_FALSE(f.fadingOut(LodFades::keyOf(parent)));
  for (int k = 1; k < 4; ++k) EXPECT_EQ(f.window(LodFades::keyOf(kids[k]), 0.3), glm::vec2(0.0f, 1.0f));
  EXPECT_EQ(f.window(LodFades::keyOf(kids[0]), 0.3), glm::vec2(0.25f, 1.0f));
  EXPECT_EQ(f.window(LodFades::keyOf(grandkids[2]), 0.3), glm::vec2(0.0f, 0.25f));
  // Remade at its own level while it fades in (new neighbours): the fade goes on.
  std::vector<LodNode> g2{grandkids[2]};
  EXPECT_TRUE(f.update(g2, g2, 0.3).empty());
  EXPECT_EQ(f.window(LodFades::keyOf(grandkids[2]), 0.4), glm::vec2(0.0f, 0.5f));
  std::vector<ChunkCoord> ended = f.finish();
  EXPECT_EQ(ended, std::vector<ChunkCoord>{LodFades::keyOf(kids[0])});
  EXPECT_FALSE(f.active());
}

TEST(LodFades, NoneFadeWithoutATime) {
  LodFades f(0.0);
  LodNode parent{3, 0, 0};
  std::vector<LodNode> kids = childrenOf(parent), p{parent};
  EXPECT_EQ(f.update(kids, p, 0.0), std::vector<ChunkCoord>{LodFades::keyOf(parent)});
  EXPECT_FALSE(f.active());
}

}  // namespace
}  // namespace oe::render
