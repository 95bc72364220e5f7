#include "core/session/StreamedTerrain.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

namespace oe {

StreamedTerrain::StreamedTerrain(World& world, const Generator& generator, size_t residentBudgetBytes,
                                 LodSettings lod)
    : world_(world),
      generator_(generator),
      budgetChunks_(std::max<size_t>(64, residentBudgetBytes / (2 * size_t(kChunkVoxels)))),
      source_(&generator, world.bounds(), &world),
      lod_(std::make_unique<LodTerrain>(source_, lod)),
      resident_(world.chunkCount(), 0),
      lastUse_(world.chunkCount(), 0) {
  for (size_t i = 0; i < world.chunkCount(); ++i)
    if (world.isEdited(world.chunkAt(i))) resident_[i] = 2;
}

bool StreamedTerrain::isResident(ChunkCoord c) const {
  return world_.containsChunk(c) && (resident_[world_.chunkIndex(c)] != 0 || world_.isEdited(c));
}

void StreamedTerrain::makeResident(const Box& voxelBox) {
  const Box& cb = world_.chunkBox();
  ChunkCoord lo = chunkOf(voxelBox.min), hi = chunkOf(voxelBox.max - IVec3(1));
  Box keep{{std::max(lo.x, cb.min.x), cb.min.y, std::max(lo.z, cb.min.z)},
           {std::min(hi.x + 1, cb.max.x), cb.max.y, std::min(hi.z + 1, cb.max.z)}};
  if (keep.empty()) return;
  std::vector<ChunkCoord> missing;
  ++clock_;
  for (int z = keep.min.z; z < keep.max.z; ++z)
    for (int x = keep.min.x; x < keep.max.x; ++x)
      for (int y = keep.min.y; y < keep.max.y; ++y) {
        ChunkCoord c{x, y, z};
        lastUse_[world_.chunkIndex(c)] = clock_;  // used now: the last to go
        if (!isResident(c)) missing.push_back(c);
      }
  tbb::parallel_for(size_t(0), missing.size(), [&](size_t i) {
    generateWorldChunk(world_.bounds(), generator_, missing[i], *world_.chunk(missing[i]));
  });
  for (ChunkCoord c : missing) {
    resident_[world_.chunkIndex(c)] = 1;
    order_.push_back({c, clock_});
  }
  evictBeyondBudget(keep);
}

// Unedited chunks made here go, least recently used first, until the budget holds; edited ones
// stay (the scene file may not hold them yet), and so do those in keepChunks (the edit about to
// run reads them).
void StreamedTerrain::evictBeyondBudget(const Box& keepChunks) {
  for (size_t tries = order_.size(); order_.size() > budgetChunks_ && tries > 0; --tries) {
    auto [c, stamp] = order_.front();
    order_.pop_front();
    size_t i = world_.chunkIndex(c);
    uint8_t& r = resident_[i];
    if (world_.isEdited(c)) {
      r = 2;
    } else if (keepChunks.contains({c.x, c.y, c.z}) || lastUse_[i] != stamp) {
      order_.push_back({c, lastUse_[i]});  // used since it was queued: back in line
    } else {
      world_.chunk(c)->fill(kAirVoxel);  // frees its voxels; as a file load leaves it
      r = 0;
    }
  }
}

void StreamedTerrain::takeEdits() {
  if (world_.dirtyStamp() == seenDirty_) return;  // every frame: no scan of all chunks
  seenDirty_ = world_.dirtyStamp();
  // Where the writes were: the levels take the voxels written and keep the generator's samples
  // elsewhere (World::editedBox), so only meshes that read those samples change.
  std::vector<Box> boxes;
  for (ChunkCoord c : world_.dirtyChunks()) {
    Box b = world_.dirtyBox(c);
    if (std::find(boxes.begin(), boxes.end(), b) == boxes.end()) boxes.push_back(b);
    world_.clearDirty(c);
  }
  for (const Box& b : boxes) lod_->invalidate(b);
}

LodTerrain::Update StreamedTerrain::stream(const StreamView& view) {
  LodTerrain::Update u = view.background
                             ? lod_->updateInBackground(view.eye, view.visible, view.outOfView)
                             : lod_->update(view.eye, view.visible, view.budgetMs, view.outOfView);
  streamed_ = true;
  for (const LodNode& n : u.removed) bounds_.erase(n);
  for (const LodNode& n : u.added) {
    const ChunkMesh& m = lod_->meshes().at(n);
    if (m.empty()) continue;  // nothing to pick
    Bounds b{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (const MeshVertex& v : m.vertices)
      b.lo = glm::min(b.lo, v.position), b.hi = glm::max(b.hi, v.position);
    bounds_[n] = b;
  }
  return u;
}

namespace {
// Where the ray enters and leaves the box (tEnter > tLeave: it misses).
std::pair<float, float> slabs(const Ray& ray, glm::vec3 lo, glm::vec3 hi) {
  float t0 = 0.0f, t1 = 1e30f;
  for (int i = 0; i < 3; ++i) {
    float inv = 1.0f / ray.direction[i];  // +-inf on a zero component: the slab test still holds
    float a = (lo[i] - ray.origin[i]) * inv, b = (hi[i] - ray.origin[i]) * inv;
    if (std::isnan(a) || std::isnan(b)) continue;  // on the slab's plane with a zero component
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return {t0, t1};
}

// The ray's hit on the front of triangle (a, b, c), counter-clockwise seen from outside.
std::optional<float> frontHit(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(ray.direction, e2);
  float det = glm::dot(e1, p);
  if (det <= 1e-12f) return std::nullopt;  // edge-on or facing away (culled when drawn)
  glm::vec3 s = ray.origin - a, q = glm::cross(s, e1);
  float u = glm::dot(s, p) / det, v = glm::dot(ray.direction, q) / det;
  if (u < 0.0f || v < 0.0f || u + v > 1.0f) return std::nullopt;
  float t = glm::dot(e2, q) / det;
  return t > 0.0f ? std::optional<float>(t) : std::nullopt;
}
}  // namespace

std::optional<TerrainHit> StreamedTerrain::pick(const Ray& ray, float maxDistance) const {
  std::vector<std::pair<float, LodNode>> order;
  for (const auto& [n, b] : bounds_) {
    auto [t0, t1] = slabs(ray, b.lo, b.hi);
    if (t0 <= t1 && t0 <= maxDistance) order.emplace_back(t0, n);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::optional<TerrainHit> best;
  for (const auto& [t0, n] : order) {
    if (best && t0 > best->distance) break;  // the boxes further on start beyond the hit
    const ChunkMesh& m = lod_->meshes().at(n);
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
      glm::vec3 a = m.vertices[m.indices[i]].position, b = m.vertices[m.indices[i + 1]].position,
                c = m.vertices[m.indices[i + 2]].position;
      auto t = frontHit(ray, a, b, c);
      if (!t || *t > maxDistance || (best && *t >= best->distance)) continue;
      glm::vec3 p = ray.origin + ray.direction * *t;
      best =
          TerrainHit{p, glm::normalize(glm::cross(b - a, c - a)), *t, chunkOf(IVec3(glm::floor(p))), n.level};
    }
  }
  return best;
}

// The density field at p, trilinear between the voxels (samples at integer positions).
float StreamedTerrain::densityAt(glm::vec3 p) const {
  glm::vec3 f = glm::floor(p), w = p - f;
  IVec3 i(f);
  float d = 0.0f;
  for (int k = 0; k < 8; ++k) {
    IVec3 o(k & 1, (k >> 1) & 1, k >> 2);
    float weight = (o.x ? w.x : 1 - w.x) * (o.y ? w.y : 1 - w.y) * (o.z ? w.z : 1 - w.z);
    d += weight * float(world_.get(i + o).density);
  }
  return d;
}

std::optional<TerrainHit> StreamedTerrain::refine(const TerrainHit& hit, const Ray& ray) {
  // A level k surface lies within about a cell (2^k voxels) of the full-detail one; a level 0
  // mesh within a few voxels (it may be stale: an edit not streamed yet).
  float reach = float(2 << hit.level) + 2.0f;
  return search(ray, std::max(0.0f, hit.distance - reach), hit.distance + reach, 0.25f);
}

std::optional<TerrainHit> StreamedTerrain::firstCrossing(const Ray& ray, float t0, float t1, float step) {
  float prevT = t0, prev = densityAt(ray.origin + ray.direction * t0);
  for (float t = t0 + step; t <= t1; t += step) {
    glm::vec3 p = ray.origin + ray.direction * t;
    float d = densityAt(p);
    if (prev <= float(kIsoValue) && d > float(kIsoValue)) {  // from air into the solid
      float tc = prevT + (t - prevT) * (float(kIsoValue) - prev) / (d - prev);
      glm::vec3 q = ray.origin + ray.direction * tc;
      auto at = [&](float x, float y, float z) { return densityAt(q + glm::vec3(x, y, z)); };
      glm::vec3 g(at(0.5f, 0, 0) - at(-0.5f, 0, 0), at(0, 0.5f, 0) - at(0, -0.5f, 0),
                  at(0, 0, 0.5f) - at(0, 0, -0.5f));
      glm::vec3 n = glm::length(g) > 0.0f ? -glm::normalize(g) : -ray.direction;
      return TerrainHit{q, n, tc, chunkOf(IVec3(glm::floor(q))), 0};
    }
    prevT = t, prev = d;
  }
  return std::nullopt;
}

std::optional<TerrainHit> StreamedTerrain::march(const Ray& ray, float maxDistance) {
  return search(ray, 0.0f, maxDistance, 0.5f);
}

// Segment by segment, so that only the columns the ray passes are made resident.
std::optional<TerrainHit> StreamedTerrain::search(const Ray& ray, float t0, float t1, float step) {
  const float segment = float(kChunkEdge);
  for (float s0 = t0; s0 < t1; s0 += segment) {
    float s1 = std::min(t1, s0 + segment);
    glm::vec3 a = ray.origin + ray.direction * s0, b = ray.origin + ray.direction * s1;
    Box span{IVec3(glm::floor(glm::min(a, b))) - IVec3(2), IVec3(glm::ceil(glm::max(a, b))) + IVec3(3)};
    if (span.intersect(world_.bounds()).empty()) continue;
    makeResident(span);
    if (auto h = firstCrossing(ray, s0, s1 + step, step)) return h;
  }
  return std::nullopt;
}

}  // namespace oe
