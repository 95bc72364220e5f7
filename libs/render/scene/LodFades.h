#pragma once
// Cross-fades between levels of detail. When the terrain's levels change (a node replaced by its
// children as the camera nears, or by its parent as it leaves), the old mesh stays drawn for a
// moment while the new one dithers in over it and the old one out, in complementary pixels of the
// same ordered dither, so every pixel shows one of them: the change does not pop. A node remade
// at its own level (an edit, new neighbours) keeps its state, and one with nothing to fade against
// (ground appearing for the first time) swaps at once.
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>

#include "core/voxel/Coords.h"
#include "core/voxel/lod/LodSelection.h"

namespace oe::render {

class LodFades {
 public:
  // seconds: how long a change takes; 0: none fade.
  explicit LodFades(double seconds) : seconds_(seconds) {}

  // The GPU key of a node (as Renderer::updateLodNodes uploads it).
  static ChunkCoord keyOf(const LodNode& n) { return {n.x, n.level, n.z}; }

  // Nodes added and removed by one update of the levels, at time now (seconds). Returns the
  // removed ones to drop at once; the others stay to fade out, until expired() names them.
  std::vector<ChunkCoord> update(std::span<const LodNode> added, std::span<const LodNode> removed,
                                 double now);
  // The nodes whose fade-out has ended by now (forgotten here: drop them).
  std::vector<ChunkCoord> expired(double now);
  // A key's dither thresholds now: its pixels whose threshold lies in [x, y) are drawn; (0, 1)
  // when it is not fading.
  glm::vec2 window(ChunkCoord key, double now) const;
  bool fadingOut(ChunkCoord key) const;
  bool active() const { return !fades_.empty(); }
  // Ends every fade now (the time went another way): returns the nodes fading out, to drop.
  std::vector<ChunkCoord> finish();
  void clear() { fades_.clear(); }

 private:
  struct Fade {
    double start;
    bool out;
    LodNode node;
  };
  double progress(const Fade& f, double now) const;
  void settleUnder(std::span<const LodNode> in, std::span<const LodNode> out, std::span<const LodNode> added,
                   std::vector<ChunkCoord>& dropNow);
  std::unordered_map<ChunkCoord, Fade, ChunkCoordHash> fades_;
  double seconds_;
};

}  // namespace oe::render
