#include "core/io/SceneFile.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "core/io/SceneGenerator.h"
#include "core/io/scenefile/ChunkRows.h"
#include "core/io/scenefile/GeneratorProbe.h"
#include "core/io/scenefile/HeightmapRows.h"
#include "core/io/scenefile/MetaRows.h"
#include "core/io/scenefile/ObjectRows.h"
#include "core/io/scenefile/SceneDb.h"
#include "core/util/Files.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {
using namespace scenefile;

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS chunks(
  cx INTEGER NOT NULL, cy INTEGER NOT NULL, cz INTEGER NOT NULL,
  kind INTEGER NOT NULL,     -- 0 uniform (density, material), 1 dense (payload: zstd frame)
  density INTEGER, material INTEGER, payload BLOB,
  crc INTEGER NOT NULL,      -- checksum over the row's values
  PRIMARY KEY(cx, cy, cz)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS instances(
  id INTEGER PRIMARY KEY, type TEXT NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  yaw REAL NOT NULL DEFAULT 0, pitch REAL NOT NULL DEFAULT 0, roll REAL NOT NULL DEFAULT 0,
  scale REAL NOT NULL DEFAULT 1, seed INTEGER NOT NULL DEFAULT 0,
  qx REAL, qy REAL, qz REAL, qw REAL,
  crc INTEGER NOT NULL);     -- checksum over the row's values
CREATE TABLE IF NOT EXISTS model_refs(name TEXT PRIMARY KEY, path TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS heightmap(
  id INTEGER PRIMARY KEY, width INTEGER NOT NULL, height INTEGER NOT NULL,
  cell REAL NOT NULL, vertical REAL NOT NULL,
  samples BLOB NOT NULL,     -- zstd frame of width x height little-endian 16-bit samples
  crc INTEGER NOT NULL);
)";

// Generated when the world came from the scene's own preset and seed (or its heightmap) and some
// chunks are still as made: the file then stores only the edited chunks.
Unlisted unlistedFor(const Scene& scene) {
  const World& w = *scene.world;
  const SceneSettings& s = scene.settings;
  bool reproducible = !w.generatedBy().preset.empty() &&
                      w.generatedBy() == World::Origin{s.generator, s.seed, s.generatorVersion} &&
                      (s.generator != "heightmap" || s.heightmap);
  return reproducible && w.editedChunkCount() < w.chunkCount() ? Unlisted::Generated : Unlisted::Air;
}

// Everything but the transaction around it, for a full or an in-place save.
Status writeTables(sqlite3* db, Scene& scene, Unlisted unlisted, bool inPlace, size_t* written,
                   Progress* progress) {
  Status st = writeMeta(db, *scene.world, scene.settings, unlisted);
  if (st.ok()) st = writeChunkRows(db, *scene.world, {unlisted, inPlace}, written, progress);
  if (st.ok()) st = writeObjects(db, scene, inPlace);
  // The heightmap never changes once imported: an in-place save keeps the file's.
  bool heightmap = unlisted == Unlisted::Generated && scene.settings.generator == "heightmap";
  if (st.ok() && !inPlace) st = writeHeightmap(db, heightmap ? scene.settings.heightmap.get() : nullptr);
  // The probe depends on the generator and the box only: an in-place save keeps the file's.
  if (st.ok() && !inPlace && unlisted == Unlisted::Generated) {
    std::string err;
    auto gen = sceneGenerator(scene.settings, scene.world->bounds(), &err);
    st = gen ? writeProbe(db, generatorProbe(scene.world->bounds(), *gen)) : Status{Error{err}};
  }
  if (st.ok()) st = sealMeta(db);
  return st;
}

Status writeAll(const std::string& path, Scene& scene, size_t* written, Progress* progress) {
  std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::remove(tmp.c_str());
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(tmp.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    std::string e = dbError(raw, "cannot write '" + path + "'");
    sqlite3_close_v2(raw);
    return Error{e};
  }
  Db db(raw);
  std::string err;
  std::string pragmas = "PRAGMA application_id = " + std::to_string(kSceneApplicationId) +
                        "; PRAGMA user_version = " + std::to_string(kSceneFormatVersion) +
                        "; PRAGMA journal_mode = DELETE;";
  Status st;
  if (!exec(db.get(), pragmas.c_str(), &err) || !exec(db.get(), "BEGIN", &err) ||
      !exec(db.get(), kSchema, &err))
    st = Error{"cannot write '" + path + "': " + err};
  if (st.ok()) st = writeTables(db.get(), scene, unlistedFor(scene), false, written, progress);
  if (st.ok() && !exec(db.get(), "COMMIT", &err)) st = Error{"cannot write '" + path + "': " + err};
  db.reset();
  if (st.ok() && std::rename(tmp.c_str(), path.c_str()) != 0)
    st = Error{"cannot write '" + path + "': " + std::strerror(errno)};
  if (st.ok()) syncParentDirectory(path);  // the rename itself survives a power loss
  if (!st.ok()) std::remove(tmp.c_str());
  return st;
}

// Whether the file on disk holds what this scene was loaded from, as far as an in-place save
// relies on it: this format, the same box and generator, and the same meaning of unlisted chunks.
// A file replaced meanwhile (another `new`, a copy) is written whole instead of mixed.
bool sameScene(sqlite3* db, const Scene& scene, Unlisted unlisted) {
  int64_t version = queryInt(db, "PRAGMA user_version", 0);
  FileMeta fm;
  if (version != kSceneFormatVersion || !readMeta(db, version, fm).empty()) return false;
  const SceneSettings& s = scene.settings;
  return fm.unlisted == unlisted && fm.bounds == scene.world->bounds() &&
         fm.settings.generator == s.generator && fm.settings.seed == s.seed &&
         fm.generatorVersion == s.generatorVersion;
}

// Returns false (and changes nothing) when the file must be written whole instead (see sameScene).
bool saveInPlace(const std::string& path, Scene& scene, size_t* written, Progress* progress, Status& st) {
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    st = Error{dbError(raw, "cannot open '" + path + "' to save")};
    sqlite3_close_v2(raw);
    return true;
  }
  Db db(raw);
  sqlite3_busy_timeout(db.get(), 2000);
  std::string err;
  // One transaction: either every changed chunk lands or none does.
  if (!exec(db.get(), "BEGIN IMMEDIATE", &err)) {
    st = Error{"cannot save '" + path + "': " + err};
    return true;
  }
  Unlisted unlisted = unlistedFor(scene);
  if (!sameScene(db.get(), scene, unlisted)) {
    exec(db.get(), "ROLLBACK", &err);
    return false;
  }
  st = writeTables(db.get(), scene, unlisted, true, written, progress);
  if (st.ok() && !exec(db.get(), "COMMIT", &err)) st = Error{"cannot save '" + path + "': " + err};
  if (!st.ok()) exec(db.get(), "ROLLBACK", &err);
  return true;
}

}  // namespace

Status saveScene(const std::string& path, Scene& scene, SaveMode mode, Progress* progress, size_t* written) {
  Status st;
  if (written) *written = 0;
  bool done = mode == SaveMode::ChangedChunks && saveInPlace(path, scene, written, progress, st);
  if (!done) st = writeAll(path, scene, written, progress);
  if (st.ok() && mode != SaveMode::Copy) {
    scene.world->clearUnsaved();
    scene.instances.clearUnsaved();
  }
  return st;
}

StoredChunks storedChunks(const Scene& scene) {
  const World& w = *scene.world;
  StoredChunks out;
  Unlisted unlisted = unlistedFor(scene);
  bool generated = unlisted == Unlisted::Generated;
  for (size_t i = 0; i < w.chunkCount(); ++i) {
    if (storesChunk(w, w.chunkAt(i), unlisted))
      ++out.stored;
    else if (generated)
      ++out.generated;  // under Unlisted::Air, a chunk without a row is air: neither
  }
  return out;
}

Status writeNewScene(const std::string& path, const SceneSettings& settings, const Box& bounds) {
  if (const char* why = validateWorldBounds(bounds); *why) return Error{why};
  std::string err;
  auto gen = sceneGenerator(settings, bounds, &err);
  if (!gen) return Error{err};
  Scene scene(std::make_unique<World>(bounds), settings);
  World& w = *scene.world;
  for (size_t i = 0; i < w.chunkCount(); ++i) w.markGenerated(w.chunkAt(i));  // none stored
  w.setGeneratedBy(gen->origin());
  return saveScene(path, scene, SaveMode::Full);
}

namespace {

Result<Db> openForReading(const std::string& path) {
  // Read-write where possible: a save interrupted by a crash leaves a journal that SQLite rolls
  // back on the next open, which needs write access.
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK) return Db(raw);
  sqlite3_close_v2(raw);
  raw = nullptr;
  if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) return Db(raw);
  std::string e = dbError(raw, "cannot open '" + path + "'");
  sqlite3_close_v2(raw);
  return Error{e};
}

// The preset (or heightmap) that made the unedited chunks, if the file names one: required for
// Unlisted::Generated (and for exactly this generator version), optional for format 1 (whose
// chunks are then told edited or not).
Result<std::unique_ptr<Generator>> generatorOf(sqlite3* db, int64_t version, FileMeta& meta) {
  bool needed = meta.unlisted == Unlisted::Generated;
  // Format 1 stored no version: its files were written by builds making version 1.
  int64_t gv = meta.generatorVersion == 0 && version < 2 ? 1 : meta.generatorVersion;
  bool known = gv >= 1 && gv <= kGeneratorVersion;
  if (needed && !known)
    return Error{"its terrain generator version " + std::to_string(meta.generatorVersion) +
                 " is not one this program makes (1 to " + std::to_string(kGeneratorVersion) + ")"};
  // A file that needs no generator and names no version this program makes gets today's.
  meta.settings.generatorVersion = known ? int(gv) : kGeneratorVersion;
  if (version >= 2 && queryInt(db, "SELECT count(*) FROM heightmap", -1) != meta.heightmapRows)
    return Error{"heightmap rows are missing"};
  if (needed && meta.settings.generator == "heightmap") {
    auto source = readHeightmap(db, meta.bounds);
    if (!source) return Error{source.error()};
    meta.settings.heightmap = std::move(source.value());
  }
  std::string err;
  auto gen = sceneGenerator(meta.settings, meta.bounds, &err);
  if (!gen && needed) return Error{err};
  if (needed) {
    if (!meta.probeStored || generatorProbe(meta.bounds, *gen) != meta.generatorProbe)
      return Error{"this build does not generate the terrain of preset '" + meta.settings.generator +
                   "' as the one that saved the scene did (its generator probe differs)"};
  }
  return gen;
}

Result<Scene> readScene(sqlite3* db, int64_t version, Progress* progress, WorldLoad load) {
  FileMeta meta;
  if (std::string why = readMeta(db, version, meta); !why.empty()) return Error{why};
  bool generated = meta.unlisted == Unlisted::Generated;
  if (load == WorldLoad::Whole || !generated)
    if (const char* why = validateWholeWorld(meta.bounds); *why) return Error{why};
  auto gen = generatorOf(db, version, meta);
  if (!gen) return Error{gen.error()};
  // The rows first, then (Unlisted::Generated) the chunks they did not fill: the work of a load
  // is in proportion to what the file holds and what the world is, never to both at once.
  auto world = std::make_unique<World>(meta.bounds);
  auto rows = readChunkRows(db, *world, {version >= 2, version >= 2 ? nullptr : gen.value().get()}, progress);
  if (!rows) return Error{rows.error()};
  if (meta.chunkRows >= 0 && int64_t(rows->rows) != meta.chunkRows) return Error{"chunk rows are missing"};
  if (generated && load == WorldLoad::Whole) generateWorld(*world, *gen.value(), progress, &rows->listed);
  if (generated && load == WorldLoad::EditedOnly) {  // what has no row is the generator's, unmade
    for (size_t i = 0; i < world->chunkCount(); ++i)
      if (!rows->listed[i]) world->markGenerated(world->chunkAt(i));
    world->setGeneratedBy(gen.value()->origin());
  }
  if (progressCancelled(progress)) return Error{kCancelled};
  world->markAllDirty();
  world->clearUnsaved();
  Scene out{std::move(world), std::move(meta.settings)};
  auto instances = readObjects(db, version >= 2, out);
  if (!instances) return Error{instances.error()};
  if (meta.instanceRows >= 0 && int64_t(instances.value()) != meta.instanceRows)
    return Error{"instance rows are missing"};
  return out;
}

}  // namespace

Result<Scene> loadScene(const std::string& path, Progress* progress, WorldLoad load) {
  auto fail = [&](const std::string& why) { return Error{path + ": not a valid .oescene scene: " + why}; };
  auto db = openForReading(path);
  if (!db) return Error{db.error()};
  sqlite3* d = db.value().get();
  sqlite3_busy_timeout(d, 2000);
  int64_t appId = queryInt(d, "PRAGMA application_id", INT64_MIN),
          version = queryInt(d, "PRAGMA user_version", 0);
  if (appId == INT64_MIN) return fail(sqlite3_errmsg(d));
  if (appId != kSceneApplicationId) return fail("an SQLite database that is not an Outdoor Editor scene");
  if (version > kSceneFormatVersion)
    return Error{path + ": scene format version " + std::to_string(version) +
                 " is newer than this program supports (" + std::to_string(kSceneFormatVersion) +
                 "); update Outdoor Editor"};
  if (version < 1) return fail("format version " + std::to_string(version));
  auto scene = readScene(d, version, progress, load);
  if (!scene) {
    if (scene.error() == kCancelled) return Error{kCancelled};
    // A good file of a world too large to load whole is no damaged one: say only why.
    if (scene.error() == kTooLargeToHoldWhole) return Error{path + ": " + scene.error()};
    return fail(scene.error());
  }
  return scene;
}

Result<Scene> loadAnyScene(const std::string& path, Progress* progress, WorldLoad load) {
  char head[16] = {};
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    size_t n = std::fread(head, 1, sizeof head, f);
    std::fclose(f);
    if (n == sizeof head && std::memcmp(head, "SQLite format 3", 16) == 0)
      return loadScene(path, progress, load);
    return loadVoxelFile(path);
  }
  return Error{"cannot open '" + path + "': " + std::strerror(errno)};
}

Result<Scene> loadSceneAsEdited(const std::string& path, Progress* progress, bool* streamed) {
  auto r = loadAnyScene(path, progress);
  bool large = !r && r.error().ends_with(kTooLargeToHoldWhole);
  if (streamed) *streamed = large;
  if (large) r = loadAnyScene(path, progress, WorldLoad::EditedOnly);
  return r;
}

Status saveAnyScene(const std::string& path, Scene& scene, SaveMode mode, Progress* progress) {
  if (path.size() >= 6 && path.compare(path.size() - 6, 6, ".oevox") == 0) {
    if (std::string why = whyNotVoxelFile(scene); !why.empty()) return Error{"'" + path + "': " + why};
    Status s = saveVoxelFile(path, scene);
    if (s.ok()) scene.world->clearUnsaved();
    return s;
  }
  return saveScene(path, scene, mode, progress);
}

}  // namespace oe
