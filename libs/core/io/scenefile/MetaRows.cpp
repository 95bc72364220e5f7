#include "core/io/scenefile/MetaRows.h"

#include <cmath>

#include "core/io/CameraBookmarks.h"
#include "core/io/SceneFile.h"
#include "core/io/scenefile/RowChecksum.h"
#include "core/io/scenefile/SceneDb.h"
#include "core/voxel/generators/Generator.h"

namespace oe::scenefile {
namespace {

class MetaWriter {
 public:
  explicit MetaWriter(sqlite3* db)
      : s_(prepare(db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)")) {}
  bool ready() const { return bool(s_); }
  bool putInt(const char* k, int64_t v) {
    return bind(k) && sqlite3_bind_int64(s_.get(), 2, v) == SQLITE_OK && step();
  }
  bool putReal(const char* k, double v) {
    return bind(k) && sqlite3_bind_double(s_.get(), 2, v) == SQLITE_OK && step();
  }
  bool putText(const char* k, const std::string& v) {
    return bind(k) &&
           sqlite3_bind_text(s_.get(), 2, v.c_str(), int(v.size()), SQLITE_TRANSIENT) == SQLITE_OK && step();
  }

 private:
  bool bind(const char* k) {
    sqlite3_reset(s_.get());
    return sqlite3_bind_text(s_.get(), 1, k, -1, SQLITE_STATIC) == SQLITE_OK;
  }
  bool step() { return sqlite3_step(s_.get()) == SQLITE_DONE; }
  Stmt s_;
};

void addValue(RowChecksum& h, sqlite3_stmt* s, int col) {
  switch (sqlite3_column_type(s, col)) {
    case SQLITE_INTEGER:
      h.addInt(sqlite3_column_int64(s, col));
      break;
    case SQLITE_FLOAT:
      h.addReal(sqlite3_column_double(s, col));
      break;
    case SQLITE_NULL:
      h.addNull();
      break;
    default:  // text and blobs by their bytes, told apart from each other
      h.addInt(sqlite3_column_type(s, col));
      h.addText(
          {static_cast<const char*>(sqlite3_column_blob(s, col)), size_t(sqlite3_column_bytes(s, col))});
  }
}

// The checksum over every meta row but the checksum itself, and every model_refs row.
Result<int64_t> metaDigest(sqlite3* db) {
  RowChecksum h;
  const char* tables[] = {"SELECT key, value FROM meta WHERE key <> 'checksum' ORDER BY key",
                          "SELECT name, path FROM model_refs ORDER BY name"};
  for (const char* sql : tables) {
    Stmt s = prepare(db, sql);
    if (!s) return Error{sqlite3_errmsg(db)};
    int rc;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
      addValue(h, s.get(), 0);
      addValue(h, s.get(), 1);
    }
    if (rc != SQLITE_DONE) return Error{sqlite3_errmsg(db)};
    h.addNull();  // between the tables
  }
  return h.value();
}

}  // namespace

Status writeMeta(sqlite3* db, const World& w, const SceneSettings& meta, Unlisted unlisted) {
  MetaWriter m(db);
  if (!m.ready()) return Error{dbError(db, "cannot prepare the settings statement")};
  const Box& b = w.bounds();
  bool ok = m.putInt("format_version", kSceneFormatVersion) && m.putText("generator", meta.generator) &&
            m.putInt("seed", meta.seed) && m.putInt("generator_version", meta.generatorVersion) &&
            m.putText("unlisted_chunks", unlisted == Unlisted::Generated ? "generated" : "air") &&
            m.putInt("min_x", b.min.x) && m.putInt("min_y", b.min.y) && m.putInt("min_z", b.min.z) &&
            m.putInt("max_x", b.max.x) && m.putInt("max_y", b.max.y) && m.putInt("max_z", b.max.z) &&
            m.putInt("chunk_edge", kChunkEdge) && m.putReal("sun_azimuth", meta.sunAzimuthDegrees) &&
            m.putReal("sun_elevation", meta.sunElevationDegrees) &&
            m.putText("cameras", cameraBookmarksJson(meta.cameras));
  return ok ? Status{} : Status{Error{dbError(db, "cannot write the scene settings")}};
}

Status writeProbe(sqlite3* db, int64_t probe) {
  MetaWriter m(db);
  if (!m.ready() || !m.putInt("generator_probe", probe))
    return Error{dbError(db, "cannot write the generator probe")};
  return {};
}

Status sealMeta(sqlite3* db) {
  MetaWriter m(db);
  if (!m.ready()) return Error{dbError(db, "cannot prepare the settings statement")};
  int64_t chunks = queryInt(db, "SELECT count(*) FROM chunks", -1);
  int64_t instances = queryInt(db, "SELECT count(*) FROM instances", -1);
  int64_t heightmaps = queryInt(db, "SELECT count(*) FROM heightmap", -1);
  if (chunks < 0 || instances < 0 || heightmaps < 0 || !m.putInt("chunk_rows", chunks) ||
      !m.putInt("instance_rows", instances) || !m.putInt("heightmap_rows", heightmaps))
    return Error{dbError(db, "cannot count the rows")};
  auto digest = metaDigest(db);
  if (!digest || !m.putInt("checksum", digest.value())) return Error{dbError(db, "cannot seal the settings")};
  return {};
}

namespace {

// One meta row into out; returns why it is bad, or "".
std::string readMetaRow(sqlite3_stmt* m, FileMeta& out, int64_t bounds[6], int& have, int64_t& edge) {
  static const char* kBounds[6] = {"min_x", "min_y", "min_z", "max_x", "max_y", "max_z"};
  std::string key(columnText(m, 0));
  int type = sqlite3_column_type(m, 1);
  int64_t i = sqlite3_column_int64(m, 1);
  for (int k = 0; k < 6; ++k)
    if (key == kBounds[k]) {
      if (type != SQLITE_INTEGER) return key + " is not an integer";
      bounds[k] = i;
      have |= 1 << k;
    }
  SceneSettings& s = out.settings;
  if (key == "generator" && type == SQLITE_TEXT) s.generator = std::string(columnText(m, 1)).substr(0, 255);
  if (key == "seed") {
    if (type != SQLITE_INTEGER || i < 0 || i > int64_t(UINT32_MAX))
      return "seed is not a 32-bit whole number";
    s.seed = uint32_t(i);
  }
  if (key == "chunk_edge") edge = i;
  if (key == "generator_version") out.generatorVersion = type == SQLITE_INTEGER ? i : -1;
  if (key == "format_version") out.formatVersion = type == SQLITE_INTEGER ? i : -1;
  if (key == "chunk_rows") out.chunkRows = i;
  if (key == "instance_rows") out.instanceRows = i;
  if (key == "heightmap_rows") out.heightmapRows = i;
  if (key == "generator_probe") {
    out.probeStored = type == SQLITE_INTEGER;
    out.generatorProbe = i;
  }
  if (key == "unlisted_chunks") {
    std::string_view v = type == SQLITE_TEXT ? columnText(m, 1) : std::string_view();
    if (v != "air" && v != "generated") return "unlisted_chunks is neither 'air' nor 'generated'";
    out.unlisted = v == "generated" ? Unlisted::Generated : Unlisted::Air;
    out.unlistedStored = true;
  }
  if (key == "sun_azimuth" || key == "sun_elevation") {
    double d = sqlite3_column_double(m, 1);
    bool az = key == "sun_azimuth";
    if (!std::isfinite(d) || (az ? std::fabs(d) > 3600.0 : std::fabs(d) > 90.0))
      return key + " is out of range";
    (az ? s.sunAzimuthDegrees : s.sunElevationDegrees) = float(d);
  }
  if (key == "cameras") {
    auto cams = parseCameraBookmarks(std::string(columnText(m, 1)));
    if (!cams) return cams.error();
    s.cameras = std::move(cams.value());
  }
  return "";
}

std::string checkBounds(const int64_t v[6], int have, int64_t edge, Box& out) {
  if (have != 63) return "the world bounds are missing";
  if (edge != kChunkEdge) return "chunk edge " + std::to_string(edge) + " (this program uses 32)";
  for (int k = 0; k < 6; ++k)
    if (v[k] < -(int64_t(1) << 24) || v[k] > (int64_t(1) << 24)) return "world bounds out of range";
  out = {{int(v[0]), int(v[1]), int(v[2])}, {int(v[3]), int(v[4]), int(v[5])}};
  const char* why = validateWorldBounds(out);
  return why;
}

}  // namespace

std::string readMeta(sqlite3* db, int64_t formatVersion, FileMeta& out) {
  if (formatVersion >= 2) {
    auto digest = metaDigest(db);
    if (!digest) return digest.error();
    int64_t stored = 0;
    Stmt c = prepare(db, "SELECT value FROM meta WHERE key = 'checksum'");
    if (!c || sqlite3_step(c.get()) != SQLITE_ROW || sqlite3_column_type(c.get(), 0) != SQLITE_INTEGER)
      return "the settings have no checksum";
    stored = sqlite3_column_int64(c.get(), 0);
    if (stored != digest.value()) return "the settings or model references are damaged (checksum mismatch)";
  }
  Stmt m = prepare(db, "SELECT key, value FROM meta");
  if (!m) return sqlite3_errmsg(db);
  int64_t bounds[6] = {0, 0, 0, 0, 0, 0}, edge = 0;
  int have = 0, rc;
  while ((rc = sqlite3_step(m.get())) == SQLITE_ROW)
    if (std::string why = readMetaRow(m.get(), out, bounds, have, edge); !why.empty()) return why;
  if (rc != SQLITE_DONE) return sqlite3_errmsg(db);
  if (formatVersion >= 2 && (out.chunkRows < 0 || out.instanceRows < 0 || out.heightmapRows < 0))
    return "the row counts are missing";
  // PRAGMA user_version is outside every checksum: the sealed copy in meta must agree with it, and
  // a file that says it is format 1 may not use what only format 2 has.
  if (formatVersion >= 2 && out.formatVersion != formatVersion) return "its format version is damaged";
  if (formatVersion >= 2 && !out.unlistedStored) return "unlisted_chunks is missing";
  if (formatVersion < 2 && (out.unlisted != Unlisted::Air || out.chunkRows >= 0 || out.generatorVersion != 0))
    return "a format 1 file with format 2 settings";
  return checkBounds(bounds, have, edge, out.bounds);
}

}  // namespace oe::scenefile
