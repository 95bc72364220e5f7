#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <sqlite3.h>

#include "MeshTestUtil.h"
#include "TerrainSculpt.h"
#include "core/image/Png.h"
#include "core/io/Heightmap.h"
#include "core/io/SceneFile.h"
#include "core/util/Files.h"

namespace oe {
namespace {

namespace fs = std::filesystem;

using test::surfaceY;

class HeightmapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("oe-hm-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* n) const { return (dir_ / n).string(); }
  fs::path dir_;
};

// A cone: 1 at the centre pixel (32, 32), 0 from 32 pixels away.
float cone(int i, int j) {
  return std::max(0.0f, 1.0f - std::hypot(float(i - 32), float(j - 32)) / 32.0f);
}

TEST_F(HeightmapTest, Sixteen_BitPngBecomesTerrainAtTheRightHeights) {
  Gray16 g{65, 65, 16, std::vector<uint16_t>(65 * 65)};
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i) g.pixels[size_t(j * 65 + i)] = uint16_t(std::lround(cone(i, j) * 65535));
  ASSERT_TRUE(writePngGray16(path("h.png"), g).ok());
  auto back = readPngGray(path("h.png"));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->bits, 16);
  EXPECT_EQ(back->pixels, g.pixels);
  auto f = readHeightmapPng(path("h.png"));
  ASSERT_TRUE(f.ok());
  auto w = worldFromHeightmap(f.value(), 40.0f, 1.0f);
  ASSERT_TRUE(w.ok()) << w.error();
  const Box& b = w->world->bounds();
  for (auto [i, j] : {std::pair{32, 32}, std::pair{40, 32}, std::pair{32, 50}, std::pair{5, 5}}) {
    int x = b.min.x + 1 + i, z = b.min.z + 1 + j;
    EXPECT_NEAR(surfaceY(*w->world, x, z), float(b.min.y + 2) + 40.0f * cone(i, j), 0.6f) << i << "," << j;
  }
}

// The scene file holds the heightmap and the edited chunks, not the voxels it makes.
TEST_F(HeightmapTest, AnImportedSceneIsStoredAsItsHeightmapPlusEdits) {
  HeightField f{97, 81, std::vector<float>(97 * 81)};
  for (int j = 0; j < 81; ++j)
    for (int i = 0; i < 97; ++i)
      f.values[size_t(j * 97 + i)] = float(std::lround(cone(i % 65, j % 65) * 65535)) / 65535.0f;
  auto w = worldFromHeightmap(f, 40.0f, 2.0f);
  ASSERT_TRUE(w) << w.error();
  Scene& s = w.value();
  ASSERT_TRUE(saveScene(path("h.oescene"), s, SaveMode::Full));
  auto back = loadScene(path("h.oescene"));
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->world->contentHash(), s.world->contentHash());
  EXPECT_EQ(back->world->editedChunkCount(), 0u);
  ASSERT_TRUE(back->settings.heightmap);
  EXPECT_EQ(back->settings.heightmap->field.values, f.values);
  EXPECT_LT(fs::file_size(path("h.oescene")), 64u * 1024u);  // the voxels are 2 MB and more
  // An edit is stored as its chunks; the heightmap stays.
  UndoStack undo;
  BrushStroke stroke = *brushPreset("sphere-full");
  stroke.centre = glm::vec3(s.world->bounds().min + s.world->bounds().max) * 0.5f;
  ASSERT_TRUE(test::sculpt(*back->world, undo, stroke));
  ASSERT_TRUE(saveScene(path("h.oescene"), back.value(), SaveMode::ChangedChunks));
  auto edited = loadScene(path("h.oescene"));
  ASSERT_TRUE(edited) << edited.error();
  EXPECT_EQ(edited->world->contentHash(), back->world->contentHash());
  EXPECT_NE(edited->world->contentHash(), s.world->contentHash());
  // A damaged or missing heightmap is refused.
  for (const char* sql : {"UPDATE heightmap SET cell = 3", "DELETE FROM heightmap",
                          "UPDATE heightmap SET samples = zeroblob(length(samples))"}) {
    fs::copy_file(path("h.oescene"), path("bad.oescene"), fs::copy_options::overwrite_existing);
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path("bad.oescene").c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql;
    sqlite3_close(db);
    auto r = loadScene(path("bad.oescene"));
    EXPECT_FALSE(r) << sql;
  }
}

TEST_F(HeightmapTest, EightBitPngAndRaw16AreRead) {
  Image8 im{16, 8, 1, std::vector<uint8_t>(16 * 8)};
  for (int i = 0; i < 128; ++i) im.pixels[size_t(i)] = uint8_t(i * 2);
  ASSERT_TRUE(writePng(path("h8.png"), im).ok());
  auto f8 = readHeightmapPng(path("h8.png"));
  ASSERT_TRUE(f8.ok()) << f8.error();
  EXPECT_EQ(f8->width, 16);
  EXPECT_NEAR(f8->values[127], 254.0f / 255.0f, 1e-4f);
  std::vector<uint8_t> raw(16 * 8 * 2);
  for (size_t i = 0; i < 128; ++i) raw[2 * i] = uint8_t(i), raw[2 * i + 1] = uint8_t(i);  // 257 * i
  ASSERT_TRUE(writeFileAtomic(path("h.raw"), raw.data(), raw.size()).ok());
  auto fr = readHeightmapRaw16(path("h.raw"), 16, 8);
  ASSERT_TRUE(fr.ok()) << fr.error();
  EXPECT_NEAR(fr->values[100], 257.0f * 100 / 65535.0f, 1e-5f);
  auto wrong = readHeightmapRaw16(path("h.raw"), 16, 9);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().find("bytes"), std::string::npos);
}

TEST_F(HeightmapTest, WrongImagesAndParametersAreRefused) {
  Image8 rgb{8, 8, 3, std::vector<uint8_t>(8 * 8 * 3, 100)};
  ASSERT_TRUE(writePng(path("rgb.png"), rgb).ok());
  auto r = readHeightmapPng(path("rgb.png"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("grayscale"), std::string::npos);
  ASSERT_TRUE(writeFileAtomic(path("junk.png"), "not a png", 9).ok());
  EXPECT_FALSE(readHeightmapPng(path("junk.png")).ok());
  EXPECT_FALSE(readHeightmapPng(path("missing.png")).ok());
  HeightField f{4, 4, std::vector<float>(16, 0.5f)};
  EXPECT_FALSE(worldFromHeightmap(f, NAN, 1.0f).ok());
  EXPECT_FALSE(worldFromHeightmap(f, 40.0f, 0.0f).ok());
  HeightField huge{16384, 16384, std::vector<float>(1, 0.0f)};
  auto big = worldFromHeightmap(huge, 100.0f, 64.0f);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().find("larger"), std::string::npos);
}

TEST_F(HeightmapTest, ExportThenImportKeepsTheSurface) {
  HeightField f{65, 65, std::vector<float>(65 * 65)};
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i) f.values[size_t(j * 65 + i)] = 0.2f + 0.5f * cone(i, j);
  auto w = worldFromHeightmap(f, 48.0f, 1.0f);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(exportHeightmap(*w->world, path("out.png"), path("splat.png")).ok());
  auto h = readHeightmapPng(path("out.png"));
  ASSERT_TRUE(h.ok()) << h.error();
  IVec3 n = w->world->bounds().size();
  EXPECT_EQ(h->width, n.x);
  EXPECT_EQ(h->height, n.z);
  auto splat = readPng(path("splat.png"));
  ASSERT_TRUE(splat.ok());
  EXPECT_EQ(splat->channels, 1);
  // Re-import with one pixel per voxel and the world's height: the same surface, within a voxel.
  auto again = worldFromHeightmap(h.value(), float(n.y), 1.0f);
  ASSERT_TRUE(again.ok());
  const Box& a = w->world->bounds();
  const Box& b2 = again->world->bounds();
  for (auto [x, z] : {std::pair{0, 0}, std::pair{5, -3}, std::pair{-12, 9}}) {
    float s1 = surfaceY(*w->world, x, z) - float(a.min.y);
    float s2 = surfaceY(*again->world, x - a.min.x + b2.min.x + 1, z - a.min.z + b2.min.z + 1) -
               float(b2.min.y) - 2.0f;
    EXPECT_NEAR(s1, s2, 1.0f) << x << "," << z;
  }
}

}  // namespace
}  // namespace oe
