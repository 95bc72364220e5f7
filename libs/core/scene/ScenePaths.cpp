#include "core/scene/ScenePaths.h"

namespace oe {

namespace fs = std::filesystem;

Status checkRelativeModelPath(const std::string& rel) {
  if (rel.empty()) return Error{"a model file path is empty"};
  if (rel.size() > 1024) return Error{"a model file path is longer than 1024 characters"};
  if (rel.find('\0') != std::string::npos) return Error{"a model file path contains a NUL character"};
  fs::path p(rel);
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory() || rel[0] == '/' || rel[0] == '\\')
    return Error{"model file path '" + rel + "' must be relative to the scene's folder"};
  int depth = 0;
  for (const fs::path& part : p.lexically_normal()) {
    if (part == "..") {
      if (--depth < 0) return Error{"model file path '" + rel + "' leaves the scene's folder"};
    } else if (part != "." && !part.empty()) {
      ++depth;
    }
  }
  return {};
}

Result<fs::path> resolveModelPath(const fs::path& folder, const std::string& rel) {
  if (Status s = checkRelativeModelPath(rel); !s) return Error{s.error()};
  std::error_code ec;
  fs::path base = fs::weakly_canonical(folder.empty() ? fs::path(".") : folder, ec);
  if (ec) return Error{"cannot resolve the folder " + folder.string() + ": " + ec.message()};
  fs::path full = fs::weakly_canonical(base / rel, ec);
  if (ec) return Error{"cannot resolve " + rel + ": " + ec.message()};
  auto [b, f] = std::mismatch(base.begin(), base.end(), full.begin(), full.end());
  if (b != base.end()) return Error{"model file path '" + rel + "' leaves the scene's folder"};
  return full;
}

}  // namespace oe
