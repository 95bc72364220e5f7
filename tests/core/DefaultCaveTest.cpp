// The default preset's walk-in cave from version 4: it winds from the mouth at the cliff's foot
// into a chamber under the plateau, with a floor and a roof; version 3's files keep their straight
// tunnel without one.
#include <gtest/gtest.h>

#include <queue>
#include <vector>

#include <glm/common.hpp>

#include "core/voxel/generators/Generator.h"
#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {

constexpr IVec3 kSize{256, 128, 256};

std::unique_ptr<World> defaultWorld(int version) {
  Box b = presetBounds("default", kSize);
  auto w = std::make_unique<World>(b);
  std::string err;
  auto g = makeGenerator("default", 1, b, &err, version);
  EXPECT_TRUE(g) << err;
  generateWorld(*w, *g);
  return w;
}

bool air(const World& w, IVec3 p) {
  return !w.get(p).solid();
}

// Whether some voxel above p in its column is solid (p lies under a roof).
bool covered(const World& w, IVec3 p) {
  for (int y = p.y + 1; y < w.bounds().max.y; ++y)
    if (w.get({p.x, y, p.z}).solid()) return true;
  return false;
}

TEST(DefaultCave, LeadsFromItsMouthIntoAChamberWithAFloorAndARoof) {
  auto w = defaultWorld(4);
  DefaultLandmarks at = defaultLandmarks(1, w->bounds(), 4);
  IVec3 c(glm::floor(at.chamber + glm::vec3(0.0f, 3.0f, 0.0f)));
  ASSERT_TRUE(air(*w, c)) << "the chamber's middle, 3 voxels over its floor";
  // A room: air at least 9 voxels to each side and 6 up, solid floor, and a roof over it.
  for (IVec3 d : {IVec3(1, 0, 0), IVec3(-1, 0, 0), IVec3(0, 0, 1), IVec3(0, 0, -1)})
    for (int k = 1; k <= 9; ++k)
      EXPECT_TRUE(air(*w, c + k * d)) << "along " << d.x << "," << d.z << " at " << k;
  for (int k = 1; k <= 6; ++k) EXPECT_TRUE(air(*w, c + IVec3(0, k, 0))) << k << " up";
  EXPECT_FALSE(air(*w, c - IVec3(0, 4, 0))) << "the floor";
  EXPECT_TRUE(covered(*w, c)) << "a roof over the chamber";
  // Reached from the mouth through covered air: the tunnel, not a hole from above.
  IVec3 start(glm::floor(at.caveMouth + 16.0f * at.caveInward + glm::vec3(0.0f, 4.0f, 0.0f)));
  ASSERT_TRUE(air(*w, start) && covered(*w, start)) << "inside the tunnel, past the cliff line";
  Box box{glm::min(start, c) - IVec3(24), glm::max(start, c) + IVec3(24)};
  box = box.intersect(w->bounds());
  std::vector<uint8_t> seen(size_t(box.volume()));
  auto index = [&](IVec3 p) {
    IVec3 s = box.size(), q = p - box.min;
    return size_t(q.x) + size_t(s.x) * (size_t(q.y) + size_t(s.y) * size_t(q.z));
  };
  std::queue<IVec3> todo;
  todo.push(start);
  seen[index(start)] = 1;
  bool reached = false;
  while (!todo.empty() && !reached) {
    IVec3 p = todo.front();
    todo.pop();
    for (IVec3 d : {IVec3(1, 0, 0), IVec3(-1, 0, 0), IVec3(0, 1, 0), IVec3(0, -1, 0), IVec3(0, 0, 1),
                    IVec3(0, 0, -1)}) {
      IVec3 q = p + d;
      if (!box.contains(q) || seen[index(q)] || !air(*w, q) || !covered(*w, q)) continue;
      seen[index(q)] = 1;
      reached |= q == c;
      todo.push(q);
    }
  }
  EXPECT_TRUE(reached) << "the chamber is reached from the mouth under the plateau";
}

TEST(DefaultCave, VersionThreeHasNoChamber) {
  auto w = defaultWorld(3);
  DefaultLandmarks at = defaultLandmarks(1, w->bounds(), 4);
  IVec3 c(glm::floor(at.chamber + glm::vec3(0.0f, 3.0f, 0.0f)));
  EXPECT_FALSE(air(*w, c + IVec3(0, 3, 0))) << "solid rock where version 4's chamber is";
}

}  // namespace
}  // namespace oe
