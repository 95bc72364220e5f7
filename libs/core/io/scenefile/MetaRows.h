#pragma once
// The meta table: the scene's settings and world box as key/value rows, and (format 2) the row
// counts of chunks and instances and a checksum over meta and model_refs. Internal to io.
#include <sqlite3.h>

#include <cstdint>
#include <string>

#include "core/io/scenefile/ChunkRows.h"
#include "core/scene/Scene.h"
#include "core/util/Result.h"

namespace oe::scenefile {

// Writes the settings, the world box and what unlisted chunks mean.
Status writeMeta(sqlite3* db, const World& world, const SceneSettings& settings, Unlisted unlisted);
// The generator probe of a file whose unlisted chunks are generated (GeneratorProbe.h).
Status writeProbe(sqlite3* db, int64_t probe);
// Last in every save's transaction: counts the rows and seals meta and model_refs with a checksum.
Status sealMeta(sqlite3* db);

struct FileMeta {
  SceneSettings settings;
  Box bounds;
  Unlisted unlisted = Unlisted::Air;
  int64_t generatorVersion = 0;  // 0: none stored
  int64_t formatVersion = 0;     // the copy of PRAGMA user_version in meta
  bool unlistedStored = false;   // format 2 must say what unlisted chunks are
  bool probeStored = false;
  int64_t generatorProbe = 0;
  int64_t chunkRows = -1, instanceRows = -1, heightmapRows = -1;  // -1: not stored (format 1)
};

// Reads and checks meta (format 2: against its checksum first). Returns why it is bad, or "".
std::string readMeta(sqlite3* db, int64_t formatVersion, FileMeta& out);

}  // namespace oe::scenefile
