#pragma once
// Undo and redo of edits, each stored as the compressed voxels of the box it changed, before and
// after, and what it did to placed models. Memory is bounded by a budget: the oldest steps are
// dropped first.
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "core/scene/Instance.h"
#include "core/voxel/World.h"

namespace oe {

class InstanceSet;

class UndoStack {
 public:
  explicit UndoStack(size_t budgetBytes = size_t(256) << 20) : budget_(budgetBytes) {}

  // Records that `box` changed from `before` (box.volume() voxels, x fastest) to what the world
  // holds now, and that instances changed by `delta` in the same step. Clears the redo steps.
  void record(std::string label, const Box& box, const std::vector<Voxel>& before, const World& after,
              InstanceDelta delta = {});
  // A step that changed only instances (placing, scattering, erasing).
  void recordInstances(std::string label, InstanceDelta delta);

  // Where the next step will land. mergeSince(mark) then folds every step recorded after it into
  // one (a brush drag of many stamps becomes one undo step). Does nothing if fewer than two steps
  // were recorded since, or some of them are undone.
  uint64_t mark() const { return dropped_ + next_; }
  void mergeSince(uint64_t mark, std::string label);

  bool canUndo() const { return next_ > 0; }
  bool canRedo() const { return next_ < steps_.size(); }
  // Restores the world (and instances, if given) before / after the step; returns a box around
  // the voxels written (empty if the step changed none or there is nothing to do).
  Box undo(World& world, InstanceSet* instances = nullptr);
  Box redo(World& world, InstanceSet* instances = nullptr);

  size_t size() const { return steps_.size(); }
  size_t undoCount() const { return next_; }
  size_t bytes() const { return bytes_; }
  const std::string& label(size_t i) const { return steps_[i].label; }
  void clear();

 private:
  struct Piece {
    Box box;
    std::vector<uint8_t> before, after;  // zstd frames of densities then materials
  };
  struct Step {
    std::string label;
    std::vector<Piece> pieces;             // one per stamp; redone in order, undone in reverse
    std::vector<InstanceDelta> instances;  // likewise
    size_t bytes() const {
      size_t n = 0;
      for (const Piece& p : pieces) n += p.before.size() + p.after.size();
      for (const InstanceDelta& d : instances) n += d.bytes();
      return n;
    }
  };
  void push(Step s);
  void trim();
  std::deque<Step> steps_;
  size_t next_ = 0;       // steps_[0, next_) can be undone
  uint64_t dropped_ = 0;  // steps trimmed from the front so far
  size_t budget_;
  size_t bytes_ = 0;
};

// Compresses box.volume() voxels (densities then materials) / restores them. decompress returns
// false if the data does not hold exactly `count` voxels.
std::vector<uint8_t> compressVoxels(const std::vector<Voxel>& voxels);
bool decompressVoxels(const std::vector<uint8_t>& data, size_t count, std::vector<Voxel>& out);

}  // namespace oe
