// outdoor-editor export SCENE --out scene.glb|scene.gltf [--terrain-only] [--no-instancing]
//                          [--box MINX,MINY,MINZ:MAXX,MAXY,MAXZ]
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "GltfTerrainMaterials.h"
#include "commands/Command.h"
#include "commands/Parse.h"
#include "commands/SceneLoading.h"
#include "core/io/GltfExport.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/MeshCrop.h"
#include "core/mesh/TerrainMesh.h"

namespace oe::cli {
namespace {

// A region of the world in metres (voxels), both corners given; the whole world by default.
struct Region {
  bool whole = true;
  glm::vec3 lo{-1e30f}, hi{1e30f};
  bool contains(glm::vec3 p) const {
    return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z;
  }
};

Region parseRegion(const std::string& s, const World& world) {
  size_t colon = s.find(':');
  if (colon == std::string::npos || s.find(':', colon + 1) != std::string::npos)
    throw UserError("--box expects MINX,MINY,MINZ:MAXX,MAXY,MAXZ (got '" + s + "')");
  std::vector<float> a = parseFloats(s.substr(0, colon), 3, "--box"),
                     b = parseFloats(s.substr(colon + 1), 3, "--box");
  Region r{false, {a[0], a[1], a[2]}, {b[0], b[1], b[2]}};
  for (int k = 0; k < 3; ++k)
    if (!(r.lo[k] < r.hi[k]))
      throw UserError("--box: each minimum must be below its maximum (got '" + s + "')");
  glm::vec3 wlo(world.bounds().min), whi(world.bounds().max);
  for (int k = 0; k < 3; ++k)
    if (r.hi[k] <= wlo[k] || r.lo[k] >= whi[k])
      throw UserError("--box lies outside the world (got '" + s + "')");
  return r;
}

// Meshes only the chunks that meet the region (and their neighbours' aprons) and cuts the meshes to it.
void meshRegion(World& world, TerrainMesh& mesh, const Region& r) {
  if (r.whole) {
    mesh.update(world, MarchingCubes());
    return;
  }
  for (ChunkCoord c : world.dirtyChunks()) {
    glm::vec3 lo(c.origin()), hi = lo + float(kChunkEdge);
    if (hi.x < r.lo.x - 1 || hi.y < r.lo.y - 1 || hi.z < r.lo.z - 1 || lo.x > r.hi.x + 1 ||
        lo.y > r.hi.y + 1 || lo.z > r.hi.z + 1)
      world.clearDirty(c);
  }
  std::vector<ChunkCoord> meshed = mesh.update(world, MarchingCubes());
  for (ChunkCoord c : meshed) cropMesh(mesh.mesh(world, c), r.lo, r.hi);
}

}  // namespace

Runner addExportCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("export", "Export the scene as glTF 2.0 (.glb, or .gltf with a .bin beside it)");
  struct Opts {
    std::string scene, out;
    std::string box;
    bool terrainOnly = false, noInstancing = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("SCENE", o->scene, "Scene file")->required();
  cmd->add_option("--out", o->out, "scene.glb or scene.gltf")->required();
  cmd->add_flag("--terrain-only", o->terrainOnly, "Only the terrain, not the placed models");
  cmd->add_flag(
      "--no-instancing", o->noInstancing,
      "A node per model instead of EXT_mesh_gpu_instancing (for Godot 4 and Blender 3, which do not "
      "read the extension)");
  cmd->add_option(
      "--box", o->box,
      "Export only this region, MINX,MINY,MINZ:MAXX,MAXY,MAXZ in metres (world coordinates kept)");
  return [o]() {
    auto ends = [&](const char* ext) {
      size_t n = std::strlen(ext);
      return o->out.size() >= n && o->out.compare(o->out.size() - n, n, ext) == 0;
    };
    if (!ends(".glb") && !ends(".gltf")) throw UserError("--out must end in .glb or .gltf");
    Scene sc = loadSceneOrThrow(o->scene);
    Region region = o->box.empty() ? Region{} : parseRegion(o->box, *sc.world);
    TerrainMesh mesh(*sc.world);
    meshRegion(*sc.world, mesh, region);
    InstanceSet inside;
    for (const Instance& i : sc.instances.all())
      if (region.contains(i.position)) inside.add(i);
    GltfOptions opt;
    opt.binary = ends(".glb");
    addTerrainMaterials(opt);
    ModelLibrary library(sc.catalog, {std::filesystem::path(o->scene).parent_path()});
    std::vector<std::string> skipped;
    if (!o->terrainOnly) {
      opt.instances = &inside;
      opt.library = &library;
      opt.instancing = !o->noInstancing;
      opt.skippedTypes = &skipped;
    }
    Status s = exportGltf(o->out, *sc.world, mesh, opt);
    if (!s) throw UserError(s.error());
    for (const std::string& k : skipped)
      std::fprintf(stderr, "outdoor-editor: warning: not exported: %s\n", k.c_str());
    std::printf("wrote %s: %zu terrain triangles, %zu models%s\n", o->out.c_str(), mesh.triangleCount(),
                o->terrainOnly ? size_t(0) : inside.size(),
                o->terrainOnly || o->noInstancing ? "" : " (EXT_mesh_gpu_instancing)");
    return 0;
  };
}

}  // namespace oe::cli
