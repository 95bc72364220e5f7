#pragma once
// Where a type's model comes from, as a strategy: the built-in procedural kit, a user's model
// file (through assimp), or a composite of other sources. Adding a source is adding a file.
#include <filesystem>
#include <memory>

#include "core/scene/Model.h"
#include "core/scene/ModelType.h"

namespace oe {

struct ModelLoadContext {
  std::filesystem::path folder;  // user model paths are relative to it (the scene's folder)
};

class ModelSource {
 public:
  virtual ~ModelSource() = default;
  // The model, or why it cannot be had (missing or corrupt file, unknown generator).
  virtual Result<Model> load(const ModelLoadContext& ctx) const = 0;
};

std::unique_ptr<ModelSource> makeModelSource(const ModelSourceSpec& spec);
Result<Model> loadModel(const ModelSourceSpec& spec, const ModelLoadContext& ctx);

}  // namespace oe
