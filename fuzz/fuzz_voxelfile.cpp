// The provisional .oevox decoder on arbitrary bytes: it must return an error or a world, never
// crash, leak or read out of bounds. Each input is also tried with its trailing checksum fixed up,
// so that mutations reach the parser behind the checksum check.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/io/VoxelFile.h"
#include "core/util/Hash.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto r = oe::decodeVoxelFile(data, size);
  if (r.ok()) (void)r->world->contentHash();
  if (size >= 16) {
    std::vector<uint8_t> fixed(data, data + size);
    oe::Hasher h;
    h.addBytes(fixed.data(), size - 8);
    uint64_t sum = h.value();
    std::memcpy(fixed.data() + size - 8, &sum, 8);
    auto f = oe::decodeVoxelFile(fixed.data(), fixed.size());
    if (f.ok()) (void)f->world->contentHash();
  }
  return 0;
}
