#include "core/io/ObjExport.h"

#include <charconv>

#include "core/util/Files.h"

namespace oe {
namespace {

void putFloat(std::string& s, float v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 7);
  s.append(buf, r.ptr);
}

void putInt(std::string& s, uint64_t v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

}  // namespace

Status exportObj(const std::string& path, const World& world, const TerrainMesh& mesh) {
  std::string s = "# Outdoor Editor terrain\n";
  uint64_t base = 1;
  for (size_t i = 0; i < mesh.meshes().size(); ++i) {
    const ChunkMesh& m = mesh.meshes()[i];
    if (m.empty()) continue;
    ChunkCoord c = world.chunkAt(i);
    s += "o chunk_" + std::to_string(c.x) + "_" + std::to_string(c.y) + "_" + std::to_string(c.z) + "\n";
    for (const MeshVertex& v : m.vertices) {
      s += "v ";
      putFloat(s, v.position.x), s += ' ', putFloat(s, v.position.y), s += ' ', putFloat(s, v.position.z);
      s += "\nvn ";
      putFloat(s, v.normal.x), s += ' ', putFloat(s, v.normal.y), s += ' ', putFloat(s, v.normal.z);
      s += '\n';
    }
    for (size_t t = 0; t < m.indices.size(); t += 3) {
      s += 'f';
      for (int k = 0; k < 3; ++k) {
        uint64_t idx = base + m.indices[t + size_t(k)];
        s += ' ';
        putInt(s, idx);
        s += "//";
        putInt(s, idx);
      }
      s += '\n';
    }
    base += m.vertices.size();
  }
  return writeFileAtomic(path, s.data(), s.size());
}

}  // namespace oe
