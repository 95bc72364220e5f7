#pragma once
// The chunks table: one row per stored chunk, uniform (a value) or dense (a zstd frame), each with
// a checksum over its values (format 2). Which chunks are stored depends on what unlisted chunks
// mean: air (every chunk that is not uniform air is stored) or generated (only edited chunks are
// stored; the rest is made again by the scene's generator). Internal to io.
#include <sqlite3.h>

#include <cstddef>
#include <string>

#include "core/util/Progress.h"
#include "core/util/Result.h"
#include "core/voxel/World.h"

namespace oe {
class Generator;
}

namespace oe::scenefile {

enum class Unlisted { Air, Generated };

struct ChunkWrite {
  Unlisted unlisted = Unlisted::Air;
  bool onlyUnsaved = false;  // in place: only the chunks marked unsaved (rows replaced or deleted)
};

Status writeChunkRows(sqlite3* db, const World& world, ChunkWrite how, size_t* written, Progress* progress);

struct ChunkRead {
  bool checksums = true;  // format 2 rows carry them; format 1 rows do not
  // With a generator, a row equal to what it makes for that chunk stays unedited. pregenerated:
  // the world holds its output already (Unlisted::Generated); else each row's chunk is generated
  // to compare (format 1, where the cost stays in proportion to the rows the file holds).
  const Generator* generator = nullptr;
  bool pregenerated = false;
};

// Reads every row into world (nothing trusted). Returns the rows read, or why the table is bad.
Result<size_t> readChunkRows(sqlite3* db, World& world, ChunkRead how, Progress* progress);

}  // namespace oe::scenefile
