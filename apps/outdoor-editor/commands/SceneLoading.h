#pragma once
// Shared by commands: load a scene file or fail with a UserError.
#include <string>

#include "commands/Command.h"
#include "core/io/SceneFile.h"

namespace oe::cli {

inline Scene loadSceneOrThrow(const std::string& path) {
  auto r = loadAnyScene(path);
  if (!r) throw UserError(r.error());
  return std::move(r.value());
}

}  // namespace oe::cli
