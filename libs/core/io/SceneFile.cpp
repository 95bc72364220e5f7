#include "core/io/SceneFile.h"

#include "core/io/CameraBookmarks.h"

#include "core/scene/InstanceRotation.h"
#include "core/util/Files.h"

#include <sqlite3.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace oe {
namespace {

constexpr size_t kPayload = 2 * size_t(kChunkVoxels);

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
using Db = std::unique_ptr<sqlite3, DbCloser>;
struct StmtFinalizer {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Stmt = std::unique_ptr<sqlite3_stmt, StmtFinalizer>;

std::string dbError(sqlite3* db, const std::string& what) {
  return what + ": " + (db ? sqlite3_errmsg(db) : "no database");
}

bool exec(sqlite3* db, const char* sql, std::string* err) {
  char* msg = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &msg) == SQLITE_OK) return true;
  *err = msg ? msg : "unknown SQLite error";
  sqlite3_free(msg);
  return false;
}

Stmt prepare(sqlite3* db, const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) return nullptr;
  return Stmt(s);
}

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS chunks(
  cx INTEGER NOT NULL, cy INTEGER NOT NULL, cz INTEGER NOT NULL,
  kind INTEGER NOT NULL,     -- 0 uniform (density, material), 1 dense (payload: zstd frame)
  density INTEGER, material INTEGER, payload BLOB,
  PRIMARY KEY(cx, cy, cz)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS instances(
  id INTEGER PRIMARY KEY, type TEXT NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  yaw REAL NOT NULL DEFAULT 0, pitch REAL NOT NULL DEFAULT 0, roll REAL NOT NULL DEFAULT 0,
  scale REAL NOT NULL DEFAULT 1, seed INTEGER NOT NULL DEFAULT 0,
  qx REAL, qy REAL, qz REAL, qw REAL);
CREATE TABLE IF NOT EXISTS model_refs(name TEXT PRIMARY KEY, path TEXT NOT NULL) WITHOUT ROWID;
)";

Status writeChunks(sqlite3* db, World& world, bool onlyUnsaved, size_t* written, Progress* progress) {
  std::string err;
  Stmt put = prepare(
      db,
      "INSERT OR REPLACE INTO chunks(cx, cy, cz, kind, density, material, payload) VALUES(?,?,?,?,?,?,?)");
  Stmt del = prepare(db, "DELETE FROM chunks WHERE cx = ? AND cy = ? AND cz = ?");
  if (!put || !del) return Error{dbError(db, "cannot prepare the chunk statements")};
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, 3);
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, 1);  // damage inside a payload is detected
  std::vector<uint8_t> packed(ZSTD_compressBound(kPayload));
  Status result;
  progressBegin(progress, "Saving chunks", world.chunkCount());
  for (size_t i = 0; i < world.chunkCount() && result.ok(); ++i) {
    ChunkCoord c = world.chunkAt(i);
    progressAdvance(progress);
    if (onlyUnsaved && !world.isUnsaved(c)) continue;
    const Chunk& ch = *world.chunk(c);
    Voxel v;
    bool uniform = ch.allEqual(&v);
    sqlite3_stmt* s = (uniform && v == kAirVoxel) ? del.get() : put.get();  // air is implied
    sqlite3_reset(s);
    sqlite3_bind_int(s, 1, c.x);
    sqlite3_bind_int(s, 2, c.y);
    sqlite3_bind_int(s, 3, c.z);
    if (s == put.get()) {
      if (uniform) {
        sqlite3_bind_int(s, 4, 0);
        sqlite3_bind_int(s, 5, v.density);
        sqlite3_bind_int(s, 6, v.material);
        sqlite3_bind_null(s, 7);
      } else {
        size_t n = ZSTD_compress2(cctx, packed.data(), packed.size(), ch.rawBytes(), kPayload);
        sqlite3_bind_int(s, 4, 1);
        sqlite3_bind_null(s, 5);
        sqlite3_bind_null(s, 6);
        sqlite3_bind_blob(s, 7, packed.data(), int(n), SQLITE_TRANSIENT);
      }
    }
    if (sqlite3_step(s) != SQLITE_DONE) result = Error{dbError(db, "cannot write a chunk")};
    if (written) ++*written;
  }
  ZSTD_freeCCtx(cctx);
  return result;
}

Status writeMeta(sqlite3* db, const World& w, const SceneSettings& meta) {
  Stmt s = prepare(db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  if (!s) return Error{dbError(db, "cannot prepare the settings statement")};
  auto putInt = [&](const char* k, int64_t v) {
    sqlite3_reset(s.get());
    sqlite3_bind_text(s.get(), 1, k, -1, SQLITE_STATIC);
    sqlite3_bind_int64(s.get(), 2, v);
    return sqlite3_step(s.get()) == SQLITE_DONE;
  };
  auto putText = [&](const char* k, const std::string& v) {
    sqlite3_reset(s.get());
    sqlite3_bind_text(s.get(), 1, k, -1, SQLITE_STATIC);
    sqlite3_bind_text(s.get(), 2, v.c_str(), int(v.size()), SQLITE_TRANSIENT);
    return sqlite3_step(s.get()) == SQLITE_DONE;
  };
  auto putReal = [&](const char* k, double v) {
    sqlite3_reset(s.get());
    sqlite3_bind_text(s.get(), 1, k, -1, SQLITE_STATIC);
    sqlite3_bind_double(s.get(), 2, v);
    return sqlite3_step(s.get()) == SQLITE_DONE;
  };
  const Box& b = w.bounds();
  bool ok = putInt("format_version", kSceneFormatVersion) && putText("generator", meta.generator) &&
            putInt("seed", meta.seed) && putInt("min_x", b.min.x) && putInt("min_y", b.min.y) &&
            putInt("min_z", b.min.z) && putInt("max_x", b.max.x) && putInt("max_y", b.max.y) &&
            putInt("max_z", b.max.z) && putInt("chunk_edge", kChunkEdge) &&
            putReal("sun_azimuth", meta.sunAzimuthDegrees) &&
            putReal("sun_elevation", meta.sunElevationDegrees) &&
            putText("cameras", cameraBookmarksJson(meta.cameras));
  return ok ? Status{} : Status{Error{dbError(db, "cannot write the scene settings")}};
}

// Files written before the exact-rotation columns existed get them (empty) before an in-place save.
Status addMissingColumns(sqlite3* db) {
  Stmt info = prepare(db, "SELECT 1 FROM pragma_table_info('instances') WHERE name = 'qx'");
  if (!info) return Error{dbError(db, "cannot read the instance table")};
  if (sqlite3_step(info.get()) == SQLITE_ROW) return {};
  std::string err;
  if (!exec(db,
            "ALTER TABLE instances ADD COLUMN qx REAL; ALTER TABLE instances ADD COLUMN qy REAL; "
            "ALTER TABLE instances ADD COLUMN qz REAL; ALTER TABLE instances ADD COLUMN qw REAL;",
            &err))
    return Error{"cannot update the instance table: " + err};
  return {};
}

// Instances as rows (type by name, rotation as yaw, pitch, roll in degrees: R = Ry Rx Rz), and the
// user model types as catalog JSON in meta plus their files in model_refs.
Status writeObjects(sqlite3* db, const Scene& o, bool onlyUnsaved) {
  std::string err;
  if (!exec(db, onlyUnsaved ? "DELETE FROM model_refs;" : "DELETE FROM instances; DELETE FROM model_refs;",
            &err))
    return Error{"cannot write the models: " + err};
  Stmt put = prepare(
      db,
      "INSERT OR REPLACE INTO instances(id, type, x, y, z, yaw, pitch, roll, scale, seed, qx, qy, qz, qw) "
      "VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  Stmt ref = prepare(db, "INSERT OR REPLACE INTO model_refs(name, path) VALUES(?, ?)");
  Stmt meta = prepare(db, "INSERT OR REPLACE INTO meta(key, value) VALUES('catalog', ?)");
  Stmt del = prepare(db, "DELETE FROM instances WHERE id = ?");
  if (!put || !ref || !meta || !del) return Error{dbError(db, "cannot prepare the model statements")};
  std::string catalog = o.catalog.toJson(true);
  sqlite3_bind_text(meta.get(), 1, catalog.c_str(), int(catalog.size()), SQLITE_TRANSIENT);
  if (sqlite3_step(meta.get()) != SQLITE_DONE) return Error{dbError(db, "cannot write the model catalog")};
  for (const ModelType& t : o.catalog.types()) {
    if (t.source.kind != ModelSourceSpec::Kind::File) continue;
    sqlite3_reset(ref.get());
    sqlite3_bind_text(ref.get(), 1, t.name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(ref.get(), 2, t.source.path.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(ref.get()) != SQLITE_DONE) return Error{dbError(db, "cannot write a model reference")};
  }
  // In place: only the instances changed since the last save (rows replaced or deleted).
  if (onlyUnsaved)
    for (uint32_t id : o.instances.removedIds()) {
      sqlite3_reset(del.get());
      sqlite3_bind_int64(del.get(), 1, id);
      if (sqlite3_step(del.get()) != SQLITE_DONE) return Error{dbError(db, "cannot delete an instance")};
    }
  auto writeOne = [&](const Instance& i) -> Status {
    glm::vec3 e = instanceEuler(i.rotation);
    sqlite3_reset(put.get());
    sqlite3_bind_int64(put.get(), 1, i.id);
    const std::string& name = o.catalog[i.type].name;
    sqlite3_bind_text(put.get(), 2, name.c_str(), int(name.size()), SQLITE_STATIC);
    sqlite3_bind_double(put.get(), 3, i.position.x);
    sqlite3_bind_double(put.get(), 4, i.position.y);
    sqlite3_bind_double(put.get(), 5, i.position.z);
    sqlite3_bind_double(put.get(), 6, e.x);
    sqlite3_bind_double(put.get(), 7, e.y);
    sqlite3_bind_double(put.get(), 8, e.z);
    sqlite3_bind_double(put.get(), 9, i.scale);
    sqlite3_bind_int64(put.get(), 10, i.seed);
    // The exact rotation too (yaw, pitch, roll above are for people and other tools).
    sqlite3_bind_double(put.get(), 11, i.rotation.x);
    sqlite3_bind_double(put.get(), 12, i.rotation.y);
    sqlite3_bind_double(put.get(), 13, i.rotation.z);
    sqlite3_bind_double(put.get(), 14, i.rotation.w);
    if (sqlite3_step(put.get()) != SQLITE_DONE) return Error{dbError(db, "cannot write an instance")};
    return {};
  };
  if (onlyUnsaved) {
    for (uint32_t id : o.instances.unsavedIds())
      if (const Instance* i = o.instances.find(id))
        if (Status st = writeOne(*i); !st) return st;
  } else {
    for (const Instance& i : o.instances.all())
      if (Status st = writeOne(i); !st) return st;
  }
  return {};
}

// Reads what writeObjects wrote into `out`; nothing is trusted.
std::string readObjects(sqlite3* db, const Box& bounds, Scene& out) {
  Stmt m = prepare(db, "SELECT value FROM meta WHERE key = 'catalog'");
  if (!m) return sqlite3_errmsg(db);
  if (sqlite3_step(m.get()) == SQLITE_ROW) {
    if (sqlite3_column_type(m.get(), 0) != SQLITE_TEXT) return "the model catalog is not text";
    std::string text(reinterpret_cast<const char*>(sqlite3_column_text(m.get(), 0)),
                     size_t(sqlite3_column_bytes(m.get(), 0)));
    if (Status s = out.catalog.addJson(text); !s) return "its model catalog: " + s.error();
  }
  // Files from before the exact-rotation columns have yaw, pitch and roll only.
  Stmt hasQ = prepare(db, "SELECT 1 FROM pragma_table_info('instances') WHERE name = 'qw'");
  bool exact = hasQ && sqlite3_step(hasQ.get()) == SQLITE_ROW;
  Stmt q = prepare(
      db,
      exact
          ? "SELECT id, type, x, y, z, yaw, pitch, roll, scale, seed, qx, qy, qz, qw FROM instances"
          : "SELECT id, type, x, y, z, yaw, pitch, roll, scale, seed, NULL, NULL, NULL, NULL FROM instances");
  if (!q) return sqlite3_errmsg(db);
  glm::vec3 lo = glm::vec3(bounds.min) - 64.0f, hi = glm::vec3(bounds.max) + 64.0f;
  std::vector<std::string> names;
  for (const ModelType& t : out.catalog.types()) names.push_back(t.name);
  int rc;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    if (out.instances.size() >= kMaxSceneInstances) return "more than 20 million instances";
    for (int c = 2; c <= 8; ++c)
      if (sqlite3_column_type(q.get(), c) != SQLITE_FLOAT &&
          sqlite3_column_type(q.get(), c) != SQLITE_INTEGER)
        return "an instance has a non-numeric field";
    int64_t id = sqlite3_column_int64(q.get(), 0), seed = sqlite3_column_int64(q.get(), 9);
    if (id < 1 || id >= (int64_t(1) << 31)) return "an instance id is out of range";
    if (out.instances.find(uint32_t(id))) return "two instances have the same id";
    const unsigned char* tn = sqlite3_column_text(q.get(), 1);
    std::string type = tn ? reinterpret_cast<const char*>(tn) : "";
    auto it = std::find(names.begin(), names.end(), type);
    if (it == names.end()) return "an instance refers to the unknown model type '" + type.substr(0, 64) + "'";
    double v[7];
    for (int k = 0; k < 7; ++k) v[k] = sqlite3_column_double(q.get(), 2 + k);
    Instance inst;
    inst.id = uint32_t(id);
    inst.type = uint32_t(it - names.begin());
    inst.position = {float(v[0]), float(v[1]), float(v[2])};
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(v[k]) || inst.position[k] < lo[k] || inst.position[k] > hi[k])
        return "an instance lies outside the world";
    for (int k = 3; k < 6; ++k)
      if (!std::isfinite(v[k]) || std::fabs(v[k]) > 1e6) return "an instance has an invalid rotation";
    if (!(v[6] > 0.0 && v[6] <= 1e4)) return "an instance has an invalid scale";
    inst.rotation = instanceRotation({float(v[3]), float(v[4]), float(v[5])});
    if (sqlite3_column_type(q.get(), 10) != SQLITE_NULL) {
      double qv[4];
      for (int k = 0; k < 4; ++k) qv[k] = sqlite3_column_double(q.get(), 10 + k);
      double len = std::sqrt(qv[0] * qv[0] + qv[1] * qv[1] + qv[2] * qv[2] + qv[3] * qv[3]);
      if (!(std::fabs(len - 1.0) < 1e-3)) return "an instance has an invalid rotation";
      inst.rotation = glm::quat(float(qv[3]), float(qv[0]), float(qv[1]), float(qv[2]));
    }
    inst.scale = float(v[6]);
    inst.seed = uint32_t(uint64_t(seed));
    out.instances.add(inst);
  }
  if (rc != SQLITE_DONE) return sqlite3_errmsg(db);
  out.instances.takeChangedTypes();
  out.instances.clearUnsaved();  // the file holds them all
  return "";
}

Status writeAll(const std::string& path, Scene& scene, size_t* written, Progress* progress) {
  World& world = *scene.world;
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
  if (st.ok()) st = writeMeta(db.get(), world, scene.settings);
  if (st.ok()) st = writeChunks(db.get(), world, false, written, progress);
  if (st.ok()) st = writeObjects(db.get(), scene, false);
  if (st.ok() && !exec(db.get(), "COMMIT", &err)) st = Error{"cannot write '" + path + "': " + err};
  db.reset();
  if (st.ok() && std::rename(tmp.c_str(), path.c_str()) != 0)
    st = Error{"cannot write '" + path + "': " + std::strerror(errno)};
  if (st.ok()) syncParentDirectory(path);  // the rename itself survives a power loss
  if (!st.ok()) std::remove(tmp.c_str());
  return st;
}

}  // namespace

Status saveScene(const std::string& path, Scene& scene, SaveMode mode, Progress* progress, size_t* written) {
  World& world = *scene.world;
  Status st;
  if (written) *written = 0;
  if (mode == SaveMode::Full || mode == SaveMode::Copy) {
    st = writeAll(path, scene, written, progress);
  } else {
    sqlite3* raw = nullptr;
    if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
      std::string e = dbError(raw, "cannot open '" + path + "' to save");
      sqlite3_close_v2(raw);
      return Error{e};
    }
    Db db(raw);
    sqlite3_busy_timeout(db.get(), 2000);
    std::string err;
    // One transaction: either every changed chunk lands or none does.
    if (!exec(db.get(), "BEGIN IMMEDIATE", &err)) return Error{"cannot save '" + path + "': " + err};
    st = addMissingColumns(db.get());
    if (st.ok()) st = writeMeta(db.get(), world, scene.settings);
    if (st.ok()) st = writeChunks(db.get(), world, true, written, progress);
    if (st.ok()) st = writeObjects(db.get(), scene, true);
    if (st.ok() && !exec(db.get(), "COMMIT", &err)) st = Error{"cannot save '" + path + "': " + err};
    if (!st.ok()) exec(db.get(), "ROLLBACK", &err);
  }
  if (st.ok() && mode != SaveMode::Copy) {
    world.clearUnsaved();
    scene.instances.clearUnsaved();
  }
  return st;
}

Result<Scene> loadScene(const std::string& path, Progress* progress) {
  auto fail = [&](const std::string& why) { return Error{path + ": not a valid .oescene scene: " + why}; };
  // Read-write where possible: a save interrupted by a crash leaves a journal that SQLite rolls
  // back on the next open, which needs write access.
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    sqlite3_close_v2(raw);
    raw = nullptr;
    if (sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      std::string e = dbError(raw, "cannot open '" + path + "'");
      sqlite3_close_v2(raw);
      return Error{e};
    }
  }
  Db db(raw);
  sqlite3_busy_timeout(db.get(), 2000);
  auto intPragma = [&](const char* sql, int64_t* out) {
    Stmt s = prepare(db.get(), sql);
    if (!s || sqlite3_step(s.get()) != SQLITE_ROW) return false;
    *out = sqlite3_column_int64(s.get(), 0);
    return true;
  };
  int64_t appId = 0, version = 0;
  if (!intPragma("PRAGMA application_id", &appId)) return fail(sqlite3_errmsg(db.get()));
  if (appId != kSceneApplicationId) return fail("an SQLite database that is not an Outdoor Editor scene");
  if (!intPragma("PRAGMA user_version", &version)) return fail(sqlite3_errmsg(db.get()));
  if (version > kSceneFormatVersion)
    return Error{path + ": scene format version " + std::to_string(version) +
                 " is newer than this program supports (" + std::to_string(kSceneFormatVersion) +
                 "); update Outdoor Editor"};
  if (version < 1) return fail("format version " + std::to_string(version));

  // Settings.
  Stmt m = prepare(db.get(), "SELECT key, value FROM meta");
  if (!m) return fail(sqlite3_errmsg(db.get()));
  SceneSettings meta;
  int64_t v[6] = {0, 0, 0, 0, 0, 0};
  int have = 0;
  int64_t edge = 0;
  const char* names[6] = {"min_x", "min_y", "min_z", "max_x", "max_y", "max_z"};
  int rc;
  while ((rc = sqlite3_step(m.get())) == SQLITE_ROW) {
    std::string key = reinterpret_cast<const char*>(
        sqlite3_column_text(m.get(), 0) ? sqlite3_column_text(m.get(), 0) : (const unsigned char*)"");
    for (int i = 0; i < 6; ++i)
      if (key == names[i]) {
        if (sqlite3_column_type(m.get(), 1) != SQLITE_INTEGER) return fail(key + " is not an integer");
        v[i] = sqlite3_column_int64(m.get(), 1);
        have |= 1 << i;
      }
    if (key == "generator" && sqlite3_column_type(m.get(), 1) == SQLITE_TEXT)
      meta.generator = reinterpret_cast<const char*>(sqlite3_column_text(m.get(), 1));
    if (key == "seed") meta.seed = uint32_t(sqlite3_column_int64(m.get(), 1));
    if (key == "chunk_edge") edge = sqlite3_column_int64(m.get(), 1);
    if (key == "sun_azimuth" || key == "sun_elevation") {
      double d = sqlite3_column_double(m.get(), 1);
      bool az = key == "sun_azimuth";
      if (!std::isfinite(d) || (az ? std::fabs(d) > 3600.0 : std::fabs(d) > 90.0))
        return fail(key + " is out of range");
      (az ? meta.sunAzimuthDegrees : meta.sunElevationDegrees) = float(d);
    }
    if (key == "cameras") {
      const unsigned char* t = sqlite3_column_text(m.get(), 1);
      auto cams = parseCameraBookmarks(t ? reinterpret_cast<const char*>(t) : "");
      if (!cams) return fail(cams.error());
      meta.cameras = std::move(cams.value());
    }
  }
  if (rc != SQLITE_DONE) return fail(sqlite3_errmsg(db.get()));
  if (have != 63) return fail("the world bounds are missing");
  if (edge != kChunkEdge) return fail("chunk edge " + std::to_string(edge) + " (this program uses 32)");
  for (int64_t x : v)
    if (x < -(int64_t(1) << 24) || x > (int64_t(1) << 24)) return fail("world bounds out of range");
  Box b{{int(v[0]), int(v[1]), int(v[2])}, {int(v[3]), int(v[4]), int(v[5])}};
  if (const char* why = validateWorldBounds(b); *why) return fail(why);

  auto world = std::make_unique<World>(b);
  Stmt c = prepare(db.get(), "SELECT cx, cy, cz, kind, density, material, payload FROM chunks");
  if (!c) return fail(sqlite3_errmsg(db.get()));
  ZSTD_DCtx* dctx = ZSTD_createDCtx();
  std::string err;
  progressBegin(progress, "Loading chunks", world->chunkCount());  // at most one row per chunk
  while (err.empty() && (rc = sqlite3_step(c.get())) == SQLITE_ROW) {
    progressAdvance(progress);
    if (progressCancelled(progress)) {
      ZSTD_freeDCtx(dctx);
      return Error{kCancelled};
    }
    int64_t x = sqlite3_column_int64(c.get(), 0), y = sqlite3_column_int64(c.get(), 1),
            z = sqlite3_column_int64(c.get(), 2);
    if (x < INT32_MIN || x > INT32_MAX || y < INT32_MIN || y > INT32_MAX || z < INT32_MIN || z > INT32_MAX ||
        !world->containsChunk({int(x), int(y), int(z)})) {
      err = "a chunk lies outside the world bounds";
      break;
    }
    Chunk& ch = *world->chunk({int(x), int(y), int(z)});
    int64_t kind = sqlite3_column_int64(c.get(), 3);
    if (kind == 0) {
      int64_t d = sqlite3_column_int64(c.get(), 4), mat = sqlite3_column_int64(c.get(), 5);
      if (d < kDensityAir || d > kDensitySolid || mat < 0 || mat > 255)
        err = "a uniform chunk has an invalid value";
      else
        ch.fill({int8_t(d), MaterialId(mat)});
    } else if (kind == 1) {
      const void* p = sqlite3_column_blob(c.get(), 6);
      int n = sqlite3_column_bytes(c.get(), 6);
      if (!p || n <= 0 || ZSTD_getFrameContentSize(p, size_t(n)) != kPayload) {
        err = "a chunk payload has the wrong size";
        break;
      }
      size_t got = ZSTD_decompressDCtx(dctx, ch.mutableRawBytes(), kPayload, p, size_t(n));
      if (ZSTD_isError(got) || got != kPayload) err = "a chunk payload is damaged";
      ch.compact();
    } else {
      err = "unknown chunk kind " + std::to_string(kind);
    }
  }
  ZSTD_freeDCtx(dctx);
  if (!err.empty()) return fail(err);
  if (rc != SQLITE_DONE) return fail(sqlite3_errmsg(db.get()));
  world->markAllDirty();
  world->clearUnsaved();
  Scene out{std::move(world), std::move(meta)};
  if (std::string why = readObjects(db.get(), b, out); !why.empty()) return fail(why);
  return out;
}

Result<Scene> loadAnyScene(const std::string& path, Progress* progress) {
  char head[16] = {};
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    size_t n = std::fread(head, 1, sizeof head, f);
    std::fclose(f);
    if (n == sizeof head && std::memcmp(head, "SQLite format 3", 16) == 0) return loadScene(path, progress);
    return loadVoxelFile(path);
  }
  return Error{"cannot open '" + path + "': " + std::strerror(errno)};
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
