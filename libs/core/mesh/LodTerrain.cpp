#include "core/mesh/LodTerrain.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <tuple>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "core/mesh/BlockField.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/MeshLod.h"
#include "core/mesh/MeshSkirt.h"
#include "core/voxel/generators/Generator.h"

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

void LodTerrain::generateMissing(const std::vector<LodNode>& nodes, const ForEach& forEach) {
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
  forEach(missing.size(), [&](size_t i) { source_.levelChunk(missing[i].level, missing[i].c, made[i]); });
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
void LodTerrain::patchSide(const LodNode& n, int side, Rows rows, ChunkMap& patched) const {
  const int axis = side < 2 ? 0 : 2, across = 2 - axis;
  const int plane = ((axis == 0 ? n.x : n.z) + (side & 1)) * kChunkEdge;
  const int t0 = (across == 0 ? n.x : n.z) * kChunkEdge;
  patchSamples(n, axis, plane, t0, t0 + kChunkEdge, rows, patched);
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

// Only the samples Marching Cubes reads for the chunk rows given (theirs and their neighbours').
void LodTerrain::patchSamples(const LodNode& n, int axis, int plane, int tBegin, int tEnd, Rows rows,
                              ChunkMap& patched) const {
  const int across = 2 - axis;
  Box cb = source_.levelChunkBox(n.level);
  const int yBegin = std::max(cb.min.y, cb.min.y + rows.lo - 1) * kChunkEdge;
  const int yEnd = std::min(cb.max.y, cb.min.y + rows.hi + 2) * kChunkEdge;
  for (int y = yBegin; y < yEnd; ++y)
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

// Meshes the chunk rows given of n's column into out, each with its skirts, and appends where each
// ends (counting on from out's contents).
void LodTerrain::meshRows(const LodNode& n, Rows rows, bool simplify, ChunkMesh& out,
                          std::vector<PartEnd>& ends) const {
  const float error = n.level == 0 ? settings_.simplifyLevel0 : settings_.simplifyCells * float(1 << n.level);
  const float cell = float(1 << n.level);
  ChunkMap patched;
  uint8_t coarser = coarserSides(n);
  for (int side = 0; side < 4; ++side)
    if (coarser & (1 << side)) patchSide(n, side, rows, patched);
  uint8_t corners = coarserCorners(n);
  for (int corner = 0; corner < 4; ++corner)
    if (corners & (1 << corner)) {
      int x = (n.x + (corner & 1)) * kChunkEdge, z = (n.z + (corner >> 1)) * kChunkEdge;
      patchSamples(n, 0, x, z, z, rows, patched);
    }
  auto find = [&](const Key& k) -> const Chunk* {
    if (auto it = patched.find(k); it != patched.end()) return &it->second;
    auto it = chunks_.find(k);
    return it == chunks_.end() ? nullptr : &it->second;
  };
  Box cb = source_.levelChunkBox(n.level);
  float lo[2] = {float(n.minX()), float(n.minZ())}, w = float(n.width());
  SkirtPlane planes[4] = {{0, lo[0], -1}, {0, lo[0] + w, 1}, {2, lo[1], -1}, {2, lo[1] + w, 1}};
  ChunkMesh part;
  for (int row = rows.lo; row <= rows.hi; ++row) {
    int y = cb.min.y + row;
    MarchingCubes::Block block;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          block[dz + 1][dy + 1][dx + 1] = find(Key{n.level, {n.x + dx, y + dy, n.z + dz}});
    MarchingCubes::meshLevelChunk(block, {n.x, y, n.z}, n.level, part);
    // Before the skirts, and not within a cell of the node's sides: there the seams were made to
    // match the neighbours', and they stay as they are.
    if (simplify && error > 0.0f)
      simplifyMesh(part, error, [&](glm::vec3 p) {
        return p.x <= lo[0] + cell || p.x >= lo[0] + w - cell || p.z <= lo[1] + cell ||
               p.z >= lo[1] + w - cell;
      });
    if (settings_.skirts) {
      BlockField field(block, {n.x, y, n.z}, n.level);
      addSkirts(part, planes, 4, kSkirtCells * float(1 << n.level),
                [&](glm::vec3 p, glm::vec3 dir, float length) { return field.solidReach(p, dir, length); });
    }
    auto base = uint32_t(out.vertices.size());
    out.vertices.insert(out.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (uint32_t i : part.indices) out.indices.push_back(base + i);
    ends.push_back({uint32_t(out.vertices.size()), uint32_t(out.indices.size())});
  }
}

// n's mesh. Where only an edit changed it (its seams the same), the rows the edit reached are
// made again and the others copied from the drawn mesh.
void LodTerrain::meshNode(const LodNode& n, Made& out) const {
  out.mesh.clear();
  out.ends.clear();
  out.mask = seamMask(n);
  const int rowCount = source_.levelChunkBox(n.level).size().y;
  auto stale = stale_.find(n);
  auto side = sides_.find(n);
  auto drawn = meshes_.find(n);
  auto ends = parts_.find(n);
  if (stale == stale_.end() || side == sides_.end() || side->second != out.mask || drawn == meshes_.end() ||
      ends == parts_.end() || int(ends->second.size()) != rowCount) {
    meshRows(n, {0, rowCount - 1}, true, out.mesh, out.ends);
    return;
  }
  const ChunkMesh& old = drawn->second;
  const std::vector<PartEnd>& oldEnds = ends->second;
  Rows rows = stale->second;
  PartEnd keepBelow = rows.lo > 0 ? oldEnds[size_t(rows.lo - 1)] : PartEnd{};
  out.mesh.vertices.assign(old.vertices.begin(), old.vertices.begin() + keepBelow.vertices);
  out.mesh.indices.assign(old.indices.begin(), old.indices.begin() + keepBelow.indices);
  out.ends.assign(oldEnds.begin(), oldEnds.begin() + rows.lo);
  meshRows(n, rows, false, out.mesh, out.ends);
  // The rows above, their indices moved by the change in the vertex count below them.
  PartEnd from = oldEnds[size_t(rows.hi)];
  auto shift = int64_t(out.mesh.vertices.size()) - int64_t(from.vertices);
  const auto indexBase = uint32_t(out.mesh.indices.size());
  out.mesh.vertices.insert(out.mesh.vertices.end(), old.vertices.begin() + from.vertices, old.vertices.end());
  for (size_t i = from.indices; i < old.indices.size(); ++i)
    out.mesh.indices.push_back(uint32_t(int64_t(old.indices[i]) + shift));
  for (size_t j = size_t(rows.hi) + 1; j < oldEnds.size(); ++j)
    out.ends.push_back({uint32_t(int64_t(oldEnds[j].vertices) + shift),
                        uint32_t(oldEnds[j].indices - from.indices + indexBase)});
}

// Whether n's drawn mesh is the one the selection needs now.
bool LodTerrain::drawnCurrent(const LodNode& n) const {
  auto it = sides_.find(n);
  if (it == sides_.end()) return false;
  auto sel = selected_.find(n);
  return sel != selected_.end() && it->second == sel->second && !stale_.contains(n);
}

// The selected nodes with neither a current mesh drawn nor one made: the visible ones nearest
// first, then those out of view that overlap a drawn mesh about to go (its replacement must be
// whole before it goes, or turning the view would show the gap).
std::vector<LodNode> LodTerrain::nodesToMake(const std::vector<LodNode>& nodes, glm::vec3 camera,
                                             const BoxFilter& visible, bool outOfView, bool completeGroups,
                                             size_t* visibleCount) {
  // Made meshes the selection no longer wants (a node gone, or other neighbours) go.
  for (auto it = ready_.begin(); it != ready_.end();)
    if (auto sel = selected_.find(it->first); sel != selected_.end() && it->second.mask == sel->second)
      ++it;
    else
      it = ready_.erase(it);
  // The drawn meshes about to go, and every column holding one.
  std::unordered_map<LodNode, char, LodNodeHash> going, aboveGoing;
  for (const auto& [n, mesh] : meshes_)
    if (!drawnCurrent(n)) {
      going.emplace(n, 0);
      for (int k = n.level; k <= Generator::kMaxLevel; ++k)
        aboveGoing.emplace(LodNode{k, floorDiv(n.x, 1 << (k - n.level)), floorDiv(n.z, 1 << (k - n.level))},
                           0);
    }
  // The nearest mesh about to go whose column holds n's, if any.
  auto goingAbove = [&](const LodNode& n) -> std::optional<LodNode> {
    for (int k = n.level + 1; k <= Generator::kMaxLevel; ++k) {
      LodNode a{k, floorDiv(n.x, 1 << (k - n.level)), floorDiv(n.z, 1 << (k - n.level))};
      if (going.contains(a)) return a;
    }
    return std::nullopt;
  };
  auto overlapsGoing = [&](const LodNode& n) {
    return aboveGoing.contains(n) || goingAbove(n).has_value();  // n holds one, or one holds n
  };
  const Box& b = source_.bounds();
  auto inView = [&](const LodNode& n) {
    glm::vec3 lo(float(n.minX()), float(b.min.y), float(n.minZ()));
    return !visible || visible(lo, lo + glm::vec3(float(n.width()), float(b.size().y), float(n.width())));
  };
  // For a still camera, a node replacing a mesh in view counts as in view: the mesh goes only once
  // all the nodes that replace it are made (commit), so the view shows its new detail only then.
  // (While the camera moves the view changes anyway: there the nodes it sees come first; counting
  // the whole of every group replacing a coarse mesh in view made a flight fall behind.)
  auto replacesSeen = [&](const LodNode& n) {
    if (!completeGroups) return false;
    std::optional<LodNode> a = goingAbove(n);
    return a && inView(*a);
  };
  std::vector<std::tuple<bool, float, LodNode>> todo;  // (out of view, distance, node)
  for (const LodNode& n : nodes) {
    if (drawnCurrent(n) || ready_.contains(n)) continue;
    bool seen = inView(n) || replacesSeen(n);
    if (seen || outOfView || overlapsGoing(n)) todo.emplace_back(!seen, distanceToNode(n, b, camera), n);
  }
  std::sort(todo.begin(), todo.end(), [](const auto& p, const auto& q) {
    const LodNode &a = std::get<2>(p), &c = std::get<2>(q);
    return std::tie(std::get<0>(p), std::get<1>(p), a.level, a.z, a.x) <
           std::tie(std::get<0>(q), std::get<1>(q), c.level, c.z, c.x);
  });
  std::vector<LodNode> out;
  *visibleCount = 0;
  for (const auto& t : todo) out.push_back(std::get<2>(t)), *visibleCount += !std::get<0>(t);
  return out;
}

void LodTerrain::makeInto(const std::vector<LodNode>& nodes, std::vector<Made>& made,
                          const ForEach& forEach) {
  generateMissing(nodes, forEach);
  made.resize(nodes.size());
  forEach(nodes.size(), [&](size_t i) { meshNode(nodes[i], made[i]); });
}

void LodTerrain::make(const std::vector<LodNode>& nodes) {
  std::vector<Made> made;
  makeInto(nodes, made,
           [](size_t n, const std::function<void(size_t)>& body) { tbb::parallel_for(size_t(0), n, body); });
  for (size_t i = 0; i < nodes.size(); ++i) ready_.insert_or_assign(nodes[i], std::move(made[i]));
}

// Swaps made meshes in for the drawn ones they overlap. The nodes involved (drawn meshes not
// current, made meshes, unmade nodes) are grouped where their columns overlap (one holds the
// other); a group is swapped once none of its nodes is unmade, so the ground it covers stays drawn.
LodTerrain::Update LodTerrain::commit(const std::vector<LodNode>& unmade) {
  enum : uint8_t { kObsolete = 1, kReady = 2, kUnmade = 4 };
  std::unordered_map<LodNode, size_t, LodNodeHash> index;
  std::vector<LodNode> nodes;
  std::vector<uint8_t> flags;
  auto add = [&](const LodNode& n, uint8_t f) {
    auto [it, fresh] = index.emplace(n, nodes.size());
    if (fresh) nodes.push_back(n), flags.push_back(0);
    flags[it->second] |= f;
  };
  for (const auto& [n, mesh] : meshes_)
    if (!drawnCurrent(n)) add(n, kObsolete);
  for (const auto& [n, made] : ready_) add(n, kReady);
  for (const LodNode& n : unmade) add(n, kUnmade);

  std::vector<size_t> parent(nodes.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t i = 0; i < nodes.size(); ++i)
    for (int k = nodes[i].level + 1; k <= Generator::kMaxLevel; ++k) {
      int shift = k - nodes[i].level;
      auto it = index.find(LodNode{k, floorDiv(nodes[i].x, 1 << shift), floorDiv(nodes[i].z, 1 << shift)});
      if (it != index.end()) parent[root(i)] = root(it->second);
    }
  std::vector<uint8_t> blocked(nodes.size(), 0);
  for (size_t i = 0; i < nodes.size(); ++i)
    if (flags[i] & kUnmade) blocked[root(i)] = 1;

  Update u;
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (blocked[root(i)]) continue;
    const LodNode& n = nodes[i];
    if (flags[i] & kObsolete) {
      meshes_.erase(n);
      sides_.erase(n);
      parts_.erase(n);
      u.edited += stale_.erase(n);
      u.removed.push_back(n);
    }
    if (flags[i] & kReady) {
      auto it = ready_.find(n);
      meshes_.insert_or_assign(n, std::move(it->second.mesh));
      sides_[n] = it->second.mask;
      parts_[n] = std::move(it->second.ends);
      stale_.erase(n);
      ready_.erase(it);
      u.added.push_back(n);
    }
  }
  return u;
}

// Level chunks no selected node reads any more go; a node that comes back regenerates them.
void LodTerrain::dropUnreadChunks(const std::vector<LodNode>& nodes) {
  KeySet keep;
  for (const LodNode& n : nodes) {
    addNeededChunks(n, keep);
    addCoarserChunks(n, keep);
  }
  for (auto it = chunks_.begin(); it != chunks_.end();)
    it = keep.contains(it->first) ? std::next(it) : chunks_.erase(it);
}

// Comes to rest once the camera has stood still (within kStill of one point) for
// restAfterSeconds, is where the last selection was chosen, and that update left nothing in view
// pending; nothing is stale. Leaves it beyond kRestReach.
bool LodTerrain::restsAt(glm::vec3 camera) {
  if (settings_.restFullDetailDistance <= settings_.fullDetailDistance) return false;
  auto now = std::chrono::steady_clock::now();
  if (!stillAt_ || glm::distance(camera, *stillAt_) > kStill) stillAt_ = camera, stillSince_ = now;
  if (restAt_ && glm::distance(camera, *restAt_) > kRestReach) restAt_.reset();
  double held = std::chrono::duration<double>(now - stillSince_).count();
  if (!restAt_ && held >= settings_.restAfterSeconds && stillSinceSelection(camera) && pendingInView_ == 0 &&
      stale_.empty())
    restAt_ = camera;
  return restAt_.has_value();
}

bool LodTerrain::awaitsRest() const {
  return settings_.restFullDetailDistance > settings_.fullDetailDistance && !restAt_;
}

// The selection and its seams change only when the camera crosses a node's split distance; an
// edit's update (the camera still) skips choosing them again.
void LodTerrain::select(glm::vec3 camera) {
  bool resting = restsAt(camera);
  // Within kStill of where it was chosen, the selection stays (selectedFrom_ too, so a creeping
  // camera gets a new selection once it has crept that far). Whether the camera moves, for the
  // background job's priority, is decided by updatedFrom_ instead, exactly.
  if (stillSinceSelection(camera) && resting == selectedResting_) return;
  LodSettings s = settings_;
  if (resting) s.fullDetailDistance = settings_.restFullDetailDistance;
  std::vector<LodNode> nodes = selectLodNodes(source_.bounds(), camera, s);
  selectedFrom_ = camera;
  selectedResting_ = resting;
  if (nodes == selection_) return;
  selection_ = std::move(nodes);
  selected_.clear();
  for (const LodNode& n : selection_) selected_.emplace(n, 0);
  for (auto& [n, mask] : selected_) mask = computeSeamMask(n);
  selectionChanged_ = true;
}

void LodTerrain::dropUnreadIfSelectionChanged() {
  if (!selectionChanged_) return;
  dropUnreadChunks(selection_);
  selectionChanged_ = false;  // the chunks kept are those it reads; later makes add only those
}

LodTerrain::~LodTerrain() {
  hurry_ = true;  // the job stops after its current batch
  if (!worker_) return;
  try {
    worker_->wait();
  } catch (...) {  // what the job threw goes with it: nothing is left to take its meshes
  }
}

void LodTerrain::waitForBackground() {
  if (!backgroundBusy()) return;
  hurry_ = true;  // the job stops after the batch it is making: an edit waits for one batch at most
  try {
    worker_->wait();
  } catch (...) {
    hurry_ = false;
    jobNodes_.clear();
    jobMade_.clear();
    throw;
  }
  hurry_ = false;
  for (size_t i = 0; i < jobNodes_.size(); ++i) ready_.insert_or_assign(jobNodes_[i], std::move(jobMade_[i]));
  jobNodes_.clear();
  jobMade_.clear();
}

LodTerrain::Update LodTerrain::updateInBackground(glm::vec3 camera, const BoxFilter& visible,
                                                  bool outOfView) {
  if (backgroundBusy() && !worker_->finished()) {
    // A resting job (kRestingJobMs) ends after its batch once the camera moves off: the moving
    // view's nodes come sooner.
    if (restAt_ && glm::distance(camera, *restAt_) > kStill) hurry_ = true;
    Update still;  // nothing changes while the batch is made
    return still;
  }
  waitForBackground();
  bool still = stoodStill(camera);
  bool moving = updatedFrom_ && !still;  // the first update (opening a scene) counts as still
  updatedFrom_ = camera;
  select(camera);
  size_t inView = 0;
  std::vector<LodNode> todo = nodesToMake(selection_, camera, visible, outOfView, still, &inView);
  pending_ = todo.size();
  pendingInView_ = inView;
  Update u = commit(todo);
  u.complete = todo.empty();
  dropUnreadIfSelectionChanged();  // before the worker reads the chunks
  if (todo.empty()) return u;
  // Batches of one node per thread, nearest first, for up to kBackgroundJobMs: about a frame, so
  // the worker is not idle while the window draws, and the order follows the camera.
  // Frames drawn while the camera moves come before the streaming; a still view's frames are
  // copies of the last, or (opening a scene) drawn as nodes arrive, and would starve it.
  bool nicer = moving && settings_.backgroundNiceness > 0;
  std::unique_ptr<Worker>& w = workers_[nicer ? 1 : 0];
  if (!w)  // as many threads as TBB would use (it follows the process's CPU affinity)
    w = std::make_unique<Worker>(
        WorkerOptions{tbb::this_task_arena::max_concurrency(), nicer ? settings_.backgroundNiceness : 0});
  Worker* worker = worker_ = w.get();
  size_t batch = size_t(std::max(2, worker->threadCount()));
  jobNodes_ = std::move(todo);
  double jobMs = resting() ? kRestingJobMs : kBackgroundJobMs;
  worker->submit([this, worker, batch, jobMs] {
    auto start = std::chrono::steady_clock::now();
    size_t done = 0;
    std::vector<Made> made;
    while (done < jobNodes_.size()) {
      size_t n = std::min(batch, jobNodes_.size() - done);
      makeInto(
          {jobNodes_.begin() + ptrdiff_t(done), jobNodes_.begin() + ptrdiff_t(done + n)}, made,
          [worker](size_t count, const std::function<void(size_t)>& body) { worker->forEach(count, body); });
      for (Made& m : made) jobMade_.push_back(std::move(m));
      done += n;
      if (hurry_ ||
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() >=
              jobMs)
        break;
    }
    jobNodes_.resize(done);
  });
  return u;
}

LodTerrain::Update LodTerrain::update(glm::vec3 camera, const BoxFilter& visible, double budgetMs,
                                      bool outOfView) {
  auto start = std::chrono::steady_clock::now();
  waitForBackground();
  bool still = stoodStill(camera);
  updatedFrom_ = camera;
  select(camera);
  const std::vector<LodNode>& nodes = selection_;
  size_t inView = 0;
  std::vector<LodNode> todo = nodesToMake(nodes, camera, visible, outOfView, still, &inView);
  // Without a budget all at once (the chunk generation shares column work best); with one, in
  // batches of one node per thread.
  size_t batch =
      std::isinf(budgetMs) ? todo.size() : size_t(std::max(2, tbb::this_task_arena::max_concurrency()));
  size_t done = 0;
  while (done < todo.size()) {
    size_t n = std::min(batch, todo.size() - done);
    make({todo.begin() + ptrdiff_t(done), todo.begin() + ptrdiff_t(done + n)});
    done += n;
    if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() >=
        budgetMs)
      break;
  }
  std::vector<LodNode> unmade(todo.begin() + ptrdiff_t(done), todo.end());
  pending_ = unmade.size();
  pendingInView_ = inView > done ? inView - done : 0;  // the visible ones come first
  Update u = commit(unmade);
  u.complete = pending_ == 0;
  if (done > 0 || !u.removed.empty()) dropUnreadIfSelectionChanged();
  return u;
}

void LodTerrain::invalidate(const Box& voxelBox) {
  waitForBackground();  // what it made is then among the made meshes the edit may drop
  Box grown{voxelBox.min - IVec3(kMaxMeshPadding), voxelBox.max + IVec3(kMaxMeshPadding)};
  // The world chunks the edit wrote: all their samples are the world's now (edited chunks are
  // read whole), so the cached level chunks take them again there, instead of being made anew.
  Box edited{chunkOf(grown.min).origin(), chunkOf(grown.max - IVec3(1)).origin() + IVec3(kChunkEdge)};
  for (auto& [key, chunk] : chunks_) {
    int span = kChunkEdge << key.level;
    IVec3 lo = key.c.origin() * (1 << key.level);
    if (!Box{lo, lo + IVec3(span)}.intersect(edited).empty())
      source_.refreshEdits(key.level, key.c, edited, chunk);
  }
  // A node's mesh reads its column's samples and a few beyond: Marching Cubes' apron, at its
  // level's spacing (the coarser level's samples its sides take lie within its column). Samples
  // are points of the world's voxels, so only those in the box changed. The ambient occlusion
  // reads further (kOcclusionReach samples): the rows remade here take the edit's occlusion, but
  // rows and nodes beyond the apron keep theirs until they are next made. Remaking every row
  // within the occlusion's reach made each streamed stroke about three times as slow.
  auto reachOf = [](const LodNode& n) { return (kMaxMeshPadding + 1) << n.level; };
  auto reads = [&](const LodNode& n) {
    int reach = reachOf(n);
    Box b{{n.minX() - reach, source_.bounds().min.y - reach, n.minZ() - reach},
          {n.minX() + n.width() + reach, source_.bounds().max.y + reach, n.minZ() + n.width() + reach}};
    return !b.intersect(grown).empty();
  };
  for (const auto& [n, mesh] : meshes_) {
    if (!reads(n)) continue;
    // The chunk rows whose cells read the changed samples (a row's cells read a few beyond it).
    int span = kChunkEdge << n.level, reach = reachOf(n);
    int rowCount = source_.levelChunkBox(n.level).size().y;
    int base = source_.levelChunkBox(n.level).min.y * span;
    Rows r{std::max(0, floorDiv(grown.min.y - reach - base, span)),
           std::min(rowCount - 1, floorDiv(grown.max.y - 1 + reach - base, span))};
    if (r.lo > r.hi) r = {0, rowCount - 1};
    auto [it, fresh] = stale_.emplace(n, r);
    if (!fresh) it->second = {std::min(it->second.lo, r.lo), std::max(it->second.hi, r.hi)};
  }
  for (auto it = ready_.begin(); it != ready_.end();)
    it = reads(it->first) ? ready_.erase(it) : std::next(it);
}

float LodTerrain::fullDetailReach(glm::vec3 p) const {
  float d = std::numeric_limits<float>::infinity();
  for (const auto& [n, mesh] : meshes_)
    if (n.level > 0) d = std::min(d, distanceToNode(n, source_.bounds(), p));
  return d;
}

size_t LodTerrain::triangleCount() const {
  size_t n = 0;
  for (const auto& [node, mesh] : meshes_) n += mesh.triangleCount();
  return n;
}

}  // namespace oe
