// outdoor-editor export SCENE --out scene.glb|scene.gltf [--terrain-only] [--no-instancing]
//                          [--box MINX,MINY,MINZ:MAXX,MAXY,MAXZ] [--level K]
// A streamed world (too large to generate whole) exports a region only at full detail: --box is
// then required. At a coarser level (--level K: a sample every 2^K m) the region may be as much
// larger as it has fewer samples: all of an 8 km world at level 3.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>
#include <glm/common.hpp>

#include "GltfTerrainMaterials.h"
#include "commands/Command.h"
#include "commands/Parse.h"
#include "commands/SceneLoading.h"
#include "core/io/GltfExport.h"
#include "core/io/SceneGenerator.h"
#include "core/mesh/LevelRegion.h"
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

// A world too large to generate whole (streamed): its stored chunks, and the region's others made
// by its generator (with a chunk around for the meshes' aprons). Only a region of it exports, and
// at most as many voxels as a whole world may have.
Scene loadRegionOfStreamed(const std::string& path, const std::string& box) {
  bool streamed = false;
  auto loaded = loadSceneAsEdited(path, nullptr, &streamed);
  if (!loaded) throw UserError(loaded.error());
  Scene sc = std::move(loaded.value());
  if (!streamed) return sc;
  if (box.empty())
    throw UserError(
        "this world has more than 2^30 voxels, too many to export whole: export a region of it with "
        "--box MINX,MINY,MINZ:MAXX,MAXY,MAXZ");
  Region r = parseRegion(box, *sc.world);
  World& w = *sc.world;
  // Clamped to the world before turning into integers (a box may reach far past it), with a chunk
  // around for the meshes' aprons: what is made, and what the limit counts.
  glm::vec3 wlo(w.bounds().min), whi(w.bounds().max);
  IVec3 lo(glm::floor(glm::clamp(r.lo, wlo, whi))), hi(glm::ceil(glm::clamp(r.hi, wlo, whi)));
  Box region = Box{lo - IVec3(kChunkEdge), hi + IVec3(kChunkEdge + 1)}.intersect(w.bounds());
  if (double(region.volume()) > double(kMaxWholeWorldVoxels))
    throw UserError("--box holds more than " + std::to_string(kMaxWholeWorldVoxels) +
                    " voxels of a streamed world (with a chunk around it): export a smaller region");
  std::string err;
  auto gen = sceneGenerator(sc.settings, w.bounds(), &err);
  if (!gen) throw UserError("a streamed world is made by its generator, and it has none: " + err);
  ChunkCoord c0 = chunkOf(region.min), c1 = chunkOf(region.max - IVec3(1));
  std::vector<ChunkCoord> make;
  for (int z = c0.z; z <= c1.z; ++z)
    for (int y = c0.y; y <= c1.y; ++y)
      for (int x = c0.x; x <= c1.x; ++x)
        if (!w.isEdited({x, y, z})) make.push_back({x, y, z});
  tbb::parallel_for(size_t(0), make.size(),
                    [&](size_t i) { generateWorldChunk(w.bounds(), *gen, make[i], *w.chunk(make[i])); });
  // Only the region's chunks are meshed (meshRegion keeps those dirty that meet it).
  w.clearAllDirty();
  w.markDirty(region);
  return sc;
}

// The terrain of a region (the whole world without --box) at level k: the generator's ground and
// the scene's edited chunks, a sample every 2^k voxels, at most as many samples as a whole world
// may have voxels.
LevelRegion terrainAtLevel(const Scene& sc, const Region& r, int level) {
  std::unique_ptr<Generator> gen = generatorForLevels(sc);
  LevelSource source(gen.get(), sc.world->bounds(), sc.world.get());
  const Box& wb = sc.world->bounds();
  glm::vec3 wlo(wb.min), whi(wb.max);
  Box box{IVec3(glm::floor(glm::clamp(r.lo, wlo, whi))), IVec3(glm::ceil(glm::clamp(r.hi, wlo, whi)))};
  if (double(levelRegionSamples(source, level, box).volume()) > double(kMaxWholeWorldVoxels))
    throw UserError("the region holds more than " + std::to_string(kMaxWholeWorldVoxels) +
                    " samples at level " + std::to_string(level) +
                    ": export a smaller --box, or at a coarser --level");
  return meshLevelRegion(source, level, box);
}

}  // namespace

Runner addExportCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("export", "Export the scene as glTF 2.0 (.glb, or .gltf with a .bin beside it)");
  struct Opts {
    std::string scene, out;
    std::string box;
    bool terrainOnly = false, noInstancing = false;
    int level = 0;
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
  cmd->add_option("--level", o->level,
                  "The terrain at this level of detail: a sample every 2^LEVEL m (0: full detail), so "
                  "that a larger region fits")
      ->check(CLI::Range(0, 6));
  return [o]() {
    auto ends = [&](const char* ext) {
      size_t n = std::strlen(ext);
      return o->out.size() >= n && o->out.compare(o->out.size() - n, n, ext) == 0;
    };
    if (!ends(".glb") && !ends(".gltf")) throw UserError("--out must end in .glb or .gltf");
    bool coarse = o->level > 0;
    Scene sc =
        coarse ? loadSceneOrThrow(o->scene, WorldLoad::EditedOnly) : loadRegionOfStreamed(o->scene, o->box);
    Region region = o->box.empty() ? Region{} : parseRegion(o->box, *sc.world);
    LevelRegion terrain;
    if (coarse) {
      terrain = terrainAtLevel(sc, region, o->level);
    } else {
      terrain.mesh = std::make_unique<TerrainMesh>(*sc.world);
      meshRegion(*sc.world, *terrain.mesh, region);
    }
    const TerrainMesh& mesh = *terrain.mesh;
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
    Status s = exportGltf(o->out, coarse ? *terrain.samples : *sc.world, mesh, opt);
    if (!s) throw UserError(s.error());
    for (const std::string& k : skipped)
      std::fprintf(stderr, "outdoor-editor: warning: not exported: %s\n", k.c_str());
    std::string level = coarse ? " (level " + std::to_string(o->level) + ": a sample every " +
                                     std::to_string(1 << o->level) + " m)"
                               : "";
    std::printf("wrote %s: %zu terrain triangles%s, %zu models%s\n", o->out.c_str(), mesh.triangleCount(),
                level.c_str(), o->terrainOnly ? size_t(0) : inside.size(),
                o->terrainOnly || o->noInstancing ? "" : " (EXT_mesh_gpu_instancing)");
    return 0;
  };
}

}  // namespace oe::cli
