#pragma once
// The instances of a scene, with a grid over x/z for radius queries (spacing, erase, re-snap) and
// the types changed since the renderer last asked.
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/scene/Instance.h"

namespace oe {

class InstanceSet {
 public:
  static constexpr float kCellSize = 8.0f;  // metres, of the x/z query grid

  // Adds an instance; a zero id gets the next free one. Returns the id. Asserts the id is unused.
  uint32_t add(Instance inst);
  std::optional<Instance> remove(uint32_t id);
  // Replaces the instance with the same id; false if there is none.
  bool update(const Instance& inst);
  const Instance* find(uint32_t id) const;
  void clear();

  size_t size() const { return items_.size(); }
  std::span<const Instance> all() const { return items_; }
  size_t countOfType(uint32_t type) const;
  uint32_t nextId() const { return nextId_; }

  // Calls fn for every instance whose position lies within `radius` of `centre` on x/z (and, if
  // maxDy >= 0, within maxDy of it on y).
  void forEachNear(glm::vec3 centre, float radius, float maxDy,
                   const std::function<void(const Instance&)>& fn) const;
  bool anyNear(glm::vec3 centre, float radius, const std::function<bool(const Instance&)>& match) const;

  // Applies / reverts an undo record.
  void apply(const InstanceDelta& d);
  void revert(const InstanceDelta& d);

  // Types whose instances changed since the last call (the renderer re-uploads only those).
  std::set<uint32_t> takeChangedTypes();
  bool hasChanges() const { return !changed_.empty(); }

  // For saving in place: ids added or changed, and ids removed, since clearUnsaved().
  const std::set<uint32_t>& unsavedIds() const { return unsaved_; }
  const std::set<uint32_t>& removedIds() const { return removed_; }
  void clearUnsaved() { unsaved_.clear(), removed_.clear(); }
  void markAllUnsaved();

 private:
  static uint64_t cellKey(int cx, int cz) { return (uint64_t(uint32_t(cx)) << 32) | uint32_t(cz); }
  static int cellOf(float v);
  void gridInsert(const Instance& i);
  void gridErase(const Instance& i);
  std::vector<Instance> items_;
  std::unordered_map<uint32_t, size_t> index_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> grid_;
  std::set<uint32_t> changed_;
  std::set<uint32_t> unsaved_, removed_;
  uint32_t nextId_ = 1;
};

}  // namespace oe
