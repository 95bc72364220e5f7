#pragma once
// glTF 2.0 export of the terrain: one mesh with a primitive per chunk (positions, unit normals,
// vertex colours from each material's mean albedo times the vertex's ambient occlusion), one
// rough, non-metallic material; and of the
// placed models: a mesh per model type (a primitive per part, its texture embedded as PNG, leaf
// cards alphaMode MASK and double-sided), instanced with EXT_mesh_gpu_instancing or as one plain
// node per instance. Written as a single .glb, or as .gltf with a .bin beside it.
#include <string>

#include "core/image/Png.h"
#include "core/mesh/TerrainMesh.h"
#include "core/scene/InstanceSet.h"
#include "core/scene/ModelLibrary.h"
#include "core/util/Progress.h"
#include "core/util/Result.h"

namespace oe {

struct GltfOptions {
  bool binary = true;  // .glb; false: .gltf + .bin
  // Linear RGB mean albedo per material id (index = id); ids past the end export as mid grey.
  std::vector<glm::vec3> materialColours;
  // Optional: each terrain material's texture (RGBA) and metres per repeat. When given, the
  // terrain has one glTF material per terrain material with its texture, and texture coordinates
  // projected along each vertex's dominant normal axis; the vertex colours are then grey, the
  // ambient occlusion alone (glTF multiplies the base colour texture by them).
  std::vector<Image8> materialTextures;
  std::vector<float> materialTiling;
  // Models: set both to export the instances (types whose model fails to load are skipped and
  // named in skippedTypes).
  const InstanceSet* instances = nullptr;
  ModelLibrary* library = nullptr;
  bool instancing = true;  // EXT_mesh_gpu_instancing; false: a node per instance
  std::vector<std::string>* skippedTypes = nullptr;
  Progress* progress = nullptr;  // optional
};

// path's extension is not looked at: options.binary decides. The .bin of a .gltf is named after it.
Status exportGltf(const std::string& path, const World& world, const TerrainMesh& mesh,
                  const GltfOptions& options);

}  // namespace oe
