#include "core/io/GltfExport.h"

#include <cstring>
#include <filesystem>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "core/util/Files.h"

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
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    return views.size() - 1;
  };
  std::vector<glm::vec3> positions, normals, colours;
  for (size_t i = 0; i < mesh.meshes().size(); ++i) {
    const ChunkMesh& m = mesh.meshes()[i];
    if (m.empty()) continue;
    positions.clear(), normals.clear(), colours.clear();
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const MeshVertex& v : m.vertices) {
      positions.push_back(v.position);
      normals.push_back(v.normal);
      colours.push_back(v.material < opt.materialColours.size() ? opt.materialColours[v.material]
                                                                : glm::vec3(0.5f));
      lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    }
    size_t n = positions.size();
    size_t pv = addView(positions.data(), n * 12, kArrayBuffer);
    size_t nv = addView(normals.data(), n * 12, kArrayBuffer);
    size_t cv = addView(colours.data(), n * 12, kArrayBuffer);
    size_t iv = addView(m.indices.data(), m.indices.size() * 4, kElementArrayBuffer);
    size_t a = accessors.size();
    accessors.push_back({{"bufferView", pv},
                         {"componentType", kFloat},
                         {"count", n},
                         {"type", "VEC3"},
                         {"min", {lo.x, lo.y, lo.z}},
                         {"max", {hi.x, hi.y, hi.z}}});
    accessors.push_back({{"bufferView", nv}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"}});
    accessors.push_back({{"bufferView", cv}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"}});
    accessors.push_back({{"bufferView", iv},
                         {"componentType", kUnsignedInt},
                         {"count", m.indices.size()},
                         {"type", "SCALAR"}});
    primitives.push_back({{"attributes", {{"POSITION", a}, {"NORMAL", a + 1}, {"COLOR_0", a + 2}}},
                          {"indices", a + 3},
                          {"material", 0},
                          {"mode", 4}});
    (void)world;
  }
  if (primitives.empty()) return Error{"the scene has no terrain surface to export"};
  std::filesystem::path p(path);
  std::string binName = p.stem().string() + ".bin";
  json buffer = {{"byteLength", bin.size()}};
  if (!opt.binary) buffer["uri"] = binName;
  json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "Outdoor Editor"}}},
      {"scene", 0},
      {"scenes", {{{"name", "scene"}, {"nodes", {0}}}}},
      {"nodes", {{{"name", "terrain"}, {"mesh", 0}}}},
      {"meshes", {{{"name", "terrain"}, {"primitives", primitives}}}},
      {"materials",
       {{{"name", "terrain"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.95}}}}}},
      {"buffers", {buffer}},
      {"bufferViews", views},
      {"accessors", accessors},
  };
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
