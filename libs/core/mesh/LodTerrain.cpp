#include "core/mesh/LodTerrain.h"

#include <algorithm>
#include <tuple>

#include <tbb/parallel_for.h>

#include "core/mesh/MarchingCubes.h"
#include "core/mesh/MeshSkirt.h"

namespace oe {

LodTerrain::LodTerrain(const LevelSource& source, LodSettings settings)
    : source_(source), settings_(settings) {}

// The node's column of level chunks and the columns around it that the meshing apron reads.
void LodTerrain::addNeededChunks(const LodNode& n, KeySet& keys) const {
  Box cb = source_.levelChunkBox(n.level);
  for (int z = n.z - 1; z <= n.z + 1; ++z)
    for (int x = n.x - 1; x <= n.x + 1; ++x) {
      if (x < cb.min.x || x >= cb.max.x || z < cb.min.z || z >= cb.max.z) continue;
      for (int y = cb.min.y; y < cb.max.y; ++y) keys.emplace(Key{n.level, {x, y, z}}, 0);
    }
}

// The coarser level's chunks under n's side planes, which a node with a coarser neighbour reads
// to resample its sides (patchSide), whether or not that neighbour is meshed.
void LodTerrain::addCoarserChunks(const LodNode& n, KeySet& keys) const {
  if (seamMask(n) == 0) return;
  Box cb = source_.levelChunkBox(n.level + 1);
  const int half = kChunkEdge / 2;  // n spans this many samples of the coarser level
  for (int z = floorDiv(n.z * half, kChunkEdge); z <= floorDiv((n.z + 1) * half, kChunkEdge); ++z)
    for (int x = floorDiv(n.x * half, kChunkEdge); x <= floorDiv((n.x + 1) * half, kChunkEdge); ++x) {
      if (x < cb.min.x || x >= cb.max.x || z < cb.min.z || z >= cb.max.z) continue;
      for (int y = cb.min.y; y < cb.max.y; ++y) keys.emplace(Key{n.level + 1, {x, y, z}}, 0);
    }
}

void LodTerrain::generateMissing(const std::vector<LodNode>& nodes) {
  KeySet needed;
  for (const LodNode& n : nodes) {
    addNeededChunks(n, needed);
    addCoarserChunks(n, needed);
  }
  std::vector<Key> missing;
  for (const auto& [k, unused] : needed)
    if (!chunks_.contains(k)) missing.push_back(k);
  // Column by column, so that each thread's run of chunks shares the generator's column work.
  std::sort(missing.begin(), missing.end(), [](const Key& a, const Key& b) {
    return std::tie(a.level, a.c.z, a.c.x, a.c.y) < std::tie(b.level, b.c.z, b.c.x, b.c.y);
  });
  std::vector<Chunk> made(missing.size());
  tbb::parallel_for(size_t(0), missing.size(),
                    [&](size_t i) { source_.levelChunk(missing[i].level, missing[i].c, made[i]); });
  for (size_t i = 0; i < missing.size(); ++i) chunks_.emplace(missing[i], std::move(made[i]));
}

uint8_t LodTerrain::coarserSides(const LodNode& n) const {
  static constexpr int kStep[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  uint8_t mask = 0;
  for (int side = 0; side < 4; ++side) {
    int x = n.x + kStep[side][0], z = n.z + kStep[side][1];
    if (selected_.contains(LodNode{n.level + 1, floorDiv(x, 2), floorDiv(z, 2)})) mask |= uint8_t(1 << side);
  }
  return mask;
}

// The coarser level's sample at even coordinates p of level `level`, in that level's density units.
Voxel LodTerrain::coarseSample(int level, IVec3 p) const {
  IVec3 q = p / 2;  // exact: p is even
  auto it = chunks_.find(Key{level + 1, chunkOf(q)});
  if (it == chunks_.end()) return kAirVoxel;  // outside the bounds, as the coarser mesh reads it
  IVec3 l = localOf(q);
  Voxel v = it->second.get(l.x, l.y, l.z);
  v.density = int8_t(std::clamp(2 * int(v.density), int(kDensityAir), int(kDensitySolid)));
  return v;
}

// Rewrites the samples of n's side plane (0..3: -x, +x, -z, +z) from the coarser level: its samples
// where they exist, linear and bilinear interpolation between them elsewhere. The changed chunks
// are copies in patched.
void LodTerrain::patchSide(const LodNode& n, int side, ChunkMap& patched) const {
  const int axis = side < 2 ? 0 : 2, across = 2 - axis;
  const int plane = ((axis == 0 ? n.x : n.z) + (side & 1)) * kChunkEdge;
  const int t0 = (across == 0 ? n.x : n.z) * kChunkEdge;
  patchSamples(n, axis, plane, t0, t0 + kChunkEdge, patched);
}

// The corners of n that a coarser node touches, though no side of n borders it: bits for the
// corners (-x,-z), (+x,-z), (-x,+z), (+x,+z). Every node of n's level sharing such a corner
// resamples its column the same way, so their meshes agree there too.
uint8_t LodTerrain::coarserCorners(const LodNode& n) const {
  uint8_t mask = 0;
  for (int corner = 0; corner < 4; ++corner) {
    int cx = n.x + (corner & 1), cz = n.z + (corner >> 1);  // the corner, in level chunk columns
    for (int j = -1; j <= 0; ++j)
      for (int i = -1; i <= 0; ++i)
        if (selected_.contains(LodNode{n.level + 1, floorDiv(cx + i, 2), floorDiv(cz + j, 2)}))
          mask |= uint8_t(1 << corner);
  }
  return mask;
}

void LodTerrain::patchSamples(const LodNode& n, int axis, int plane, int tBegin, int tEnd,
                              ChunkMap& patched) const {
  const int across = 2 - axis;
  Box cb = source_.levelChunkBox(n.level);
  for (int y = cb.min.y * kChunkEdge; y < cb.max.y * kChunkEdge; ++y)
    for (int t = tBegin; t <= tEnd; ++t) {
      IVec3 p;
      p[axis] = plane;
      p[across] = t;
      p.y = y;
      Key key{n.level, chunkOf(p)};
      auto it = patched.find(key);
      if (it == patched.end()) {
        auto src = chunks_.find(key);
        if (src == chunks_.end()) continue;
        it = patched.emplace(key, src->second).first;
      }
      // The coarse samples around p: p itself when even, else its even neighbours along y and t.
      int sum = 0, count = 0;
      for (int dy = (y & 1) ? -1 : 0; dy <= ((y & 1) ? 1 : 0); dy += 2)
        for (int dt = (t & 1) ? -1 : 0; dt <= ((t & 1) ? 1 : 0); dt += 2) {
          IVec3 q = p;
          q.y += dy;
          q[across] += dt;
          sum += coarseSample(n.level, q).density;
          ++count;
        }
      IVec3 even = p;
      even.y &= ~1;
      even[across] &= ~1;
      Voxel v{int8_t(sum / count), coarseSample(n.level, even).material};
      IVec3 l = localOf(p);
      it->second.set(l.x, l.y, l.z, v);
    }
}

void LodTerrain::meshNode(const LodNode& n, ChunkMesh& out) const {
  out.clear();
  ChunkMap patched;
  uint8_t coarser = coarserSides(n);
  for (int side = 0; side < 4; ++side)
    if (coarser & (1 << side)) patchSide(n, side, patched);
  uint8_t corners = coarserCorners(n);
  for (int corner = 0; corner < 4; ++corner)
    if (corners & (1 << corner)) {
      int x = (n.x + (corner & 1)) * kChunkEdge, z = (n.z + (corner >> 1)) * kChunkEdge;
      patchSamples(n, 0, x, z, z, patched);
    }
  auto find = [&](const Key& k) -> const Chunk* {
    if (auto it = patched.find(k); it != patched.end()) return &it->second;
    auto it = chunks_.find(k);
    return it == chunks_.end() ? nullptr : &it->second;
  };
  Box cb = source_.levelChunkBox(n.level);
  ChunkMesh part;
  for (int y = cb.min.y; y < cb.max.y; ++y) {
    MarchingCubes::Block block;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          block[dz + 1][dy + 1][dx + 1] = find(Key{n.level, {n.x + dx, y + dy, n.z + dz}});
    MarchingCubes::meshLevelChunk(block, {n.x, y, n.z}, n.level, part);
    auto base = uint32_t(out.vertices.size());
    out.vertices.insert(out.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (uint32_t i : part.indices) out.indices.push_back(base + i);
  }
  float lo[2] = {float(n.minX()), float(n.minZ())}, w = float(n.width());
  SkirtPlane planes[4] = {{0, lo[0], -1}, {0, lo[0] + w, 1}, {2, lo[1], -1}, {2, lo[1] + w, 1}};
  if (settings_.skirts) addSkirts(out, planes, 4, kSkirtCells * float(1 << n.level));
}

LodTerrain::Update LodTerrain::update(glm::vec3 camera, const BoxFilter& visible) {
  std::vector<LodNode> nodes = selectLodNodes(source_.bounds(), camera, settings_);
  selected_.clear();
  for (const LodNode& n : nodes) selected_.emplace(n, 0);
  Update u;
  u.removed = std::move(dropped_);  // meshes invalidate dropped: whoever draws them must drop them too
  dropped_.clear();
  // Meshes of nodes no longer selected go, and so do those whose neighbours changed level.
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    if (selected_.contains(it->first) && sides_[it->first] == seamMask(it->first)) {
      ++it;
    } else {
      u.removed.push_back(it->first);
      sides_.erase(it->first);
      it = meshes_.erase(it);
    }
  }
  const Box& b = source_.bounds();
  auto seen = [&](const LodNode& n) {
    glm::vec3 lo(float(n.minX()), float(b.min.y), float(n.minZ()));
    return !visible || visible(lo, lo + glm::vec3(float(n.width()), float(b.size().y), float(n.width())));
  };
  for (const LodNode& n : nodes)
    if (!meshes_.contains(n) && seen(n)) u.added.push_back(n);

  generateMissing(u.added);
  std::vector<ChunkMesh> made(u.added.size());
  std::vector<uint16_t> sides(u.added.size());
  for (size_t i = 0; i < u.added.size(); ++i) sides[i] = seamMask(u.added[i]);
  tbb::parallel_for(size_t(0), u.added.size(), [&](size_t i) { meshNode(u.added[i], made[i]); });
  for (size_t i = 0; i < u.added.size(); ++i) {
    meshes_.emplace(u.added[i], std::move(made[i]));
    sides_[u.added[i]] = sides[i];
  }

  // Level chunks no node reads any more go; a node that comes back regenerates them.
  KeySet keep;
  for (const LodNode& n : nodes) {
    addNeededChunks(n, keep);
    addCoarserChunks(n, keep);
  }
  for (auto it = chunks_.begin(); it != chunks_.end();)
    it = keep.contains(it->first) ? std::next(it) : chunks_.erase(it);
  return u;
}

void LodTerrain::invalidate(const Box& voxelBox) {
  Box grown{voxelBox.min - IVec3(kMaxMeshPadding), voxelBox.max + IVec3(kMaxMeshPadding)};
  for (auto it = chunks_.begin(); it != chunks_.end();) {
    int span = kChunkEdge << it->first.level;
    IVec3 lo = it->first.c.origin() * (1 << it->first.level);
    Box b{lo, lo + IVec3(span)};
    it = b.intersect(grown).empty() ? std::next(it) : chunks_.erase(it);
  }
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    const LodNode& n = it->first;
    // A node's mesh reads samples one level chunk beyond its column (the apron).
    int w = n.width();
    Box b{{n.minX() - w, source_.bounds().min.y - w, n.minZ() - w},
          {n.minX() + 2 * w, source_.bounds().max.y + w, n.minZ() + 2 * w}};
    if (b.intersect(grown).empty()) {
      ++it;
    } else {
      sides_.erase(it->first);
      dropped_.push_back(it->first);  // the next update reports it removed
      it = meshes_.erase(it);
    }
  }
}

size_t LodTerrain::triangleCount() const {
  size_t n = 0;
  for (const auto& [node, mesh] : meshes_) n += mesh.triangleCount();
  return n;
}

}  // namespace oe
