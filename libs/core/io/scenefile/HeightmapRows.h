#pragma once
// The heightmap table (format 2): the heightmap a world was imported from, one row, so that the
// file holds the field and the edited chunks instead of every voxel. Internal to io.
#include <sqlite3.h>

#include <memory>

#include "core/util/Result.h"
#include "core/voxel/generators/HeightmapGenerator.h"

namespace oe::scenefile {

// Replaces the table's rows with source (none when source is null).
Status writeHeightmap(sqlite3* db, const HeightSource* source);

// The one row, checked against its checksum and against the world box it must make.
Result<std::shared_ptr<const HeightSource>> readHeightmap(sqlite3* db, const Box& bounds);

}  // namespace oe::scenefile
