#include "core/io/scenefile/ChunkRows.h"

#include <tbb/parallel_for.h>
#include <zstd.h>

#include <cstring>
#include <vector>

#include "core/io/scenefile/RowChecksum.h"
#include "core/io/scenefile/SceneDb.h"
#include "core/voxel/generators/Generator.h"

namespace oe::scenefile {
namespace {

constexpr size_t kPayload = 2 * size_t(kChunkVoxels);

struct ChunkRow {
  ChunkCoord c;
  int64_t kind = 0, density = 0, material = 0;
  std::string_view payload = {};  // dense rows only
};

int64_t rowChecksum(const ChunkRow& r) {
  RowChecksum h;
  h.addInt(r.c.x).addInt(r.c.y).addInt(r.c.z).addInt(r.kind);
  if (r.kind == 0)
    h.addInt(r.density).addInt(r.material);
  else
    h.addText(r.payload);
  return h.value();
}

}  // namespace

bool storesChunk(const World& w, ChunkCoord c, Unlisted unlisted) {
  if (unlisted == Unlisted::Generated) return w.isEdited(c);
  Voxel v;
  return !(w.chunk(c)->allEqual(&v) && v == kAirVoxel);
}

namespace {

class RowWriter {
 public:
  explicit RowWriter(sqlite3* db) : db_(db) {
    put_ = prepare(db,
                   "INSERT OR REPLACE INTO chunks(cx, cy, cz, kind, density, material, payload, crc) "
                   "VALUES(?,?,?,?,?,?,?,?)");
    del_ = prepare(db, "DELETE FROM chunks WHERE cx = ? AND cy = ? AND cz = ?");
    ZSTD_CCtx_setParameter(cctx_, ZSTD_c_compressionLevel, 3);
    ZSTD_CCtx_setParameter(cctx_, ZSTD_c_checksumFlag, 1);
  }
  ~RowWriter() { ZSTD_freeCCtx(cctx_); }
  RowWriter(const RowWriter&) = delete;
  RowWriter& operator=(const RowWriter&) = delete;
  bool ready() const { return put_ && del_ && cctx_; }

  Status put(ChunkCoord c, const Chunk& ch) {
    ChunkRow r{c};
    Voxel v;
    if (ch.allEqual(&v)) {
      r.density = v.density;
      r.material = v.material;
    } else {
      size_t n = ZSTD_compress2(cctx_, packed_.data(), packed_.size(), ch.rawBytes(), kPayload);
      if (ZSTD_isError(n)) return Error{"cannot compress a chunk"};
      r.kind = 1;
      r.payload = {reinterpret_cast<const char*>(packed_.data()), n};
    }
    sqlite3_stmt* s = put_.get();
    sqlite3_reset(s);
    bindCoord(s, c);
    sqlite3_bind_int64(s, 4, r.kind);
    if (r.kind == 0) {
      sqlite3_bind_int64(s, 5, r.density);
      sqlite3_bind_int64(s, 6, r.material);
      sqlite3_bind_null(s, 7);
    } else {
      sqlite3_bind_null(s, 5);
      sqlite3_bind_null(s, 6);
      sqlite3_bind_blob(s, 7, r.payload.data(), int(r.payload.size()), SQLITE_STATIC);
    }
    sqlite3_bind_int64(s, 8, rowChecksum(r));
    return step(s);
  }
  Status remove(ChunkCoord c) {
    sqlite3_reset(del_.get());
    bindCoord(del_.get(), c);
    return step(del_.get());
  }

 private:
  static void bindCoord(sqlite3_stmt* s, ChunkCoord c) {
    sqlite3_bind_int(s, 1, c.x);
    sqlite3_bind_int(s, 2, c.y);
    sqlite3_bind_int(s, 3, c.z);
  }
  Status step(sqlite3_stmt* s) {
    if (sqlite3_step(s) != SQLITE_DONE) return Error{dbError(db_, "cannot write a chunk")};
    return {};
  }
  sqlite3* db_;
  Stmt put_, del_;
  ZSTD_CCtx* cctx_ = ZSTD_createCCtx();
  std::vector<uint8_t> packed_ = std::vector<uint8_t>(ZSTD_compressBound(kPayload));
};

}  // namespace

Status writeChunkRows(sqlite3* db, const World& world, ChunkWrite how, size_t* written, Progress* progress) {
  RowWriter rows(db);
  if (!rows.ready()) return Error{dbError(db, "cannot prepare the chunk statements")};
  progressBegin(progress, "Saving chunks", world.chunkCount());
  for (size_t i = 0; i < world.chunkCount(); ++i) {
    ChunkCoord c = world.chunkAt(i);
    progressAdvance(progress);
    if (how.onlyUnsaved ? !world.isUnsaved(c) : !storesChunk(world, c, how.unlisted)) continue;
    Status s = storesChunk(world, c, how.unlisted) ? rows.put(c, *world.chunk(c)) : rows.remove(c);
    if (!s) return s;
    if (written) ++*written;
  }
  return {};
}

namespace {

class RowReader {
 public:
  RowReader(World& w, ChunkRead how) : world_(w), how_(how), listed_(w.chunkCount(), 0) {
    if (how_.compareWith) world_.setGeneratedBy(how_.compareWith->origin());
  }
  std::vector<uint8_t> takeListed() { return std::move(listed_); }
  ~RowReader() { ZSTD_freeDCtx(dctx_); }
  RowReader(const RowReader&) = delete;
  RowReader& operator=(const RowReader&) = delete;

  // Checks and stores one row; returns why it is bad, or "".
  std::string read(sqlite3_stmt* q) {
    int64_t x = sqlite3_column_int64(q, 0), y = sqlite3_column_int64(q, 1), z = sqlite3_column_int64(q, 2);
    if (x < INT32_MIN || x > INT32_MAX || y < INT32_MIN || y > INT32_MAX || z < INT32_MIN || z > INT32_MAX ||
        !world_.containsChunk({int(x), int(y), int(z)}))
      return "a chunk lies outside the world bounds";
    ChunkRow r{{int(x), int(y), int(z)}, sqlite3_column_int64(q, 3)};
    if (std::string why = checkShape(q, r.kind); !why.empty()) return why;
    if (r.kind == 0) {
      r.density = sqlite3_column_int64(q, 4);
      r.material = sqlite3_column_int64(q, 5);
    } else {
      r.payload = {static_cast<const char*>(sqlite3_column_blob(q, 6)), size_t(sqlite3_column_bytes(q, 6))};
    }
    if (how_.checksums &&
        (sqlite3_column_type(q, 7) != SQLITE_INTEGER || sqlite3_column_int64(q, 7) != rowChecksum(r)))
      return "a chunk row is damaged (its checksum does not match)";
    uint8_t& seen = listed_[world_.chunkIndex(r.c)];
    if (seen) return "a chunk is stored twice";
    seen = 1;
    Chunk ch;
    if (std::string why = decode(r, ch); !why.empty()) return why;
    place(r.c, std::move(ch));
    return "";
  }

 private:
  // A uniform row has its value and no payload; a dense row the reverse.
  static std::string checkShape(sqlite3_stmt* q, int64_t kind) {
    bool value = sqlite3_column_type(q, 4) == SQLITE_INTEGER && sqlite3_column_type(q, 5) == SQLITE_INTEGER;
    bool noValue = sqlite3_column_type(q, 4) == SQLITE_NULL && sqlite3_column_type(q, 5) == SQLITE_NULL;
    if (kind == 0 && !(value && sqlite3_column_type(q, 6) == SQLITE_NULL))
      return "a uniform chunk row is malformed";
    if (kind == 1 && !(noValue && sqlite3_column_type(q, 6) == SQLITE_BLOB))
      return "a dense chunk row is malformed";
    return "";
  }
  std::string decode(const ChunkRow& r, Chunk& ch) {
    if (r.kind == 0) {
      if (r.density < kDensityAir || r.density > kDensitySolid || r.material < 0 || r.material > 255)
        return "a uniform chunk has an invalid value";
      ch.fill({int8_t(r.density), MaterialId(r.material)});
      return "";
    }
    if (r.kind != 1) return "unknown chunk kind " + std::to_string(r.kind);
    const void* p = r.payload.data();
    if (!p || r.payload.empty() || ZSTD_getFrameContentSize(p, r.payload.size()) != kPayload)
      return "a chunk payload has the wrong size";
    size_t got = ZSTD_decompressDCtx(dctx_, ch.mutableRawBytes(), kPayload, p, r.payload.size());
    if (ZSTD_isError(got) || got != kPayload) return "a chunk payload is damaged";
    ch.compact();
    return "";
  }
  // A chunk that equals what the generator makes stays unedited (so the next save can drop it).
  void place(ChunkCoord c, Chunk ch) {
    *world_.chunk(c) = std::move(ch);
    world_.markEdited(c);
    if (how_.compareWith) toCompare_.push_back(c);
  }

 public:
  // With compareWith: the rows read that equal what the generator makes become unedited (compared
  // in parallel, each task generating into its own chunk; marked after, as marking may change the
  // world's shared map of edited parts).
  void compareWithGenerator() {
    if (!how_.compareWith) return;
    std::vector<uint8_t> same(toCompare_.size(), 0);
    tbb::parallel_for(size_t(0), toCompare_.size(), [&](size_t i) {
      Chunk made;
      generateWorldChunk(world_.bounds(), *how_.compareWith, toCompare_[i], made);
      same[i] = sameVoxels(made, *world_.chunk(toCompare_[i]));
    });
    for (size_t i = 0; i < toCompare_.size(); ++i)
      if (same[i]) world_.markGenerated(toCompare_[i]);
  }

 private:
  static bool sameVoxels(const Chunk& a, const Chunk& b) {
    Voxel va, vb;
    bool ua = a.allEqual(&va), ub = b.allEqual(&vb);
    if (ua || ub) return ua && ub && va == vb;
    return std::memcmp(a.rawBytes(), b.rawBytes(), kPayload) == 0;
  }

  World& world_;
  ChunkRead how_;
  std::vector<uint8_t> listed_;
  std::vector<ChunkCoord> toCompare_;
  ZSTD_DCtx* dctx_ = ZSTD_createDCtx();
};

}  // namespace

Result<ChunkRows> readChunkRows(sqlite3* db, World& world, ChunkRead how, Progress* progress) {
  Stmt q =
      prepare(db, how.checksums ? "SELECT cx, cy, cz, kind, density, material, payload, crc FROM chunks"
                                : "SELECT cx, cy, cz, kind, density, material, payload, NULL FROM chunks");
  if (!q) return Error{sqlite3_errmsg(db)};
  RowReader reader(world, how);
  progressBegin(progress, "Loading chunks", world.chunkCount());  // at most one row per chunk
  size_t rows = 0;
  int rc;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    progressAdvance(progress);
    if (progressCancelled(progress)) return Error{kCancelled};
    if (std::string why = reader.read(q.get()); !why.empty()) return Error{why};
    ++rows;
  }
  if (rc != SQLITE_DONE) return Error{sqlite3_errmsg(db)};
  reader.compareWithGenerator();
  return ChunkRows{rows, reader.takeListed()};
}

}  // namespace oe::scenefile
