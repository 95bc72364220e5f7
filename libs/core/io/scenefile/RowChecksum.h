#pragma once
// Checksums of scene file rows (format 2): every row of chunks and instances carries one over its
// values, and meta carries one over itself and model_refs, so a damaged byte anywhere in a table
// gives an error on load instead of a moved model or a changed voxel. A change in any one 8-byte
// word changes the hash (each mixing step is a bijection of the state).
#include <cstdint>
#include <cstring>
#include <string_view>

#include "core/util/Hash.h"

namespace oe::scenefile {

class RowChecksum {
 public:
  RowChecksum& addInt(int64_t v) {
    h_.add(uint64_t(v));
    return *this;
  }
  RowChecksum& addReal(double v) {
    // SQLite keeps integral reals as integers on disk, so -0.0 reads back as +0.0.
    if (v == 0.0) v = 0.0;
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h_.add(bits ^ 0x5245414Cull);  // "REAL": a real and an integer with the same bits differ
    return *this;
  }
  RowChecksum& addText(std::string_view bytes) {
    h_.add(uint64_t(bytes.size()));
    h_.addBytes(bytes.data(), bytes.size());
    return *this;
  }
  RowChecksum& addNull() {
    h_.add(0x4E554C4Cull);  // "NULL"
    return *this;
  }
  // As stored in an INTEGER column.
  int64_t value() const { return int64_t(h_.value()); }

 private:
  Hasher h_;
};

}  // namespace oe::scenefile
