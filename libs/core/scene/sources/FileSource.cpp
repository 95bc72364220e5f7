// A user's model file (glTF, GLB, OBJ, FBX, ...), read through assimp.
#include "core/scene/ScenePaths.h"
#include "core/scene/sources/ModelImport.h"
#include "core/scene/sources/Sources.h"

namespace oe {

Result<Model> FileSource::load(const ModelLoadContext& ctx) const {
  auto path = resolveModelPath(ctx.folder, path_);
  if (!path) return Error{path.error()};
  return importModel(path.value());
}

}  // namespace oe
