#include "core/io/VoxelFile.h"

#include <zstd.h>

#include <cstring>

#include "core/util/Bytes.h"
#include "core/util/Files.h"
#include "core/util/Hash.h"

namespace oe {
namespace {

constexpr char kMagic[8] = {'O', 'E', 'V', 'O', 'X', '\r', '\n', '\x1a'};
constexpr uint8_t kUniform = 0, kDenseZstd = 1;
constexpr size_t kPayload = 2 * size_t(kChunkVoxels);

uint64_t checksum(const uint8_t* p, size_t n) {
  Hasher h;
  h.addBytes(p, n);
  return h.value();
}

}  // namespace

std::vector<uint8_t> encodeVoxelFile(const Scene& scene) {
  const World& world = *scene.world;
  const SceneSettings& meta = scene.settings;
  ByteWriter w;
  w.putBytes(kMagic, sizeof kMagic);
  w.put<uint32_t>(kVoxelFileVersion);
  w.put<uint32_t>(0);  // flags
  for (int i = 0; i < 3; ++i) w.put<int32_t>(world.bounds().min[i]);
  for (int i = 0; i < 3; ++i) w.put<int32_t>(world.bounds().max[i]);
  w.put<uint32_t>(meta.seed);
  std::string gen = meta.generator.substr(0, 255);
  w.put<uint8_t>(uint8_t(gen.size()));
  w.putBytes(gen.data(), gen.size());

  // Chunks that are uniform air are implied and not written.
  std::vector<size_t> stored;
  for (size_t i = 0; i < world.chunkCount(); ++i) {
    const Chunk& c = *world.chunk(world.chunkAt(i));
    Voxel v;
    if (!(c.allEqual(&v) && v == kAirVoxel)) stored.push_back(i);
  }
  w.put<uint32_t>(uint32_t(stored.size()));
  std::vector<uint8_t> packed(ZSTD_compressBound(kPayload));
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  for (size_t i : stored) {
    ChunkCoord cc = world.chunkAt(i);
    const Chunk& c = *world.chunk(cc);
    w.put<int32_t>(cc.x);
    w.put<int32_t>(cc.y);
    w.put<int32_t>(cc.z);
    Voxel v;
    if (c.allEqual(&v)) {
      w.put<uint8_t>(kUniform);
      w.put<int8_t>(v.density);
      w.put<uint8_t>(v.material);
      continue;
    }
    size_t n = ZSTD_compressCCtx(cctx, packed.data(), packed.size(), c.rawBytes(), kPayload, 3);
    w.put<uint8_t>(kDenseZstd);
    w.put<uint32_t>(uint32_t(n));
    w.putBytes(packed.data(), n);
  }
  ZSTD_freeCCtx(cctx);
  std::vector<uint8_t>& bytes = w.bytes();
  uint64_t sum = checksum(bytes.data(), bytes.size());
  w.put<uint64_t>(sum);
  return std::move(w.bytes());
}

Result<Scene> decodeVoxelFile(const uint8_t* data, size_t size) {
  auto fail = [](const std::string& why) { return Error{"not a valid .oevox scene: " + why}; };
  if (size < sizeof kMagic || std::memcmp(data, kMagic, sizeof kMagic) != 0) return fail("wrong signature");
  ByteReader r(data + sizeof kMagic, size - sizeof kMagic);
  uint32_t version = r.get<uint32_t>();
  if (!r.ok()) return fail("truncated header");
  if (version > kVoxelFileVersion)
    return Error{"scene file version " + std::to_string(version) + " is newer than this program supports (" +
                 std::to_string(kVoxelFileVersion) + "); update Outdoor Editor"};
  if (version == 0) return fail("version 0");
  if (size < sizeof kMagic + 8 || checksum(data, size - 8) != [&] {
        uint64_t s;
        std::memcpy(&s, data + size - 8, 8);
        return s;
      }())
    return fail("checksum mismatch (the file is damaged or truncated)");
  ByteReader body(data + sizeof kMagic + 4, size - sizeof kMagic - 4 - 8);
  uint32_t flags = body.get<uint32_t>();
  Box b;
  for (int i = 0; i < 3; ++i) b.min[i] = body.get<int32_t>();
  for (int i = 0; i < 3; ++i) b.max[i] = body.get<int32_t>();
  SceneSettings meta;
  meta.seed = body.get<uint32_t>();
  uint8_t genLen = body.get<uint8_t>();
  const uint8_t* gen = body.take(genLen);
  uint32_t count = body.get<uint32_t>();
  if (!body.ok()) return fail("truncated header");
  if (flags != 0) return fail("unknown flags");
  if (const char* why = validateWholeWorld(b); *why) return fail(why);
  meta.generator.assign(reinterpret_cast<const char*>(gen), genLen);

  auto world = std::make_unique<World>(b);
  if (count > world->chunkCount()) return fail("more chunks than the world holds");
  std::vector<uint8_t> seen(world->chunkCount(), 0);
  ZSTD_DCtx* dctx = ZSTD_createDCtx();
  std::string err;
  for (uint32_t k = 0; k < count && err.empty(); ++k) {
    ChunkCoord c{body.get<int32_t>(), body.get<int32_t>(), body.get<int32_t>()};
    uint8_t kind = body.get<uint8_t>();
    if (!body.ok()) {
      err = "truncated chunk table";
      break;
    }
    if (!world->containsChunk(c)) {
      err = "chunk outside the world bounds";
      break;
    }
    size_t idx = world->chunkIndex(c);
    if (seen[idx]++) {
      err = "chunk stored twice";
      break;
    }
    Chunk& ch = *world->chunk(c);
    if (kind == kUniform) {
      Voxel v{body.get<int8_t>(), body.get<uint8_t>()};
      if (!body.ok()) err = "truncated chunk";
      ch.fill(v);
    } else if (kind == kDenseZstd) {
      uint32_t n = body.get<uint32_t>();
      const uint8_t* packed = body.take(n);
      if (!packed) {
        err = "truncated chunk payload";
        break;
      }
      unsigned long long rawSize = ZSTD_getFrameContentSize(packed, n);
      if (rawSize != kPayload) {
        err = "chunk payload has the wrong size";
        break;
      }
      size_t got = ZSTD_decompressDCtx(dctx, ch.mutableRawBytes(), kPayload, packed, n);
      if (ZSTD_isError(got) || got != kPayload) err = "chunk payload does not decompress";
      ch.compact();
    } else {
      err = "unknown chunk kind " + std::to_string(kind);
    }
  }
  ZSTD_freeDCtx(dctx);
  if (!err.empty()) return fail(err);
  if (body.remaining() != 0) return fail("unexpected bytes after the chunks");
  world->markAllDirty();
  return Scene{std::move(world), std::move(meta)};
}

std::string whyNotVoxelFile(const Scene& scene) {
  if (scene.instances.size() > 0 || scene.catalog.size() > Catalog::builtIn().size())
    return "the .oevox format holds terrain only and would lose the placed models; save as .oescene";
  return "";
}

Status saveVoxelFile(const std::string& path, const Scene& scene) {
  if (std::string why = whyNotVoxelFile(scene); !why.empty()) return Error{why};
  std::vector<uint8_t> bytes = encodeVoxelFile(scene);
  return writeFileAtomic(path, bytes.data(), bytes.size());
}

Result<Scene> loadVoxelFile(const std::string& path) {
  auto bytes = readFileBytes(path);
  if (!bytes) return Error{bytes.error()};
  auto r = decodeVoxelFile(bytes->data(), bytes->size());
  if (!r) return Error{path + ": " + r.error()};
  return r;
}

}  // namespace oe
