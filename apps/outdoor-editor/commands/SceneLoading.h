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

// A scene as the editor opens it: whole, or (a world too large to generate whole) its stored
// chunks only, the rest left to its generator; *streamed says which.
inline Scene loadSceneAsOpened(const std::string& path, bool* streamed) {
  auto r = loadAnyScene(path, nullptr, WorldLoad::Whole);
  *streamed = !r && r.error().ends_with(kTooLargeToHoldWhole);
  if (*streamed) r = loadAnyScene(path, nullptr, WorldLoad::EditedOnly);
  if (!r) throw UserError(r.error());
  return std::move(r.value());
}

}  // namespace oe::cli
