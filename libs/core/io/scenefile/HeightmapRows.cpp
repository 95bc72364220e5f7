#include "core/io/scenefile/HeightmapRows.h"

#include <zstd.h>

#include <cmath>
#include <vector>

#include "core/io/scenefile/RowChecksum.h"
#include "core/io/scenefile/SceneDb.h"

namespace oe::scenefile {
namespace {

int64_t rowChecksum(int64_t w, int64_t h, double cell, double vertical, std::string_view samples) {
  return RowChecksum().addInt(w).addInt(h).addReal(cell).addReal(vertical).addText(samples).value();
}

// The samples as they were read (value * 65535, little-endian 16-bit), which give back the same
// floats: every importer makes its values as sample / 65535.
std::vector<uint8_t> samplesOf(const HeightField& f) {
  std::vector<uint8_t> out(f.values.size() * 2);
  for (size_t i = 0; i < f.values.size(); ++i) {
    auto v = uint16_t(std::lround(double(f.values[i]) * 65535.0));
    out[2 * i] = uint8_t(v & 0xFF);
    out[2 * i + 1] = uint8_t(v >> 8);
  }
  return out;
}

}  // namespace

Status writeHeightmap(sqlite3* db, const HeightSource* s) {
  std::string err;
  if (!exec(db, "DELETE FROM heightmap", &err)) return Error{"cannot write the heightmap: " + err};
  if (!s) return {};
  std::vector<uint8_t> raw = samplesOf(s->field);
  std::vector<uint8_t> packed(ZSTD_compressBound(raw.size()));
  size_t n = ZSTD_compress(packed.data(), packed.size(), raw.data(), raw.size(), 3);
  if (ZSTD_isError(n)) return Error{"cannot compress the heightmap"};
  std::string_view samples(reinterpret_cast<const char*>(packed.data()), n);
  Stmt put = prepare(
      db, "INSERT INTO heightmap(id, width, height, cell, vertical, samples, crc) VALUES(1,?,?,?,?,?,?)");
  if (!put) return Error{dbError(db, "cannot prepare the heightmap statement")};
  const HeightField& f = s->field;
  sqlite3_bind_int64(put.get(), 1, f.width);
  sqlite3_bind_int64(put.get(), 2, f.height);
  sqlite3_bind_double(put.get(), 3, s->cellVoxels);
  sqlite3_bind_double(put.get(), 4, s->heightVoxels);
  sqlite3_bind_blob(put.get(), 5, samples.data(), int(samples.size()), SQLITE_STATIC);
  sqlite3_bind_int64(put.get(), 6, rowChecksum(f.width, f.height, s->cellVoxels, s->heightVoxels, samples));
  if (sqlite3_step(put.get()) != SQLITE_DONE) return Error{dbError(db, "cannot write the heightmap")};
  return {};
}

Result<std::shared_ptr<const HeightSource>> readHeightmap(sqlite3* db, const Box& bounds) {
  Stmt q = prepare(db, "SELECT width, height, cell, vertical, samples, crc FROM heightmap");
  if (!q) return Error{sqlite3_errmsg(db)};
  if (sqlite3_step(q.get()) != SQLITE_ROW) return Error{"the heightmap is missing"};
  int64_t w = sqlite3_column_int64(q.get(), 0), h = sqlite3_column_int64(q.get(), 1);
  double cell = sqlite3_column_double(q.get(), 2), vertical = sqlite3_column_double(q.get(), 3);
  std::string_view samples(static_cast<const char*>(sqlite3_column_blob(q.get(), 4)),
                           size_t(sqlite3_column_bytes(q.get(), 4)));
  if (sqlite3_column_type(q.get(), 5) != SQLITE_INTEGER ||
      sqlite3_column_int64(q.get(), 5) != rowChecksum(w, h, cell, vertical, samples))
    return Error{"the heightmap is damaged (its checksum does not match)"};
  if (w < 2 || h < 2 || w > 16384 || h > 16384) return Error{"the heightmap has an invalid size"};
  if (!(cell >= 0.125 && cell <= 64.0) || !(vertical >= 1.0 && vertical <= 4000.0))
    return Error{"the heightmap has an invalid scale"};
  size_t count = size_t(w) * size_t(h);
  if (samples.empty() || ZSTD_getFrameContentSize(samples.data(), samples.size()) != 2 * count)
    return Error{"the heightmap's samples have the wrong size"};
  std::vector<uint8_t> raw(2 * count);
  size_t got = ZSTD_decompress(raw.data(), raw.size(), samples.data(), samples.size());
  if (ZSTD_isError(got) || got != raw.size()) return Error{"the heightmap's samples are damaged"};
  auto s = std::make_shared<HeightSource>();
  s->field = {int(w), int(h), std::vector<float>(count)};
  for (size_t i = 0; i < count; ++i)
    s->field.values[i] = float(uint16_t(raw[2 * i] | (raw[2 * i + 1] << 8))) / 65535.0f;
  s->cellVoxels = float(cell);
  s->heightVoxels = float(vertical);
  if (heightmapBounds(s->field, s->cellVoxels, s->heightVoxels) != bounds)
    return Error{"the heightmap does not make the world's box"};
  return std::shared_ptr<const HeightSource>(std::move(s));
}

}  // namespace oe::scenefile
