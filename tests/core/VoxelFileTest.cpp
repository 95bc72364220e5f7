#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "core/io/VoxelFile.h"
#include "core/util/Files.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {

std::unique_ptr<World> smallWorld() {
  Box b = presetBounds("default", {96, 64, 96});
  auto w = std::make_unique<World>(b);
  std::string err;
  generateWorld(*w, *makeGenerator("default", 5, b, &err));
  return w;
}

std::string tempPath(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "-" + name)).string();
}

TEST(VoxelFile, RoundTripIsBitExact) {
  Scene sc(smallWorld(), {"default", 5});
  World* w = sc.world.get();
  std::string path = tempPath("roundtrip.oevox");
  ASSERT_TRUE(saveVoxelFile(path, sc).ok());
  auto r = loadVoxelFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->world->contentHash(), w->contentHash());
  EXPECT_EQ(r->world->bounds(), w->bounds());
  EXPECT_EQ(r->settings.generator, "default");
  EXPECT_EQ(r->settings.seed, 5u);
  EXPECT_EQ(r->world->stats().denseChunks, w->stats().denseChunks);  // uniform chunks stay compact
  std::remove(path.c_str());
}

TEST(VoxelFile, FileIsSmallComparedToRawVoxels) {
  Scene sc(smallWorld(), {"default", 5});
  World* w = sc.world.get();
  auto bytes = encodeVoxelFile(sc);
  // A small world is mostly surface; large ones compress further (see bench/RESULTS.md).
  EXPECT_LT(double(bytes.size()), 0.25 * 2.0 * double(w->bounds().volume()));
}

TEST(VoxelFile, EveryTruncationIsRejected) {
  Scene sc(smallWorld(), {"default", 5});
  auto bytes = encodeVoxelFile(sc);
  for (size_t n = 0; n < bytes.size(); n += (n < 256 ? 1 : 97)) {
    auto r = decodeVoxelFile(bytes.data(), n);
    ASSERT_FALSE(r.ok()) << "accepted a file cut at " << n << " of " << bytes.size() << " bytes";
    EXPECT_FALSE(r.error().empty());
  }
}

TEST(VoxelFile, FlippedBytesAreRejected) {
  Scene sc(smallWorld(), {"default", 5});
  auto bytes = encodeVoxelFile(sc);
  for (size_t i = 0; i < bytes.size(); i += (i < 512 ? 1 : 61)) {
    bytes[i] ^= 0x5A;
    auto r = decodeVoxelFile(bytes.data(), bytes.size());
    EXPECT_FALSE(r.ok()) << "accepted a flipped byte at " << i;
    bytes[i] ^= 0x5A;
  }
}

TEST(VoxelFile, NewerVersionSaysSo) {
  Scene sc(smallWorld(), {"default", 5});
  auto bytes = encodeVoxelFile(sc);
  bytes[8] = 99;  // the version field follows the 8-byte signature
  auto r = decodeVoxelFile(bytes.data(), bytes.size());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("newer"), std::string::npos) << r.error();
}

TEST(VoxelFile, ForeignAndMissingFilesGiveClearErrors) {
  const char text[] = "SQLite format 3\0 this is not a scene";
  auto r = decodeVoxelFile(reinterpret_cast<const uint8_t*>(text), sizeof text);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("signature"), std::string::npos);
  auto m = loadVoxelFile("/nonexistent/dir/scene.oevox");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().find("/nonexistent/dir/scene.oevox"), std::string::npos);
}

TEST(VoxelFile, FailedSaveLeavesTheOldFileIntact) {
  Scene sc(smallWorld(), {"default", 5});
  World* w = sc.world.get();
  std::string path = tempPath("keep.oevox");
  ASSERT_TRUE(saveVoxelFile(path, sc).ok());
  auto before = readFileBytes(path);
  ASSERT_TRUE(before);
  // A save of another world to the same path that cannot write its temporary file (a directory
  // stands in its place) fails, and the file keeps its old bytes.
  Scene other(std::make_unique<World>(w->bounds()), {"flat", 9});
  std::string tmp = path + ".tmp-" + std::to_string(getpid());
  ASSERT_TRUE(std::filesystem::create_directory(tmp));
  Status s = saveVoxelFile(path, other);
  std::filesystem::remove(tmp);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("cannot write"), std::string::npos) << s.error();
  auto after = readFileBytes(path);
  ASSERT_TRUE(after);
  EXPECT_EQ(after.value(), before.value());
  auto r = loadVoxelFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->world->contentHash(), w->contentHash());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace oe
