#pragma once
// Everything a scene file holds, as text: two scenes with the same fingerprint save to the same
// rows. For round-trip and crash-safety checks (tests and fuzzers).
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/CameraBookmarks.h"
#include "core/scene/Scene.h"

namespace oe::test {

inline std::string sceneFingerprint(const World& world, const SceneSettings& meta, const Catalog& catalog,
                                    const InstanceSet& instances) {
  std::ostringstream s;
  s.precision(9);
  s << world.contentHash() << ' ' << meta.generator << ' ' << meta.seed << ' ' << meta.sunAzimuthDegrees
    << ' ' << meta.sunElevationDegrees << ' ' << cameraBookmarksJson(meta.cameras) << '\n'
    << catalog.toJson(true) << '\n';
  std::vector<Instance> all(instances.all().begin(), instances.all().end());
  std::sort(all.begin(), all.end(), [](const Instance& a, const Instance& b) { return a.id < b.id; });
  for (const Instance& i : all)
    s << i.id << ' ' << catalog[i.type].name << ' ' << i.position.x << ' ' << i.position.y << ' '
      << i.position.z << ' ' << i.rotation.x << ' ' << i.rotation.y << ' ' << i.rotation.z << ' '
      << i.rotation.w << ' ' << i.scale << ' ' << i.seed << '\n';
  return s.str();
}
inline std::string sceneFingerprint(const Scene& c) {
  return sceneFingerprint(*c.world, c.settings, c.catalog, c.instances);
}

}  // namespace oe::test
