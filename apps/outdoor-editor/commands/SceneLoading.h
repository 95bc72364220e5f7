#pragma once
// Shared by commands: load a scene file or fail with a UserError.
#include <string>

#include "commands/Command.h"
#include "core/io/SceneFile.h"

namespace oe::cli {

inline Scene loadSceneOrThrow(const std::string& path, WorldLoad load = WorldLoad::Whole) {
  auto r = loadAnyScene(path, nullptr, load);
  if (!r) throw UserError(r.error());
  return std::move(r.value());
}

}  // namespace oe::cli
