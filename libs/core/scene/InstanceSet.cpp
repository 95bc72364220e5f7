#include "core/scene/InstanceSet.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace oe {

int InstanceSet::cellOf(float v) {
  return int(std::floor(v / kCellSize));
}

void InstanceSet::gridInsert(const Instance& i) {
  grid_[cellKey(cellOf(i.position.x), cellOf(i.position.z))].push_back(i.id);
}

void InstanceSet::gridErase(const Instance& i) {
  auto it = grid_.find(cellKey(cellOf(i.position.x), cellOf(i.position.z)));
  assert(it != grid_.end());
  auto& ids = it->second;
  ids.erase(std::find(ids.begin(), ids.end(), i.id));
  if (ids.empty()) grid_.erase(it);
}

uint32_t InstanceSet::add(Instance inst) {
  if (inst.id == 0) inst.id = nextId_;
  assert(!index_.count(inst.id));
  nextId_ = std::max(nextId_, inst.id + 1);
  index_[inst.id] = items_.size();
  items_.push_back(inst);
  gridInsert(inst);
  changed_.insert(inst.type);
  unsaved_.insert(inst.id);
  removed_.erase(inst.id);
  return inst.id;
}

std::optional<Instance> InstanceSet::remove(uint32_t id) {
  auto it = index_.find(id);
  if (it == index_.end()) return std::nullopt;
  size_t i = it->second;
  Instance gone = items_[i];
  gridErase(gone);
  index_.erase(it);
  if (i + 1 != items_.size()) {
    items_[i] = items_.back();
    index_[items_[i].id] = i;
  }
  items_.pop_back();
  changed_.insert(gone.type);
  unsaved_.erase(id);
  removed_.insert(id);
  return gone;
}

bool InstanceSet::update(const Instance& inst) {
  auto it = index_.find(inst.id);
  if (it == index_.end()) return false;
  Instance& cur = items_[it->second];
  gridErase(cur);
  changed_.insert(cur.type);
  cur = inst;
  gridInsert(cur);
  changed_.insert(cur.type);
  unsaved_.insert(cur.id);
  return true;
}

const Instance* InstanceSet::find(uint32_t id) const {
  auto it = index_.find(id);
  return it == index_.end() ? nullptr : &items_[it->second];
}

void InstanceSet::clear() {
  for (const Instance& i : items_) changed_.insert(i.type), removed_.insert(i.id);
  unsaved_.clear();
  items_.clear();
  index_.clear();
  grid_.clear();
}

size_t InstanceSet::countOfType(uint32_t type) const {
  return size_t(
      std::count_if(items_.begin(), items_.end(), [&](const Instance& i) { return i.type == type; }));
}

void InstanceSet::forEachNear(glm::vec3 c, float r, float maxDy,
                              const std::function<void(const Instance&)>& fn) const {
  anyNear(c, r, [&](const Instance& i) {
    if (maxDy < 0 || std::fabs(i.position.y - c.y) <= maxDy) fn(i);
    return false;
  });
}

bool InstanceSet::anyNear(glm::vec3 c, float r, const std::function<bool(const Instance&)>& match) const {
  if (!(r >= 0.0f) || items_.empty()) return false;
  int x0 = cellOf(c.x - r), x1 = cellOf(c.x + r), z0 = cellOf(c.z - r), z1 = cellOf(c.z + r);
  float r2 = r * r;
  for (int cx = x0; cx <= x1; ++cx)
    for (int cz = z0; cz <= z1; ++cz) {
      auto it = grid_.find(cellKey(cx, cz));
      if (it == grid_.end()) continue;
      for (uint32_t id : it->second) {
        const Instance& i = items_[index_.at(id)];
        float dx = i.position.x - c.x, dz = i.position.z - c.z;
        if (dx * dx + dz * dz <= r2 && match(i)) return true;
      }
    }
  return false;
}

void InstanceSet::apply(const InstanceDelta& d) {
  for (const Instance& i : d.removed) remove(i.id);
  for (const auto& [before, after] : d.moved) update(after);
  for (const Instance& i : d.added) add(i);
}

void InstanceSet::revert(const InstanceDelta& d) {
  for (const Instance& i : d.added) remove(i.id);
  for (const auto& [before, after] : d.moved) update(before);
  for (const Instance& i : d.removed) add(i);
}

void InstanceSet::markAllUnsaved() {
  for (const Instance& i : items_) unsaved_.insert(i.id);
}

std::set<uint32_t> InstanceSet::takeChangedTypes() {
  std::set<uint32_t> out;
  out.swap(changed_);
  return out;
}

}  // namespace oe
