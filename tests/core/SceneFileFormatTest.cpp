// Format 2 of the scene file: worlds stored as their preset plus the edited chunks, every table
// checked on load, and format 1 files (tests/data/scene-v1.oescene, written by the format 1 writer,
// with scene-v1.json, its export-json from the same build) still opening.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>

#include "TerrainSculpt.h"
#include "core/io/SceneFile.h"
#include "core/io/SceneJson.h"
#include "core/io/scenefile/MetaRows.h"
#include "core/util/Files.h"
#include "core/voxel/generators/Generator.h"
#include "core/voxel/lod/LevelSource.h"

namespace oe {
namespace {
namespace fs = std::filesystem;

class SceneFileFormat : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("oe-format-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* n) const { return (dir_ / n).string(); }

  static Scene generated(const char* preset, IVec3 size, uint32_t seed) {
    Box b = presetBounds(preset, size);
    Scene s(std::make_unique<World>(b), {preset, seed});
    std::string err;
    generateWorld(*s.world, *makeGenerator(preset, seed, b, &err));
    return s;
  }
  static int64_t query(const std::string& file, const char* sql) {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    sqlite3_stmt* s = nullptr;
    int64_t v = -1;
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
      v = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    sqlite3_close(db);
    return v;
  }
  // Runs sql on the file; reseal: then seals meta again as a save would (so that only the rule
  // under test, not the checksum, can refuse the file).
  static bool run(const std::string& file, const char* sql, bool reseal = false) {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    bool ok = sqlite3_exec(db, sql, nullptr, nullptr, nullptr) == SQLITE_OK;
    if (ok && reseal) ok = scenefile::sealMeta(db).ok();
    sqlite3_close(db);
    return ok;
  }
  // The error of loading file after sql (and a reseal), or "" if it loads.
  std::string errorAfter(const char* sql, bool reseal) {
    fs::copy_file(path("d.oescene"), path("e.oescene"), fs::copy_options::overwrite_existing);
    EXPECT_TRUE(run(path("e.oescene"), sql, reseal)) << sql;
    auto r = loadScene(path("e.oescene"));
    if (r) return "";
    EXPECT_NE(r.error().find("not a valid .oescene"), std::string::npos) << r.error();
    return r.error();
  }
  fs::path dir_;
};

// Same terrain, settings, catalog and placed models, field by field.
void expectSameScene(const Scene& a, const Scene& b, const std::string& what) {
  EXPECT_EQ(a.world->bounds(), b.world->bounds()) << what;
  EXPECT_EQ(a.world->contentHash(), b.world->contentHash()) << what;
  EXPECT_EQ(a.settings.generator, b.settings.generator) << what;
  EXPECT_EQ(a.settings.seed, b.settings.seed) << what;
  EXPECT_EQ(a.settings.sunAzimuthDegrees, b.settings.sunAzimuthDegrees) << what;
  EXPECT_EQ(a.settings.sunElevationDegrees, b.settings.sunElevationDegrees) << what;
  EXPECT_EQ(a.settings.cameras, b.settings.cameras) << what;
  EXPECT_EQ(a.catalog.toJson(true), b.catalog.toJson(true)) << what;
  ASSERT_EQ(a.instances.size(), b.instances.size()) << what;
  for (const Instance& i : a.instances.all()) {
    const Instance* j = b.instances.find(i.id);
    ASSERT_TRUE(j) << what;
    EXPECT_EQ(a.catalog[i.type].name, b.catalog[j->type].name) << what;
    EXPECT_EQ(i.position, j->position) << what;
    EXPECT_EQ(i.rotation, j->rotation) << what;
    EXPECT_EQ(i.scale, j->scale) << what;
    EXPECT_EQ(i.seed, j->seed) << what;
  }
}

TEST_F(SceneFileFormat, AFormat1FileOpensAsItsJsonExportAndIsWrittenAsFormat2) {
  fs::copy_file(OE_TEST_DATA "/scene-v1.oescene", path("old.oescene"));
  ASSERT_EQ(query(path("old.oescene"), "PRAGMA user_version"), 1);
  auto old = loadScene(path("old.oescene"));
  ASSERT_TRUE(old) << old.error();
  auto json = importSceneJson(OE_TEST_DATA "/scene-v1.json");
  ASSERT_TRUE(json) << json.error();
  expectSameScene(json.value(), old.value(), "format 1 file against its JSON");
  ASSERT_GT(old->instances.size(), 50u);
  // Its preset is known, so the chunks still as generated are told from the edited ones.
  World& w = *old->world;
  EXPECT_GT(w.editedChunkCount(), 0u);
  EXPECT_LT(w.editedChunkCount(), w.chunkCount());
  // An in-place save of a format 1 file writes it whole, as format 2, holding only edited chunks.
  ASSERT_TRUE(saveScene(path("old.oescene"), old.value(), SaveMode::ChangedChunks));
  EXPECT_EQ(query(path("old.oescene"), "PRAGMA user_version"), 2);
  EXPECT_EQ(query(path("old.oescene"), "SELECT count(*) FROM chunks"), int64_t(w.editedChunkCount()));
  auto again = loadScene(path("old.oescene"));
  ASSERT_TRUE(again) << again.error();
  expectSameScene(json.value(), again.value(), "format 1 file saved as format 2");
}

TEST_F(SceneFileFormat, ANewSceneIsItsPresetAndIsGeneratedWhenOpened) {
  Box big = presetBounds("hills", {2048, 256, 2048});
  ASSERT_TRUE(writeNewScene(path("big.oescene"), {"hills", 5}, big));
  EXPECT_LT(fs::file_size(path("big.oescene")), 64u * 1024u);
  EXPECT_EQ(query(path("big.oescene"), "SELECT count(*) FROM chunks"), 0);
  Box small = presetBounds("default", {128, 64, 128});
  ASSERT_TRUE(writeNewScene(path("small.oescene"), {"default", 9}, small));
  auto r = loadScene(path("small.oescene"));
  ASSERT_TRUE(r) << r.error();
  Scene made = generated("default", {128, 64, 128}, 9);
  EXPECT_EQ(r->world->contentHash(), made.world->contentHash());
  EXPECT_EQ(r->world->editedChunkCount(), 0u);
  EXPECT_FALSE(writeNewScene(path("bad.oescene"), {"moon", 1}, small));
  EXPECT_FALSE(fs::exists(path("bad.oescene")));
}

TEST_F(SceneFileFormat, OnlyEditedChunksAreStoredAndTheRestIsGeneratedAgain) {
  Scene s = generated("hills", {128, 64, 128}, 4);
  size_t rows = 0;
  ASSERT_TRUE(saveScene(path("a.oescene"), s, SaveMode::Full, nullptr, &rows));
  EXPECT_EQ(rows, 0u);
  UndoStack undo;
  BrushStroke stroke = *brushPreset("sphere-smooth");
  stroke.centre = {40, 30, 40};
  stroke.radius = 6;
  ASSERT_TRUE(test::sculpt(*s.world, undo, stroke));
  // A chunk made uniform air by an edit is stored too: unlisted chunks are generated, not air.
  Box corner{s.world->bounds().min, s.world->bounds().min + IVec3(kChunkEdge)};
  std::vector<Voxel> air(size_t(corner.volume()), kAirVoxel);
  s.world->writeVoxels(corner, air.data());
  size_t edited = s.world->editedChunkCount();
  ASSERT_GE(edited, 2u);
  ASSERT_LT(edited, s.world->chunkCount() / 2);
  ASSERT_TRUE(saveScene(path("a.oescene"), s, SaveMode::ChangedChunks, nullptr, &rows));
  EXPECT_EQ(query(path("a.oescene"), "SELECT count(*) FROM chunks"), int64_t(edited));
  auto back = loadScene(path("a.oescene"));
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->world->contentHash(), s.world->contentHash());
  EXPECT_EQ(back->world->editedChunkCount(), edited);
  // A file written by another generator version, or by a build whose generator rounds otherwise
  // (its probe differs), cannot be made again: refused, not guessed.
  fs::copy_file(path("a.oescene"), path("d.oescene"));
  EXPECT_NE(errorAfter("UPDATE meta SET value = 99 WHERE key = 'generator_version'", true)
                .find("generator version"),
            std::string::npos);
  EXPECT_NE(errorAfter("UPDATE meta SET value = value + 1 WHERE key = 'generator_probe'", true).find("probe"),
            std::string::npos);
  // PRAGMA user_version is outside the checksums: a format 2 file that says it is format 1 is refused.
  EXPECT_NE(errorAfter("PRAGMA user_version = 1", false).find("format 2 settings"), std::string::npos);
  EXPECT_EQ(errorAfter("UPDATE meta SET value = value WHERE key = 'seed'", true), "");  // the control
}

// A file made with an older version of the presets keeps its terrain: its unedited chunks are
// made by that version when it opens, and saving it keeps the version.
TEST_F(SceneFileFormat, AFileOfAnOlderGeneratorVersionKeepsItsTerrain) {
  IVec3 size(128, 256, 128);
  Box b = presetBounds("hills", size);
  SceneSettings old("hills", 6);
  old.generatorVersion = 1;
  ASSERT_TRUE(writeNewScene(path("v1.oescene"), old, b));
  EXPECT_EQ(query(path("v1.oescene"), "SELECT value FROM meta WHERE key = 'generator_version'"), 1);
  auto opened = loadScene(path("v1.oescene"));
  ASSERT_TRUE(opened) << opened.error();
  EXPECT_EQ(opened->settings.generatorVersion, 1);
  auto made = [&](int version) {
    World w(b);
    generateWorld(w, *makeGenerator("hills", 6, b, nullptr, version));
    return w.contentHash();
  };
  ASSERT_NE(made(1), made(kGeneratorVersion));
  EXPECT_EQ(opened->world->contentHash(), made(1));
  // An edit saved in place leaves the rest to version 1 still.
  std::vector<Voxel> block(size_t(kChunkEdge * kChunkEdge * kChunkEdge), Voxel{kDensitySolid, 3});
  opened->world->writeVoxels({{0, 64, 0}, {32, 96, 32}}, block.data());
  ASSERT_TRUE(saveScene(path("v1.oescene"), opened.value(), SaveMode::ChangedChunks));
  EXPECT_EQ(query(path("v1.oescene"), "SELECT count(*) FROM chunks"), 1);
  auto again = loadScene(path("v1.oescene"));
  ASSERT_TRUE(again) << again.error();
  EXPECT_EQ(again->settings.generatorVersion, 1);
  EXPECT_EQ(again->world->contentHash(), opened->world->contentHash());
  // A new scene gets this build's version.
  ASSERT_TRUE(writeNewScene(path("new.oescene"), {"hills", 6}, b));
  EXPECT_EQ(query(path("new.oescene"), "SELECT value FROM meta WHERE key = 'generator_version'"),
            kGeneratorVersion);
}

TEST_F(SceneFileFormat, AnInPlaceSaveIntoAFileReplacedMeanwhileWritesItWhole) {
  Scene s = generated("hills", {96, 64, 96}, 4);
  ASSERT_TRUE(saveScene(path("a.oescene"), s, SaveMode::Full));
  auto r = loadScene(path("a.oescene"));
  ASSERT_TRUE(r) << r.error();
  // Replaced by another scene of the same box, with an edit of its own far from ours.
  Scene other = generated("flat", {96, 64, 96}, 1);
  UndoStack undo;
  BrushStroke bump = *brushPreset("sphere-full");
  bump.centre = {48, 17, 48};
  ASSERT_TRUE(test::sculpt(*other.world, undo, bump));
  ASSERT_TRUE(saveScene(path("a.oescene"), other, SaveMode::Full));
  BrushStroke stroke = *brushPreset("sphere-full");
  stroke.centre = {0, 30, 0};
  ASSERT_TRUE(test::sculpt(*r->world, undo, stroke));
  ASSERT_TRUE(saveScene(path("a.oescene"), r.value(), SaveMode::ChangedChunks));
  auto back = loadScene(path("a.oescene"));
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->settings.generator, "hills");
  EXPECT_EQ(back->world->contentHash(), r->world->contentHash());
}

TEST_F(SceneFileFormat, EditsKilometresApartSaveOnlyTheirChunks) {
  Scene s = generated("flat", {1024, 64, 1024}, 1);
  ASSERT_TRUE(saveScene(path("km.oescene"), s, SaveMode::Full));
  auto r = loadScene(path("km.oescene"));
  ASSERT_TRUE(r) << r.error();
  UndoStack undo;
  for (glm::vec3 at : {glm::vec3(-450, 17, -450), glm::vec3(450, 17, -400), glm::vec3(0, 17, 450)}) {
    BrushStroke stroke = *brushPreset("sphere-full");
    stroke.centre = at;
    stroke.radius = 8;
    ASSERT_TRUE(test::sculpt(*r->world, undo, stroke));
  }
  size_t unsaved = r->world->unsavedChunks().size(), written = 0;
  ASSERT_GE(unsaved, 3u);
  ASSERT_LE(unsaved, 3u * 8u);
  ASSERT_TRUE(saveScene(path("km.oescene"), r.value(), SaveMode::ChangedChunks, nullptr, &written));
  EXPECT_EQ(written, unsaved);
  EXPECT_EQ(query(path("km.oescene"), "SELECT count(*) FROM chunks"), int64_t(r->world->editedChunkCount()));
  auto back = loadScene(path("km.oescene"));
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->world->contentHash(), r->world->contentHash());
}

TEST_F(SceneFileFormat, DamageInAnyTableIsRefused) {
  Scene s = generated("hills", {96, 64, 96}, 2);
  Instance i;
  i.position = {10, 23.2f, 30};
  i.type = 2;
  s.instances.add(i);
  s.settings.cameras.push_back({"start", {1, 40, 2}, 0.5f, -0.2f, 60});
  ASSERT_TRUE(s.catalog.addJson(R"({"types": [{"name": "mine", "source": {"file": "mine.glb"}}]})"));
  Box corner{s.world->bounds().min, s.world->bounds().min + IVec3(kChunkEdge)};
  std::vector<Voxel> solid(size_t(corner.volume()), Voxel{kDensitySolid, 3});
  s.world->writeVoxels(corner, solid.data());  // one uniform row
  UndoStack undo;
  BrushStroke stroke = *brushPreset("sphere-smooth");
  stroke.centre = {0, 30, 0};
  ASSERT_TRUE(test::sculpt(*s.world, undo, stroke));  // dense rows
  ASSERT_TRUE(saveScene(path("d.oescene"), s, SaveMode::Full));
  ASSERT_TRUE(loadScene(path("d.oescene")));
  const std::pair<const char*, const char*> damage[] = {
      {"UPDATE instances SET y = 6.8e-38", "instance row is damaged"},
      {"UPDATE instances SET seed = 4", "instance row is damaged"},
      {"DELETE FROM instances", "instance rows are missing"},
      {"UPDATE chunks SET material = 4 WHERE kind = 0 AND material = 3", "chunk row is damaged"},
      {"UPDATE chunks SET cx = cx + 2 WHERE kind = 0 AND material = 3", "chunk row is damaged"},
      {"UPDATE chunks SET payload = zeroblob(length(payload)) WHERE kind = 1", "chunk row is damaged"},
      {"UPDATE chunks SET payload = x'00' WHERE kind = 0 AND material = 3", "malformed"},
      {"DELETE FROM chunks WHERE kind = 1", "chunk rows are missing"},
      {"UPDATE meta SET value = 10.5 WHERE key = 'sun_azimuth'", "settings or model references are damaged"},
      {"UPDATE meta SET value = '[]' WHERE key = 'cameras'", "settings or model references are damaged"},
      {"UPDATE meta SET value = 'flat' WHERE key = 'generator'", "settings or model references are damaged"},
      {"DELETE FROM meta WHERE key = 'chunk_rows'", "settings or model references are damaged"},
      {"UPDATE model_refs SET path = 'other.glb'", "settings or model references are damaged"},
      {"UPDATE meta SET value = replace(value, 'mine.glb', 'evil.glb') WHERE key = 'catalog'",
       "settings or model references are damaged"},
  };
  for (auto [sql, why] : damage) EXPECT_NE(errorAfter(sql, false).find(why), std::string::npos) << sql;
}

TEST_F(SceneFileFormat, AFlippedByteAnywhereGivesAnErrorOrTheSameScene) {
  Scene s = generated("hills", {64, 64, 64}, 6);
  for (int k = 0; k < 40; ++k) {
    Instance i;
    i.position = {float(k) - 20.0f, 23.2f + float(k % 5), float(k % 7)};
    i.type = uint32_t(k % 4);
    i.scale = 1.0f + 0.01f * float(k);
    i.seed = uint32_t(k * 77);
    s.instances.add(i);
  }
  s.settings.cameras.push_back({"start", {1, 40, 2}, 0.5f, -0.2f, 60});
  UndoStack undo;
  BrushStroke stroke = *brushPreset("sphere-smooth");
  stroke.centre = {0, 30, 0};
  ASSERT_TRUE(test::sculpt(*s.world, undo, stroke));
  ASSERT_TRUE(saveScene(path("good.oescene"), s, SaveMode::Full));
  auto bytes = readFileBytes(path("good.oescene"));
  ASSERT_TRUE(bytes);
  size_t loaded = 0;
  for (size_t at = 0; at < bytes->size(); at += bytes->size() / 1200 + 1) {
    std::vector<uint8_t> bad = bytes.value();
    bad[at] ^= uint8_t(1u << (at % 8));
    fs::remove(path("bad.oescene"));
    ASSERT_TRUE(writeFileAtomic(path("bad.oescene"), bad.data(), bad.size()));
    auto r = loadScene(path("bad.oescene"));
    if (!r) continue;
    ++loaded;
    expectSameScene(s, r.value(), "flip at " + std::to_string(at));
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(loaded, 0u);  // bytes SQLite never reads (free space) are harmless
}

}  // namespace
}  // namespace oe

namespace oe {
namespace {

// A world larger than can be generated whole (2^31 voxels): written as its preset plus one edited
// chunk, it opens with its edits only (WorldLoad::EditedOnly, for levels of detail) and is refused,
// with the reason and not as damaged, when asked for whole.
TEST_F(SceneFileFormat, AWorldTooLargeToHoldWholeOpensWithItsEditsOnly) {
  Box b = presetBounds("hills", {2048, 512, 2048});
  ASSERT_STREQ(validateWorldBounds(b), "");
  ASSERT_STREQ(validateWholeWorld(b), kTooLargeToHoldWhole);
  Scene s(std::make_unique<World>(b), {"hills", 5});
  World& w = *s.world;
  auto gen = makeGenerator("hills", 5, b, nullptr);
  for (size_t i = 0; i < w.chunkCount(); ++i) w.markGenerated(w.chunkAt(i));
  w.setGeneratedBy(gen->origin());
  std::vector<Voxel> block(size_t(kChunkEdge * kChunkEdge * kChunkEdge), Voxel{kDensitySolid, 3});
  Box edit{{64, 96, 64}, {96, 128, 96}};
  w.writeVoxels(edit, block.data());
  ASSERT_EQ(w.editedChunkCount(), 1u);
  ASSERT_TRUE(saveScene(path("big.oescene"), s, SaveMode::Full).ok());
  EXPECT_LT(fs::file_size(path("big.oescene")), 64u * 1024u);

  auto whole = loadScene(path("big.oescene"));
  ASSERT_FALSE(whole.ok());
  EXPECT_EQ(whole.error(), path("big.oescene") + ": " + kTooLargeToHoldWhole);

  auto edited = loadScene(path("big.oescene"), nullptr, WorldLoad::EditedOnly);
  ASSERT_TRUE(edited.ok()) << edited.error();
  const World& r = *edited->world;
  EXPECT_EQ(r.bounds(), b);
  EXPECT_EQ(r.editedChunkCount(), 1u);
  EXPECT_TRUE(r.isEdited(chunkOf(edit.min)));
  EXPECT_EQ(r.get({70, 100, 70}), (Voxel{kDensitySolid, 3}));
  EXPECT_EQ(r.generatedBy(), gen->origin());
  // What levels of detail read of it: the edit where it is, the preset elsewhere.
  LevelSource source(gen.get(), b, &r);
  Chunk atEdit, elsewhere, made;
  source.levelChunk(0, chunkOf(edit.min), atEdit);
  EXPECT_EQ(atEdit.get(6, 4, 6), (Voxel{kDensitySolid, 3}));
  source.levelChunk(0, {10, 2, 10}, elsewhere);
  gen->generateChunk({10, 2, 10}, made);
  for (int i = 0; i < kChunkEdge; ++i) EXPECT_EQ(elsewhere.get(i, i, i), made.get(i, i, i));
}

}  // namespace
}  // namespace oe
