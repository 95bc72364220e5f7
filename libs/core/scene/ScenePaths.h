#pragma once
// Paths that scene and catalog files use to refer to users' model files: relative to the scene's
// folder and never leaving it, so a shared scene cannot read files elsewhere on a machine.
#include <filesystem>
#include <string>

#include "core/util/Result.h"

namespace oe {

// Refuses empty, absolute, and '..'-escaping paths (checked lexically).
Status checkRelativeModelPath(const std::string& relative);
// The file `relative` names inside `folder`: also refuses a path that leaves the folder through
// a symbolic link.
Result<std::filesystem::path> resolveModelPath(const std::filesystem::path& folder,
                                               const std::string& relative);

}  // namespace oe
