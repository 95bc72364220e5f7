#include "core/scene/sources/ModelImport.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cmath>
#include <cstring>
#include <system_error>

#include <glm/geometric.hpp>

#include "core/image/ImageConvert.h"
#include "core/scene/ScenePaths.h"

namespace oe {

namespace fs = std::filesystem;

Image8 toModelTexture(const Image8& image) {
  return resizeRgbaSrgb(toRgba(image), kModelTextureSize, kModelTextureSize);
}

namespace {


Image8 solid(aiColor4D c) {
  Image8 im;
  im.width = im.height = kModelTextureSize;
  im.channels = 4;
  auto toByte = [](float v) {
    v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 1.0f;
    // Material colours are linear; textures are sRGB.
    float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return uint8_t(std::lround(s * 255.0f));
  };
  uint8_t rgba[4] = {toByte(c.r), toByte(c.g), toByte(c.b), 255};
  im.pixels.resize(size_t(kModelTextureSize) * kModelTextureSize * 4);
  for (size_t i = 0; i < im.pixels.size(); i += 4) std::memcpy(&im.pixels[i], rgba, 4);
  return im;
}

// The base-colour texture of a material: embedded ("*N" or by name), or a file next to the model.
Result<Image8> materialTexture(const aiScene* scene, const aiMaterial* mat, const fs::path& folder) {
  aiString path;
  bool has = mat->GetTexture(aiTextureType_BASE_COLOR, 0, &path) == AI_SUCCESS ||
             mat->GetTexture(aiTextureType_DIFFUSE, 0, &path) == AI_SUCCESS;
  aiColor4D colour(1, 1, 1, 1);
  if (mat->Get(AI_MATKEY_BASE_COLOR, colour) != AI_SUCCESS) mat->Get(AI_MATKEY_COLOR_DIFFUSE, colour);
  if (!has) return solid(colour);
  if (const aiTexture* t = scene->GetEmbeddedTexture(path.C_Str())) {
    if (t->mHeight == 0) return decodeImage(reinterpret_cast<const uint8_t*>(t->pcData), t->mWidth);
    if (t->mWidth > 8192 || t->mHeight > 8192) return Error{"an embedded texture is larger than 8192x8192"};
    Image8 im;
    im.width = int(t->mWidth), im.height = int(t->mHeight), im.channels = 4;
    im.pixels.resize(size_t(t->mWidth) * t->mHeight * 4);
    for (size_t i = 0; i < size_t(t->mWidth) * t->mHeight; ++i) {
      const aiTexel& x = t->pcData[i];
      im.pixels[i * 4 + 0] = x.r, im.pixels[i * 4 + 1] = x.g, im.pixels[i * 4 + 2] = x.b,
                        im.pixels[i * 4 + 3] = x.a;
    }
    return im;
  }
  std::string rel = path.C_Str();
  for (char& c : rel)
    if (c == '\\') c = '/';
  auto file = resolveModelPath(folder, rel);
  if (!file) return Error{"texture " + rel + ": " + file.error()};
  std::error_code ec;
  auto size = fs::file_size(file.value(), ec);
  if (ec) return Error{"texture " + rel + " is missing"};
  if (size > (uintmax_t(1) << 30)) return Error{"texture " + rel + " is larger than 1 GiB"};
  std::vector<uint8_t> bytes(size);
  FILE* f = std::fopen(file.value().c_str(), "rb");
  if (!f) return Error{"cannot open texture " + rel};
  size_t got = std::fread(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  if (got != bytes.size()) return Error{"cannot read texture " + rel};
  auto im = decodeImage(bytes.data(), bytes.size());
  if (!im) return Error{"texture " + rel + ": " + im.error()};
  return im;
}

bool hasTransparency(const Image8& im) {
  for (size_t i = 3; i < im.pixels.size(); i += 4)
    if (im.pixels[i] < 128) return true;
  return false;
}

}  // namespace

Result<Model> importModel(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return Error{"model file " + file.string() + " does not exist"};
  Assimp::Importer importer;
  // Refuse to build anything absurd before post-processing allocates it.
  importer.SetPropertyInteger(AI_CONFIG_PP_SLM_TRIANGLE_LIMIT, 1000000);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_FlipUVs |
                         aiProcess_ValidateDataStructure | aiProcess_FindInvalidData);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    return Error{"cannot read model " + file.filename().string() + ": " + importer.GetErrorString()};
  if (scene->mNumMeshes == 0) return Error{"model " + file.filename().string() + " has no meshes"};
  Model m;
  m.name = file.stem().string();
  std::vector<int> textureOf(scene->mNumMaterials, -1);
  std::vector<bool> cutout(scene->mNumMaterials, false);
  size_t triangles = 0;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* mesh = scene->mMeshes[mi];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !mesh->HasNormals()) continue;
    triangles += mesh->mNumFaces;
    if (triangles > kMaxImportTriangles)
      return Error{"model " + file.filename().string() + " has more than 2 million triangles"};
    unsigned matIndex = mesh->mMaterialIndex < scene->mNumMaterials ? mesh->mMaterialIndex : 0;
    if (scene->mNumMaterials > 0 && textureOf[matIndex] < 0) {
      auto tex = materialTexture(scene, scene->mMaterials[matIndex], file.parent_path());
      if (!tex) return Error{"model " + file.filename().string() + ": " + tex.error()};
      Image8 t = toModelTexture(tex.value());
      cutout[matIndex] = hasTransparency(t);
      textureOf[matIndex] = int(m.textures.size());
      m.textures.push_back(std::move(t));
    }
    ModelPart part;
    part.name = mesh->mName.length ? mesh->mName.C_Str() : "mesh" + std::to_string(mi);
    if (scene->mNumMaterials == 0) {
      if (m.textures.empty()) m.textures.push_back(solid(aiColor4D(0.8f, 0.8f, 0.8f, 1.0f)));
      part.texture = 0;
    } else {
      part.texture = textureOf[matIndex];
      part.kind = cutout[matIndex] ? PartKind::Cutout : PartKind::Opaque;
    }
    part.vertices.resize(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      ModelVertex& o = part.vertices[v];
      const aiVector3D& p = mesh->mVertices[v];
      const aiVector3D& n = mesh->mNormals[v];
      o.position = {p.x, p.y, p.z};
      glm::vec3 nn(n.x, n.y, n.z);
      float len = glm::length(nn);
      o.normal = std::isfinite(len) && len > 1e-6f ? nn / len : glm::vec3(0, 1, 0);
      if (mesh->HasTextureCoords(0)) o.uv = {mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y};
      if (!std::isfinite(o.position.x) || !std::isfinite(o.position.y) || !std::isfinite(o.position.z) ||
          !std::isfinite(o.uv.x) || !std::isfinite(o.uv.y))
        return Error{"model " + file.filename().string() + " has non-finite vertex data"};
    }
    part.indices.reserve(size_t(mesh->mNumFaces) * 3);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)
          return Error{"model " + file.filename().string() + " has bad indices"};
        part.indices.push_back(face.mIndices[k]);
      }
    }
    if (!part.indices.empty()) m.parts.push_back(std::move(part));
  }
  if (m.parts.empty()) return Error{"model " + file.filename().string() + " has no triangles"};
  m.computeBounds();
  glm::vec3 ext = m.boundsMax - m.boundsMin;
  if (!(std::max({ext.x, ext.y, ext.z}) < 1e5f))
    return Error{"model " + file.filename().string() + " is larger than 100 km"};
  return m;
}

}  // namespace oe
