#include "core/io/GltfExport.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "core/image/Png.h"
#include "core/util/Files.h"
#include "core/voxel/Materials.h"

namespace oe {
namespace {

constexpr uint32_t kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr uint32_t kFloat = 5126, kUnsignedInt = 5125;

void append(std::vector<uint8_t>& bin, const void* p, size_t n) {
  const auto* b = static_cast<const uint8_t*>(p);
  bin.insert(bin.end(), b, b + n);
  while (bin.size() % 4) bin.push_back(0);
}

}  // namespace

Status exportGltf(const std::string& path, const World& world, const TerrainMesh& mesh,
                  const GltfOptions& opt) {
  using nlohmann::json;
  std::vector<uint8_t> bin;
  json views = json::array(), accessors = json::array(), primitives = json::array();
  auto addView = [&](const void* data, size_t bytes, uint32_t target) {
    size_t offset = bin.size();
    append(bin, data, bytes);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    if (target) views.back()["target"] = target;
    return views.size() - 1;
  };
  bool textured = !opt.materialTextures.empty() && opt.materialTiling.size() >= opt.materialTextures.size();
  json terrainMaterials = json::array(), images = json::array(), textures = json::array();
  if (textured) {
    for (size_t m = 0; m < opt.materialTextures.size(); ++m) {
      auto png = encodePng(opt.materialTextures[m]);
      if (!png) return Error{"cannot encode a terrain texture: " + png.error()};
      size_t view = bin.size();
      append(bin, png->data(), png->size());
      views.push_back({{"buffer", 0}, {"byteOffset", view}, {"byteLength", png->size()}});
      images.push_back({{"bufferView", views.size() - 1}, {"mimeType", "image/png"}});
      textures.push_back({{"source", images.size() - 1}, {"sampler", 0}});
      terrainMaterials.push_back(
          {{"name", std::string("terrain ") + std::string(materialName(MaterialId(m)))},
           {"pbrMetallicRoughness",
            {{"baseColorTexture", {{"index", textures.size() - 1}}},
             {"metallicFactor", 0.0},
             {"roughnessFactor", 0.95}}}});
    }
  }
  std::vector<glm::vec3> positions, normals, colours;
  std::vector<glm::vec2> uvs;
  std::vector<std::vector<uint32_t>> byMaterial(textured ? opt.materialTextures.size() : 0);
  progressBegin(opt.progress, "Exporting terrain", mesh.meshes().size());
  for (size_t i = 0; i < mesh.meshes().size(); ++i) {
    const ChunkMesh& m = mesh.meshes()[i];
    progressAdvance(opt.progress);
    if (progressCancelled(opt.progress)) return Error{kCancelled};  // nothing written yet
    if (m.empty()) continue;
    positions.clear(), normals.clear(), colours.clear(), uvs.clear();
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const MeshVertex& v : m.vertices) {
      positions.push_back(v.position);
      normals.push_back(v.normal);
      // glTF has no per-vertex occlusion: the vertex colour carries it (darkening direct light too).
      float ambient = float(v.ambient) / 255.0f;
      glm::vec3 albedo = textured                                  ? glm::vec3(1.0f)
                         : v.material < opt.materialColours.size() ? opt.materialColours[v.material]
                                                                   : glm::vec3(0.5f);
      colours.push_back(albedo * ambient);
      if (textured) {
        // The projection the renderer's dominant-axis sampling uses, in texture repeats.
        glm::vec3 a = glm::abs(v.normal);
        glm::vec2 p = a.x > a.y && a.x > a.z ? glm::vec2(v.position.z, v.position.y)
                      : a.y > a.z            ? glm::vec2(v.position.x, v.position.z)
                                             : glm::vec2(v.position.x, v.position.y);
        float tiling = v.material < opt.materialTiling.size() ? opt.materialTiling[v.material] : 4.0f;
        uvs.push_back(p / std::max(tiling, 0.01f));
      }
      lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    }
    size_t n = positions.size();
    size_t pv = addView(positions.data(), n * 12, kArrayBuffer);
    size_t nv = addView(normals.data(), n * 12, kArrayBuffer);
    size_t a = accessors.size();
    accessors.push_back({{"bufferView", pv},
                         {"componentType", kFloat},
                         {"count", n},
                         {"type", "VEC3"},
                         {"min", {lo.x, lo.y, lo.z}},
                         {"max", {hi.x, hi.y, hi.z}}});
    accessors.push_back({{"bufferView", nv}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"}});
    if (!textured) {
      size_t cv = addView(colours.data(), n * 12, kArrayBuffer);
      size_t iv = addView(m.indices.data(), m.indices.size() * 4, kElementArrayBuffer);
      accessors.push_back({{"bufferView", cv}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"}});
      accessors.push_back({{"bufferView", iv},
                           {"componentType", kUnsignedInt},
                           {"count", m.indices.size()},
                           {"type", "SCALAR"}});
      primitives.push_back({{"attributes", {{"POSITION", a}, {"NORMAL", a + 1}, {"COLOR_0", a + 2}}},
                            {"indices", a + 3},
                            {"material", 0},
                            {"mode", 4}});
      continue;
    }
    size_t uv = addView(uvs.data(), n * 8, kArrayBuffer);
    accessors.push_back({{"bufferView", uv}, {"componentType", kFloat}, {"count", n}, {"type", "VEC2"}});
    size_t cv = addView(colours.data(), n * 12, kArrayBuffer);
    accessors.push_back({{"bufferView", cv}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"}});
    // One primitive per terrain material: each triangle goes to its first vertex's material.
    for (auto& list : byMaterial) list.clear();
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      MaterialId mat = m.vertices[m.indices[t]].material;
      auto& list = byMaterial[mat < byMaterial.size() ? mat : 0];
      list.insert(list.end(), m.indices.begin() + long(t), m.indices.begin() + long(t) + 3);
    }
    for (size_t mat = 0; mat < byMaterial.size(); ++mat) {
      if (byMaterial[mat].empty()) continue;
      size_t iv = addView(byMaterial[mat].data(), byMaterial[mat].size() * 4, kElementArrayBuffer);
      accessors.push_back({{"bufferView", iv},
                           {"componentType", kUnsignedInt},
                           {"count", byMaterial[mat].size()},
                           {"type", "SCALAR"}});
      primitives.push_back(
          {{"attributes", {{"POSITION", a}, {"NORMAL", a + 1}, {"TEXCOORD_0", a + 2}, {"COLOR_0", a + 3}}},
           {"indices", accessors.size() - 1},
           {"material", mat},
           {"mode", 4}});
    }
    (void)world;
  }
  if (primitives.empty()) return Error{"the scene has no terrain surface to export"};
  json nodes = {{{"name", "terrain"}, {"mesh", 0}}}, sceneNodes = {0}, meshes = json::array(),
       materials = json::array();
  bool usedInstancing = false;
  meshes.push_back({{"name", "terrain"}, {"primitives", primitives}});
  if (textured) {
    materials = terrainMaterials;
  } else {
    materials.push_back(
        {{"name", "terrain"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.95}}}});
  }
  if (opt.instances && opt.library) {
    // Instances by type, in id order (the same scene always gives the same file).
    std::map<uint32_t, std::vector<const Instance*>> byType;
    for (const Instance& i : opt.instances->all()) byType[i.type].push_back(&i);
    progressBegin(opt.progress, "Exporting models", byType.size());
    for (auto& [type, list] : byType) {
      progressAdvance(opt.progress);
      if (progressCancelled(opt.progress)) return Error{kCancelled};
      std::sort(list.begin(), list.end(), [](auto* x, auto* y) { return x->id < y->id; });
      const Model* m = opt.library->model(type);
      const ModelType& mt = opt.library->catalog()[type];
      if (!m) {
        if (opt.skippedTypes) opt.skippedTypes->push_back(mt.name + ": " + opt.library->error(type));
        continue;
      }
      std::vector<size_t> textureIndex;
      for (const Image8& t : m->textures) {
        auto png = encodePng(t);
        if (!png) return Error{"cannot encode a texture of " + mt.name + ": " + png.error()};
        size_t view = bin.size();
        append(bin, png->data(), png->size());
        views.push_back({{"buffer", 0}, {"byteOffset", view}, {"byteLength", png->size()}});
        images.push_back({{"bufferView", views.size() - 1}, {"mimeType", "image/png"}});
        textures.push_back({{"source", images.size() - 1}, {"sampler", 0}});
        textureIndex.push_back(textures.size() - 1);
      }
      json prims = json::array();
      for (const ModelPart& part : m->parts) {
        if (part.indices.empty()) continue;
        std::vector<glm::vec3> pos, nrm;
        std::vector<glm::vec2> uv;
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const ModelVertex& v : part.vertices) {
          pos.push_back(v.position), nrm.push_back(v.normal), uv.push_back(v.uv);
          lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
        }
        size_t n = pos.size(), a = accessors.size();
        accessors.push_back({{"bufferView", addView(pos.data(), n * 12, kArrayBuffer)},
                             {"componentType", kFloat},
                             {"count", n},
                             {"type", "VEC3"},
                             {"min", {lo.x, lo.y, lo.z}},
                             {"max", {hi.x, hi.y, hi.z}}});
        accessors.push_back({{"bufferView", addView(nrm.data(), n * 12, kArrayBuffer)},
                             {"componentType", kFloat},
                             {"count", n},
                             {"type", "VEC3"}});
        accessors.push_back({{"bufferView", addView(uv.data(), n * 8, kArrayBuffer)},
                             {"componentType", kFloat},
                             {"count", n},
                             {"type", "VEC2"}});
        accessors.push_back(
            {{"bufferView", addView(part.indices.data(), part.indices.size() * 4, kElementArrayBuffer)},
             {"componentType", kUnsignedInt},
             {"count", part.indices.size()},
             {"type", "SCALAR"}});
        json mat = {{"name", mt.name + " " + part.name},
                    {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.9}}}};
        if (part.texture >= 0 && size_t(part.texture) < textureIndex.size())
          mat["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", textureIndex[size_t(part.texture)]}};
        if (part.kind == PartKind::Cutout)
          mat["alphaMode"] = "MASK", mat["alphaCutoff"] = 0.5, mat["doubleSided"] = true;
        materials.push_back(mat);
        prims.push_back({{"attributes", {{"POSITION", a}, {"NORMAL", a + 1}, {"TEXCOORD_0", a + 2}}},
                         {"indices", a + 3},
                         {"material", materials.size() - 1},
                         {"mode", 4}});
      }
      if (prims.empty()) continue;
      meshes.push_back({{"name", mt.name}, {"primitives", prims}});
      size_t meshIndex = meshes.size() - 1;
      // Placement: the ground point raised by the type's offset along the instance's up.
      auto translation = [&](const Instance* i) {
        return i->position + i->rotation * glm::vec3(0.0f, mt.groundOffset, 0.0f);
      };
      if (opt.instancing) {
        std::vector<glm::vec3> t, sc;
        std::vector<glm::vec4> r;
        for (const Instance* i : list) {
          t.push_back(translation(i));
          r.push_back({i->rotation.x, i->rotation.y, i->rotation.z, i->rotation.w});
          sc.push_back(glm::vec3(i->scale));
        }
        size_t a = accessors.size();
        accessors.push_back({{"bufferView", addView(t.data(), t.size() * 12, 0)},
                             {"componentType", kFloat},
                             {"count", t.size()},
                             {"type", "VEC3"}});
        accessors.push_back({{"bufferView", addView(r.data(), r.size() * 16, 0)},
                             {"componentType", kFloat},
                             {"count", r.size()},
                             {"type", "VEC4"}});
        accessors.push_back({{"bufferView", addView(sc.data(), sc.size() * 12, 0)},
                             {"componentType", kFloat},
                             {"count", sc.size()},
                             {"type", "VEC3"}});
        nodes.push_back(
            {{"name", mt.name + " instances"},
             {"mesh", meshIndex},
             {"extensions",
              {{"EXT_mesh_gpu_instancing",
                {{"attributes", {{"TRANSLATION", a}, {"ROTATION", a + 1}, {"SCALE", a + 2}}}}}}}});
        sceneNodes.push_back(nodes.size() - 1);
        usedInstancing = true;
      } else {
        for (const Instance* i : list) {
          glm::vec3 t = translation(i);
          nodes.push_back({{"name", mt.name + " " + std::to_string(i->id)},
                           {"mesh", meshIndex},
                           {"translation", {t.x, t.y, t.z}},
                           {"rotation", {i->rotation.x, i->rotation.y, i->rotation.z, i->rotation.w}},
                           {"scale", {i->scale, i->scale, i->scale}}});
          sceneNodes.push_back(nodes.size() - 1);
        }
      }
    }
  }
  std::filesystem::path p(path);
  std::string binName = p.stem().string() + ".bin";
  json buffer = {{"byteLength", bin.size()}};
  if (!opt.binary) buffer["uri"] = binName;
  json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "Outdoor Editor"}}},
      {"scene", 0},
      {"scenes", {{{"name", "scene"}, {"nodes", sceneNodes}}}},
      {"nodes", nodes},
      {"meshes", meshes},
      {"materials", materials},
      {"buffers", {buffer}},
      {"bufferViews", views},
      {"accessors", accessors},
  };
  if (!images.empty()) {
    doc["images"] = images;
    doc["textures"] = textures;
    doc["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}};
  }
  if (usedInstancing) doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  std::string text = doc.dump();
  if (!opt.binary) {
    Status s = writeFileAtomic((p.parent_path() / binName).string(), bin.data(), bin.size());
    if (!s) return s;
    return writeFileAtomic(path, text.data(), text.size());
  }
  while (text.size() % 4) text.push_back(' ');
  std::vector<uint8_t> glb;
  auto u32 = [&](uint32_t v) { append(glb, &v, 4); };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(uint32_t(12 + 8 + text.size() + 8 + bin.size()));
  u32(uint32_t(text.size()));
  u32(0x4E4F534A);  // "JSON"
  append(glb, text.data(), text.size());
  u32(uint32_t(bin.size()));
  u32(0x004E4942);  // "BIN\0"
  glb.insert(glb.end(), bin.begin(), bin.end());
  return writeFileAtomic(path, glb.data(), glb.size());
}

}  // namespace oe
