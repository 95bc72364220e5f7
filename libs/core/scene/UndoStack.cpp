#include "core/scene/UndoStack.h"

#include <zstd.h>

#include <algorithm>
#include <cassert>

#include "core/scene/InstanceSet.h"

namespace oe {

std::vector<uint8_t> compressVoxels(const std::vector<Voxel>& v) {
  // Planes compress better than interleaved pairs.
  thread_local std::vector<uint8_t> raw;
  raw.resize(v.size() * 2);
  for (size_t i = 0; i < v.size(); ++i) {
    raw[i] = uint8_t(v[i].density);
    raw[v.size() + i] = v[i].material;
  }
  std::vector<uint8_t> out(ZSTD_compressBound(raw.size()));
  size_t n = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), 1);
  assert(!ZSTD_isError(n));
  out.resize(n);
  out.shrink_to_fit();
  return out;
}

bool decompressVoxels(const std::vector<uint8_t>& data, size_t count, std::vector<Voxel>& out) {
  thread_local std::vector<uint8_t> raw;
  raw.resize(count * 2);
  size_t n = ZSTD_decompress(raw.data(), raw.size(), data.data(), data.size());
  if (ZSTD_isError(n) || n != raw.size()) return false;
  out.resize(count);
  for (size_t i = 0; i < count; ++i) out[i] = {int8_t(raw[i]), raw[count + i]};
  return true;
}

void UndoStack::record(std::string label, const Box& box, const std::vector<Voxel>& before,
                       const World& after, InstanceDelta delta) {
  assert(before.size() == size_t(box.volume()));
  std::vector<Voxel> now(before.size());
  after.readVoxels(box, now.data());
  Step s{std::move(label), {}, {}};
  s.pieces.push_back({box, compressVoxels(before), compressVoxels(now)});
  if (!delta.empty()) s.instances.push_back(std::move(delta));
  push(std::move(s));
}

void UndoStack::recordInstances(std::string label, InstanceDelta delta) {
  Step s{std::move(label), {}, {}};
  s.instances.push_back(std::move(delta));
  push(std::move(s));
}

void UndoStack::mergeSince(uint64_t mark, std::string label) {
  size_t first = mark > dropped_ ? size_t(mark - dropped_) : 0;
  if (next_ != steps_.size() || first + 2 > steps_.size()) return;
  // The stamps' pieces and instance changes in order: undo lays the pieces' "before" back from
  // the newest to the oldest, redo their "after" from the oldest to the newest. No box around
  // the whole drag is stored, so a long diagonal stroke costs no more than its stamps.
  Step merged{std::move(label), {}, {}};
  for (size_t i = first; i < steps_.size(); ++i) {
    bytes_ -= steps_[i].bytes();
    for (Piece& p : steps_[i].pieces) merged.pieces.push_back(std::move(p));
    for (InstanceDelta& d : steps_[i].instances) merged.instances.push_back(std::move(d));
  }
  steps_.erase(steps_.begin() + long(first), steps_.end());
  next_ = steps_.size();
  push(std::move(merged));
}

void UndoStack::push(Step s) {
  while (steps_.size() > next_) {
    bytes_ -= steps_.back().bytes();
    steps_.pop_back();
  }
  bytes_ += s.bytes();
  steps_.push_back(std::move(s));
  next_ = steps_.size();
  trim();
}

void UndoStack::trim() {
  while (bytes_ > budget_ && steps_.size() > 1) {  // the newest step always stays
    bytes_ -= steps_.front().bytes();
    steps_.pop_front();
    ++dropped_;
    if (next_ > 0) --next_;
  }
}

namespace {
// Writes one side (before or after) of a piece back into the world; returns the box written.
Box restore(World& world, const Box& box, const std::vector<uint8_t>& side) {
  if (box.empty()) return {};
  std::vector<Voxel> v;
  bool ok = decompressVoxels(side, size_t(box.volume()), v);
  assert(ok);  // the stack wrote these bytes itself
  (void)ok;
  world.writeVoxels(box, v.data());
  return box;
}

}  // namespace

Box UndoStack::undo(World& world, InstanceSet* instances) {
  if (!canUndo()) return {};
  const Step& s = steps_[--next_];
  if (instances)
    for (size_t i = s.instances.size(); i-- > 0;) instances->revert(s.instances[i]);
  Box written;
  for (size_t i = s.pieces.size(); i-- > 0;)
    written = written.unite(restore(world, s.pieces[i].box, s.pieces[i].before));
  return written;
}

Box UndoStack::redo(World& world, InstanceSet* instances) {
  if (!canRedo()) return {};
  const Step& s = steps_[next_++];
  if (instances)
    for (const InstanceDelta& d : s.instances) instances->apply(d);
  Box written;
  for (const Piece& p : s.pieces) written = written.unite(restore(world, p.box, p.after));
  return written;
}

void UndoStack::clear() {
  steps_.clear();
  next_ = 0;
  bytes_ = 0;
  dropped_ = 0;
}

}  // namespace oe
