#include "core/voxel/World.h"

#include <algorithm>
#include <cassert>
#include <cstring>

#include "core/util/Hash.h"

namespace oe {

const char* validateWorldBounds(const Box& b) {
  for (int i = 0; i < 3; ++i) {
    if (b.max[i] <= b.min[i]) return "world size must be positive on every axis";
    if (b.min[i] % kChunkEdge != 0 || b.max[i] % kChunkEdge != 0)
      return "world bounds must be multiples of the chunk edge (32)";
    if (b.min[i] < -(1 << 24) || b.max[i] > (1 << 24)) return "world bounds exceed +-16777216 voxels";
  }
  // Each axis too: a very tall world makes every column of levels of detail and of the generator
  // probe as tall, and a very long one puts vertices where a float no longer holds a fraction.
  IVec3 s = b.size();
  if (s.x > kMaxWorldWidth || s.z > kMaxWorldWidth) return "world is wider than 16384 voxels (x or z)";
  if (s.y > kMaxWorldHeight) return "world is taller than 4096 voxels";
  // In floating point: a product of three sizes may not fit 32 bits.
  if (double(s.x) * double(s.y) * double(s.z) > double(kMaxWorldVoxels))
    return "world has more than 2^38 voxels (16384 x 1024 x 16384)";
  return "";
}

const char* validateWholeWorld(const Box& b) {
  if (const char* why = validateWorldBounds(b); *why) return why;
  IVec3 s = b.size();
  if (double(s.x) * double(s.y) * double(s.z) > double(kMaxWholeWorldVoxels)) return kTooLargeToHoldWhole;
  return "";
}

World::World(const Box& bounds) : bounds_(bounds) {
  assert(*validateWorldBounds(bounds) == 0);
  chunkBox_.min = bounds.min / kChunkEdge;
  chunkBox_.max = bounds.max / kChunkEdge;
  chunks_.resize(size_t(chunkBox_.volume()));
  dirty_.assign(chunks_.size(), 1);
  dirtyCount_ = dirty_.size();
  unsaved_.assign(chunks_.size(), 1);
  edited_.assign(chunks_.size(), 1);
}

ChunkCoord World::chunkAt(size_t index) const {
  IVec3 n = chunkBox_.size();
  int x = int(index % size_t(n.x));
  int y = int((index / size_t(n.x)) % size_t(n.y));
  int z = int(index / (size_t(n.x) * size_t(n.y)));
  return {chunkBox_.min.x + x, chunkBox_.min.y + y, chunkBox_.min.z + z};
}

Voxel World::get(IVec3 p) const {
  if (!bounds_.contains(p)) return kAirVoxel;
  IVec3 l = localOf(p);
  return chunks_[slot(chunkOf(p))].get(l.x, l.y, l.z);
}

bool World::set(IVec3 p, Voxel v) {
  if (!bounds_.contains(p)) return false;
  IVec3 l = localOf(p);
  chunks_[slot(chunkOf(p))].set(l.x, l.y, l.z, v);
  noteWritten(chunkOf(p), {p, p + IVec3(1)});
  markDirty({p, p + IVec3(1)});
  return true;
}

namespace {
// Calls f(chunk, part) for each chunk meeting box (clipped to the world), part in world voxels.
template <class W, class F>
void forEachChunkPart(W& world, const Box& box, F&& f) {
  Box clip = box.intersect(world.bounds());
  if (clip.empty()) return;
  ChunkCoord c0 = chunkOf(clip.min), c1 = chunkOf(clip.max - IVec3(1));
  for (int cz = c0.z; cz <= c1.z; ++cz)
    for (int cy = c0.y; cy <= c1.y; ++cy)
      for (int cx = c0.x; cx <= c1.x; ++cx) {
        ChunkCoord c{cx, cy, cz};
        Box cb{c.origin(), c.origin() + IVec3(kChunkEdge)};
        f(*world.chunk(c), c, cb.intersect(clip));
      }
}
}  // namespace

namespace {
// Copies one byte plane (0: densities, 1: materials) of box out of the world; outside reads `outside`.
void readPlane(const World& world, const Box& box, int plane, uint8_t outside, uint8_t* out) {
  IVec3 n = box.size();
  const Box& b = world.bounds();
  if (!b.contains(box.min) || !b.contains(box.max - IVec3(1)))
    std::memset(out, outside, size_t(box.volume()));
  forEachChunkPart(world, box, [&](const Chunk& ch, ChunkCoord c, const Box& part) {
    IVec3 o = c.origin();
    int w = part.max.x - part.min.x;
    Voxel u = ch.uniformValue();
    uint8_t fill = plane == 0 ? uint8_t(u.density) : u.material;
    const uint8_t* src = plane == 0 ? reinterpret_cast<const uint8_t*>(ch.densities()) : ch.materials();
    for (int z = part.min.z; z < part.max.z; ++z)
      for (int y = part.min.y; y < part.max.y; ++y) {
        uint8_t* dst =
            out + (part.min.x - box.min.x) + size_t(n.x) * ((y - box.min.y) + size_t(n.y) * (z - box.min.z));
        if (!src)
          std::memset(dst, fill, size_t(w));
        else
          std::memcpy(dst, src + localIndex(part.min.x - o.x, y - o.y, z - o.z), size_t(w));
      }
  });
}
}  // namespace

void World::readDensities(const Box& box, int8_t* out) const {
  readPlane(*this, box, 0, uint8_t(kDensityAir), reinterpret_cast<uint8_t*>(out));
}

void World::readMaterials(const Box& box, MaterialId* out) const {
  readPlane(*this, box, 1, kAirVoxel.material, out);
}

void World::readVoxels(const Box& box, Voxel* out) const {
  IVec3 n = box.size();
  if (!bounds_.contains(box.min) || !bounds_.contains(box.max - IVec3(1)))
    std::fill(out, out + box.volume(), kAirVoxel);
  forEachChunkPart(*this, box, [&](const Chunk& ch, ChunkCoord c, const Box& part) {
    IVec3 o = c.origin();
    for (int z = part.min.z; z < part.max.z; ++z)
      for (int y = part.min.y; y < part.max.y; ++y) {
        Voxel* dst =
            out + (part.min.x - box.min.x) + size_t(n.x) * ((y - box.min.y) + size_t(n.y) * (z - box.min.z));
        for (int x = part.min.x; x < part.max.x; ++x) *dst++ = ch.get(x - o.x, y - o.y, z - o.z);
      }
  });
}

void World::writeVoxels(const Box& box, const Voxel* in) {
  IVec3 n = box.size();
  forEachChunkPart(*this, box, [&](Chunk& ch, ChunkCoord c, const Box& part) {
    IVec3 o = c.origin();
    for (int z = part.min.z; z < part.max.z; ++z)
      for (int y = part.min.y; y < part.max.y; ++y) {
        const Voxel* src =
            in + (part.min.x - box.min.x) + size_t(n.x) * ((y - box.min.y) + size_t(n.y) * (z - box.min.z));
        for (int x = part.min.x; x < part.max.x; ++x) ch.set(x - o.x, y - o.y, z - o.z, *src++);
      }
    ch.compact();
    noteWritten(c, part);
  });
  markDirty(box);
}

void World::markDirty(const Box& voxelBox) {
  Box grown{voxelBox.min - IVec3(kMeshReach), voxelBox.max + IVec3(kMeshReach)};
  Box clip = grown.intersect(bounds_);
  if (clip.empty()) return;
  ChunkCoord c0 = chunkOf(clip.min), c1 = chunkOf(clip.max - IVec3(1));
  for (int cz = c0.z; cz <= c1.z; ++cz)
    for (int cy = c0.y; cy <= c1.y; ++cy)
      for (int cx = c0.x; cx <= c1.x; ++cx) {
        size_t i = slot({cx, cy, cz});
        auto known = dirtyBoxes_.find(i);
        if (!dirty_[i])
          dirtyBoxes_.insert_or_assign(i, voxelBox.intersect(bounds_));
        else if (known != dirtyBoxes_.end())
          known->second = known->second.unite(voxelBox.intersect(bounds_));
        // else dirty for reasons not known (markAllDirty): it stays so
        dirtyCount_ += !dirty_[i];
        dirty_[i] = 1;
      }
  ++dirtyStamp_;
}

void World::markAllDirty() {
  std::fill(dirty_.begin(), dirty_.end(), 1);
  dirtyCount_ = dirty_.size();
  dirtyBoxes_.clear();
  ++dirtyStamp_;
}

void World::clearDirty(ChunkCoord c) {
  if (!containsChunk(c)) return;
  dirtyCount_ -= dirty_[slot(c)];
  dirty_[slot(c)] = 0;
  dirtyBoxes_.erase(slot(c));
}

void World::noteWritten(ChunkCoord c, const Box& part) {
  size_t i = slot(c);
  unsaved_[i] = 1;
  if (!edited_[i]) {
    edited_[i] = 1;
    editedBoxes_.insert_or_assign(i, part);
  } else if (auto it = editedBoxes_.find(i); it != editedBoxes_.end()) {
    Box grown = it->second.unite(part);
    // Voxels between the two boxes were not written, but from now on coarse levels read them from
    // the world instead of the generator: they are dirty for those levels' readers too.
    if (grown != it->second) markDirty(grown);
    it->second = grown;
  }  // else edited all over already
}

Box World::editedBox(ChunkCoord c) const {
  if (!isEdited(c)) return {};
  auto it = editedBoxes_.find(slot(c));
  return it != editedBoxes_.end() ? it->second : Box{c.origin(), c.origin() + IVec3(kChunkEdge)};
}

Box World::dirtyBox(ChunkCoord c) const {
  auto it = containsChunk(c) ? dirtyBoxes_.find(slot(c)) : dirtyBoxes_.end();
  if (it != dirtyBoxes_.end()) return it->second;
  return Box{c.origin(), c.origin() + IVec3(kChunkEdge)};
}

std::vector<ChunkCoord> World::unsavedChunks() const {
  std::vector<ChunkCoord> out;
  for (size_t i = 0; i < chunks_.size(); ++i)
    if (unsaved_[i]) out.push_back(chunkAt(i));
  return out;
}

std::vector<ChunkCoord> World::dirtyChunks() const {
  std::vector<ChunkCoord> out;
  if (dirtyCount_ == dirtyBoxes_.size()) {  // each known by its box: no scan of every chunk
    std::vector<size_t> slots;
    for (const auto& [i, box] : dirtyBoxes_) slots.push_back(i);
    std::sort(slots.begin(), slots.end());
    for (size_t i : slots) out.push_back(chunkAt(i));
    return out;
  }
  for (size_t i = 0; i < chunks_.size(); ++i)
    if (dirty_[i]) out.push_back(chunkAt(i));
  return out;
}

size_t World::compactAll() {
  size_t n = 0;
  for (Chunk& c : chunks_) n += c.compact() ? 1 : 0;
  return n;
}

uint64_t World::contentHash() const {
  Hasher h;
  h.add(bounds_.min);
  h.add(bounds_.max);
  for (size_t i = 0; i < chunks_.size(); ++i) {
    const Chunk& ch = chunks_[i];
    Voxel v;
    if (ch.allEqual(&v)) {
      if (v == kAirVoxel) continue;  // same as a voxel outside any chunk
      ChunkCoord c = chunkAt(i);
      h.add(IVec3(c.x, c.y, c.z));
      h.addBytes(&v, sizeof v);
    } else {
      ChunkCoord c = chunkAt(i);
      h.add(IVec3(c.x, c.y, c.z));
      h.addBytes(ch.densities(), kChunkVoxels);
      h.addBytes(ch.materials(), kChunkVoxels);
    }
  }
  return h.value();
}

World::Stats World::stats() const {
  Stats s;
  s.chunks = chunks_.size();
  s.memoryBytes = sizeof(World) + dirty_.capacity() + unsaved_.capacity() + edited_.capacity();
  for (const Chunk& c : chunks_) {
    (c.isUniform() ? s.uniformChunks : s.denseChunks)++;
    s.memoryBytes += c.memoryBytes();
  }
  return s;
}

}  // namespace oe
