#pragma once
// Whole-file reads and atomic writes with clear error messages.
#include <cstdint>
#include <string>
#include <vector>

#include "core/util/Result.h"

namespace oe {

// Reads a regular file of at most maxBytes.
Result<std::vector<uint8_t>> readFileBytes(const std::string& path, uint64_t maxBytes = uint64_t(4) << 30);

// Writes bytes to path through a temporary sibling file that is flushed to disk and renamed over
// path. On failure path is untouched and the temporary file is removed.
Status writeFileAtomic(const std::string& path, const void* data, size_t size);

// Flushes the directory holding path, so that a rename or a new file in it survives a power loss.
// Best effort: a file system that cannot sync directories is not an error.
void syncParentDirectory(const std::string& path);

}  // namespace oe
