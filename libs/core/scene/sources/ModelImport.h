#pragma once
// Users' model files (glTF 2.0, GLB, OBJ, FBX and the other formats assimp reads) as a Model:
// node transforms baked in, triangles only, base-colour textures (embedded or beside the file,
// never outside its folder) resized to 256x256. Parts whose texture has transparent texels become
// alpha-tested cutouts. A missing, corrupt or unsupported file is an error, never a crash.
#include <filesystem>

#include "core/scene/Model.h"
#include "core/util/Result.h"

namespace oe {

inline constexpr int kModelTextureSize = 256;
inline constexpr size_t kMaxImportTriangles = 2'000'000;

Result<Model> importModel(const std::filesystem::path& file);

// A texture resized to kModelTextureSize squared, RGBA.
Image8 toModelTexture(const Image8& image);

}  // namespace oe
