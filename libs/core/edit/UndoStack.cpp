#include "core/edit/UndoStack.h"

#include <zstd.h>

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
  push(Step{std::move(label), box, compressVoxels(before), compressVoxels(now), std::move(delta)});
}

void UndoStack::recordInstances(std::string label, InstanceDelta delta) {
  push(Step{std::move(label), Box{}, {}, {}, std::move(delta)});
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
    if (next_ > 0) --next_;
  }
}

namespace {
// Writes one side (before or after) of a step back into the world.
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
  if (instances) instances->revert(s.instances);
  return restore(world, s.box, s.before);
}

Box UndoStack::redo(World& world, InstanceSet* instances) {
  if (!canRedo()) return {};
  const Step& s = steps_[next_++];
  if (instances) instances->apply(s.instances);
  return restore(world, s.box, s.after);
}

void UndoStack::clear() {
  steps_.clear();
  next_ = 0;
  bytes_ = 0;
}

}  // namespace oe
