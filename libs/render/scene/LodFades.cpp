#include "render/scene/LodFades.h"

#include <algorithm>

namespace oe::render {
namespace {

bool overlaps(const LodNode& a, const LodNode& b) {
  return a.minX() < b.minX() + b.width() && b.minX() < a.minX() + a.width() &&
         a.minZ() < b.minZ() + b.width() && b.minZ() < a.minZ() + a.width();
}

bool contains(std::span<const LodNode> nodes, const LodNode& n) {
  return std::find(nodes.begin(), nodes.end(), n) != nodes.end();
}

}  // namespace

std::vector<ChunkCoord> LodFades::update(std::span<const LodNode> added, std::span<const LodNode> removed,
                                         double now) {
  // A level change: a node added over a removed one of another level, or removed under one.
  auto replaces = [&](const LodNode& n, std::span<const LodNode> others) {
    for (const LodNode& o : others)
      if (o.level != n.level && overlaps(n, o)) return true;
    return false;
  };
  std::vector<LodNode> in, out;
  if (seconds_ > 0) {
    for (const LodNode& n : added)
      if (!contains(removed, n) && replaces(n, removed)) in.push_back(n);
    for (const LodNode& n : removed)
      if (!contains(added, n) && replaces(n, added)) out.push_back(n);
  }
  std::vector<ChunkCoord> dropNow;
  settleUnder(in, out, added, dropNow);
  for (const LodNode& n : added)  // back, with nothing of another level under it: whole
    if (!contains(removed, n) && !contains(in, n)) fades_.erase(keyOf(n));
  for (const LodNode& n : removed) {
    if (contains(added, n) || contains(out, n)) continue;  // remade at its own level: as it was
    fades_.erase(keyOf(n));
    dropNow.push_back(keyOf(n));
  }
  for (const LodNode& n : in) fades_[keyOf(n)] = {now, false, n};
  for (const LodNode& n : out) fades_[keyOf(n)] = {now, true, n};
  return dropNow;
}

void LodFades::settleUnder(std::span<const LodNode> in, std::span<const LodNode> out,
                           std::span<const LodNode> added, std::vector<ChunkCoord>& dropNow) {
  // Two fades over one patch of ground would leave pixels that neither draws: the fades running
  // under a new change end first (those fading out go, those fading in are whole), and in turn
  // those under them. (Turning back midway is such a case: it restarts, a jump of the share.)
  std::vector<LodNode> affected(in.begin(), in.end());
  affected.insert(affected.end(), out.begin(), out.end());
  for (bool grew = !affected.empty(); grew;) {
    grew = false;
    for (auto it = fades_.begin(); it != fades_.end();) {
      const LodNode& n = it->second.node;
      if (std::none_of(affected.begin(), affected.end(), [&](const LodNode& a) { return overlaps(a, n); })) {
        ++it;
        continue;
      }
      affected.push_back(n);
      if (it->second.out && !contains(added, n)) dropNow.push_back(it->first);
      it = fades_.erase(it);
      grew = true;
    }
  }
}

std::vector<ChunkCoord> LodFades::finish() {
  std::vector<ChunkCoord> out;
  for (const auto& [key, f] : fades_)
    if (f.out) out.push_back(key);
  fades_.clear();
  return out;
}

bool LodFades::fadingOut(ChunkCoord key) const {
  auto it = fades_.find(key);
  return it != fades_.end() && it->second.out;
}

std::vector<ChunkCoord> LodFades::expired(double now) {
  std::vector<ChunkCoord> out;
  for (auto it = fades_.begin(); it != fades_.end();) {
    if (progress(it->second, now) >= 1.0) {
      if (it->second.out) out.push_back(it->first);
      it = fades_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

glm::vec2 LodFades::window(ChunkCoord key, double now) const {
  auto it = fades_.find(key);
  if (it == fades_.end()) return {0.0f, 1.0f};
  float a = float(progress(it->second, now));
  // Fading in: the pixels below a; fading out: those at or above it (the complement).
  return it->second.out ? glm::vec2(a, 1.0f) : glm::vec2(0.0f, a);
}

double LodFades::progress(const Fade& f, double now) const {
  return std::clamp((now - f.start) / seconds_, 0.0, 1.0);
}

}  // namespace oe::render
