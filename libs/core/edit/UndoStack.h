#pragma once
// Undo and redo of edits, each stored as the compressed voxels of the box it changed, before and
// after. Memory is bounded by a budget: the oldest steps are dropped first.
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "core/voxel/World.h"

namespace oe {

class UndoStack {
 public:
  explicit UndoStack(size_t budgetBytes = size_t(256) << 20) : budget_(budgetBytes) {}

  // Records that `box` changed from `before` (box.volume() voxels, x fastest) to what the world
  // holds now. Clears the redo steps.
  void record(std::string label, const Box& box, const std::vector<Voxel>& before, const World& after);

  bool canUndo() const { return next_ > 0; }
  bool canRedo() const { return next_ < steps_.size(); }
  // Restores the world before / after the step; returns the box written (empty if nothing to do).
  Box undo(World& world);
  Box redo(World& world);

  size_t size() const { return steps_.size(); }
  size_t undoCount() const { return next_; }
  size_t bytes() const { return bytes_; }
  const std::string& label(size_t i) const { return steps_[i].label; }
  void clear();

 private:
  struct Step {
    std::string label;
    Box box;
    std::vector<uint8_t> before, after;  // zstd frames of densities then materials
  };
  void trim();
  std::deque<Step> steps_;
  size_t next_ = 0;  // steps_[0, next_) can be undone
  size_t budget_;
  size_t bytes_ = 0;
};

// Compresses box.volume() voxels (densities then materials) / restores them. decompress returns
// false if the data does not hold exactly `count` voxels.
std::vector<uint8_t> compressVoxels(const std::vector<Voxel>& voxels);
bool decompressVoxels(const std::vector<uint8_t>& data, size_t count, std::vector<Voxel>& out);

}  // namespace oe
