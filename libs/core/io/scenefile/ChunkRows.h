#pragma once
// The chunks table: one row per stored chunk, uniform (a value) or dense (a zstd frame), each with
// a checksum over its values (format 2). Which chunks are stored depends on what unlisted chunks
// mean: air (every chunk that is not uniform air is stored) or generated (only edited chunks are
// stored; the rest is made again by the scene's generator). Internal to io.
#include <sqlite3.h>

#include <cstddef>
#include <string>
#include <vector>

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

// Whether a chunk is stored as a row: under Unlisted::Air every chunk but uniform air, under
// Unlisted::Generated every edited chunk (air too: it differs from what the generator makes).
bool storesChunk(const World& world, ChunkCoord c, Unlisted unlisted);

Status writeChunkRows(sqlite3* db, const World& world, ChunkWrite how, size_t* written, Progress* progress);

struct ChunkRead {
  bool checksums = true;  // format 2 rows carry them; format 1 rows do not
  // Format 1 with a preset: each row's chunk is also generated, and a row equal to it stays
  // unedited (so the next save drops it). The cost is in proportion to the rows the file holds.
  const Generator* compareWith = nullptr;
};

struct ChunkRows {
  size_t rows = 0;
  std::vector<uint8_t> listed;  // per chunk index: 1 where a row filled the chunk
};

// Reads every row into world, which must be all air (nothing trusted). Returns the rows read and
// the chunks they filled, or why the table is bad.
Result<ChunkRows> readChunkRows(sqlite3* db, World& world, ChunkRead how, Progress* progress);

}  // namespace oe::scenefile
