#pragma once
// The placed models (instances table, each row with a checksum in format 2) and the scene's own
// model types (catalog JSON in meta, their files in model_refs). Internal to io.
#include <sqlite3.h>

#include <string>

#include "core/scene/Scene.h"
#include "core/util/Result.h"

namespace oe::scenefile {

// onlyUnsaved: in place, only the instances changed since the last save (rows replaced or deleted).
Status writeObjects(sqlite3* db, const Scene& scene, bool onlyUnsaved);

// Reads what writeObjects wrote into out (nothing trusted); checksums: the rows carry them
// (format 2). Returns the instance rows read, or why the tables are bad.
Result<size_t> readObjects(sqlite3* db, bool checksums, Scene& out);

}  // namespace oe::scenefile
