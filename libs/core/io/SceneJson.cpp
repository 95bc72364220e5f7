#include "core/io/SceneJson.h"

#include <zstd.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/io/CameraBookmarks.h"
#include "core/util/Base64.h"
#include "core/util/Files.h"

namespace oe {
namespace {
constexpr size_t kPayload = 2 * size_t(kChunkVoxels);
constexpr const char* kFormat = "outdoor-editor-scene-json";
}  // namespace

std::string sceneToJson(const Scene& scene) {
  using nlohmann::json;
  const World& w = *scene.world;
  const SceneSettings& meta = scene.settings;
  const Box& b = w.bounds();
  json chunks = json::array();
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, 3);
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, 1);
  std::vector<uint8_t> packed(ZSTD_compressBound(kPayload));
  for (size_t i = 0; i < w.chunkCount(); ++i) {
    ChunkCoord c = w.chunkAt(i);
    const Chunk& ch = *w.chunk(c);
    Voxel v;
    if (ch.allEqual(&v)) {
      if (v == kAirVoxel) continue;
      chunks.push_back({{"c", {c.x, c.y, c.z}}, {"uniform", {v.density, v.material}}});
      continue;
    }
    size_t n = ZSTD_compress2(cctx, packed.data(), packed.size(), ch.rawBytes(), kPayload);
    chunks.push_back({{"c", {c.x, c.y, c.z}}, {"zstd", base64Encode(packed.data(), n)}});
  }
  ZSTD_freeCCtx(cctx);
  json doc = {{"format", kFormat},
              {"version", kSceneJsonVersion},
              {"generator", meta.generator},
              {"seed", meta.seed},
              {"generatorVersion", meta.generatorVersion},
              {"chunkEdge", kChunkEdge},
              {"bounds", {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}}},
              {"chunks", chunks},
              {"sun", {{"azimuth", meta.sunAzimuthDegrees}, {"elevation", meta.sunElevationDegrees}}},
              {"cameras", json::parse(cameraBookmarksJson(meta.cameras))},
              {"instances", json::array()}};
  {
    doc["catalog"] = json::parse(scene.catalog.toJson(true));
    // Sorted by id, so the same scene always gives the same text.
    std::vector<const Instance*> sorted;
    for (const Instance& i : scene.instances.all()) sorted.push_back(&i);
    std::sort(sorted.begin(), sorted.end(), [](auto* x, auto* y) { return x->id < y->id; });
    for (const Instance* i : sorted)
      doc["instances"].push_back({{"id", i->id},
                                  {"type", scene.catalog[i->type].name},
                                  {"position", {i->position.x, i->position.y, i->position.z}},
                                  {"rotation", {i->rotation.x, i->rotation.y, i->rotation.z, i->rotation.w}},
                                  {"scale", i->scale},
                                  {"seed", i->seed}});
  }
  return doc.dump(1);
}

namespace {
Result<Scene> sceneFromJsonUnguarded(const std::string& text) {
  using nlohmann::json;
  auto fail = [](const std::string& why) { return Error{"not a valid scene JSON: " + why}; };
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return fail("the text is not JSON");
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string() ||
      doc["format"].get<std::string>() != kFormat)
    return fail("no \"format\": \"" + std::string(kFormat) + "\"");
  if (!doc.contains("version") || !doc["version"].is_number_integer()) return fail("no version");
  if (doc["version"].get<int64_t>() > kSceneJsonVersion)
    return Error{"scene JSON version " + std::to_string(doc["version"].get<int64_t>()) +
                 " is newer than this program supports (" + std::to_string(kSceneJsonVersion) +
                 "); update Outdoor Editor"};
  if (doc["version"].get<int64_t>() < 1) return fail("version must be at least 1");
  if (!doc.contains("chunkEdge") || doc["chunkEdge"] != kChunkEdge) return fail("chunkEdge must be 32");
  auto ivec = [&](const json& j, IVec3* out) {
    if (!j.is_array() || j.size() != 3) return false;
    for (int i = 0; i < 3; ++i) {
      if (!j[size_t(i)].is_number_integer()) return false;
      int64_t v = j[size_t(i)].get<int64_t>();
      if (v < -(int64_t(1) << 24) || v > (int64_t(1) << 24)) return false;
      (*out)[i] = int(v);
    }
    return true;
  };
  Box b;
  if (!doc.contains("bounds") || !doc["bounds"].is_object() || !doc["bounds"].contains("min") ||
      !doc["bounds"].contains("max") || !ivec(doc["bounds"]["min"], &b.min) ||
      !ivec(doc["bounds"]["max"], &b.max))
    return fail("bounds must be {\"min\": [x, y, z], \"max\": [x, y, z]} in whole voxels");
  if (const char* why = validateWholeWorld(b); *why) return fail(why);
  SceneSettings meta;
  if (doc.contains("generator")) {
    if (!doc["generator"].is_string()) return fail("generator must be text");
    meta.generator = doc["generator"].get<std::string>().substr(0, 255);
  }
  if (doc.contains("seed")) {
    if (!doc["seed"].is_number_unsigned() || doc["seed"].get<uint64_t>() > 0xFFFFFFFFull)
      return fail("seed must be 0..4294967295");
    meta.seed = doc["seed"].get<uint32_t>();
  }
  // Text without it was written by builds making generator version 1.
  meta.generatorVersion = 1;
  if (doc.contains("generatorVersion")) {
    const json& v = doc["generatorVersion"];
    if (!v.is_number_integer() || v.get<int64_t>() < 1 || v.get<int64_t>() > kGeneratorVersion)
      return fail("generatorVersion must be 1.." + std::to_string(kGeneratorVersion));
    meta.generatorVersion = v.get<int>();
  }
  if (!doc.contains("chunks") || !doc["chunks"].is_array()) return fail("no chunks array");
  auto world = std::make_unique<World>(b);
  std::vector<uint8_t> seen(world->chunkCount(), 0);
  ZSTD_DCtx* dctx = ZSTD_createDCtx();
  std::string err;
  size_t index = 0;
  for (const json& e : doc["chunks"]) {
    ++index;
    IVec3 c;
    if (!e.is_object() || !e.contains("c") || !ivec(e["c"], &c))
      err = "chunk " + std::to_string(index) + ": c must be [x, y, z]";
    else if (!world->containsChunk({c.x, c.y, c.z}))
      err = "chunk " + std::to_string(index) + " lies outside the bounds";
    else if (seen[world->chunkIndex({c.x, c.y, c.z})]++)
      err = "chunk " + std::to_string(index) + " is listed twice";
    if (!err.empty()) break;
    Chunk& ch = *world->chunk({c.x, c.y, c.z});
    if (e.contains("uniform")) {
      const json& u = e["uniform"];
      if (!u.is_array() || u.size() != 2 || !u[0].is_number_integer() || !u[1].is_number_integer() ||
          u[0].get<int64_t>() < kDensityAir || u[0].get<int64_t>() > kDensitySolid ||
          u[1].get<int64_t>() < 0 || u[1].get<int64_t>() > 255) {
        err = "chunk " + std::to_string(index) + ": uniform must be [density -127..127, material 0..255]";
        break;
      }
      ch.fill({int8_t(u[0].get<int64_t>()), MaterialId(u[1].get<int64_t>())});
    } else if (e.contains("zstd") && e["zstd"].is_string()) {
      auto bytes = base64Decode(e["zstd"].get_ref<const std::string&>());
      if (!bytes || bytes->empty() || ZSTD_getFrameContentSize(bytes->data(), bytes->size()) != kPayload) {
        err = "chunk " + std::to_string(index) + ": zstd must be base64 of a 65536-byte zstd frame";
        break;
      }
      size_t got = ZSTD_decompressDCtx(dctx, ch.mutableRawBytes(), kPayload, bytes->data(), bytes->size());
      if (ZSTD_isError(got) || got != kPayload) {
        err = "chunk " + std::to_string(index) + ": the payload is damaged";
        break;
      }
      ch.compact();
    } else {
      err = "chunk " + std::to_string(index) + " has neither uniform nor zstd";
      break;
    }
  }
  ZSTD_freeDCtx(dctx);
  if (!err.empty()) return fail(err);
  if (doc.contains("sun")) {
    const json& sun = doc["sun"];
    if (!sun.is_object() || !sun.contains("azimuth") || !sun.contains("elevation") ||
        !sun["azimuth"].is_number() || !sun["elevation"].is_number() ||
        !(std::fabs(sun["azimuth"].get<double>()) <= 3600.0) ||
        !(std::fabs(sun["elevation"].get<double>()) <= 90.0))
      return fail("sun must be {\"azimuth\": degrees, \"elevation\": -90..90}");
    meta.sunAzimuthDegrees = sun["azimuth"].get<float>();
    meta.sunElevationDegrees = sun["elevation"].get<float>();
  }
  if (doc.contains("cameras")) {
    auto cams = parseCameraBookmarks(doc["cameras"].dump());
    if (!cams) return fail(cams.error());
    meta.cameras = std::move(cams.value());
  }
  Box bounds = world->bounds();
  world->markAllDirty();
  Scene out{std::move(world), std::move(meta)};
  if (doc.contains("catalog")) {
    if (Status st = out.catalog.addJson(doc["catalog"].dump()); !st) return fail("catalog: " + st.error());
  }
  if (!doc.contains("instances") || !doc["instances"].is_array()) return fail("no instances array");
  if (doc["instances"].size() > kMaxSceneInstances) return fail("more than 20 million instances");
  size_t k = 0;
  glm::vec3 lo = glm::vec3(bounds.min) - 64.0f, hi = glm::vec3(bounds.max) + 64.0f;
  for (const json& e : doc["instances"]) {
    std::string where = "instance " + std::to_string(++k) + ": ";
    auto numbers = [&](const char* key, size_t n, float* outv) {
      if (!e.contains(key) || !e[key].is_array() || e[key].size() != n) return false;
      for (size_t j = 0; j < n; ++j) {
        if (!e[key][j].is_number()) return false;
        outv[j] = e[key][j].get<float>();
        if (!std::isfinite(outv[j])) return false;
      }
      return true;
    };
    if (!e.is_object() || !e.contains("id") || !e["id"].is_number_unsigned() || e["id"].get<uint64_t>() < 1 ||
        e["id"].get<uint64_t>() >= (uint64_t(1) << 31))
      return fail(where + "id must be 1..2^31-1");
    Instance inst;
    inst.id = e["id"].get<uint32_t>();
    if (out.instances.find(inst.id)) return fail(where + "the id is used twice");
    if (!e.contains("type") || !e["type"].is_string()) return fail(where + "type must be a model type name");
    auto t = out.catalog.indexOf(e["type"].get<std::string>());
    if (!t) return fail(where + "unknown model type '" + e["type"].get<std::string>().substr(0, 64) + "'");
    inst.type = *t;
    float p[3], q[4];
    if (!numbers("position", 3, p)) return fail(where + "position must be [x, y, z]");
    for (int j = 0; j < 3; ++j)
      if (p[j] < lo[j] || p[j] > hi[j]) return fail(where + "it lies outside the world");
    if (!numbers("rotation", 4, q) ||
        !(std::fabs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0f) < 1e-3f))
      return fail(where + "rotation must be a unit quaternion [x, y, z, w]");
    inst.position = {p[0], p[1], p[2]};
    inst.rotation = glm::quat(q[3], q[0], q[1], q[2]);
    if (!e.contains("scale") || !e["scale"].is_number() || !(e["scale"].get<double>() > 0.0) ||
        e["scale"].get<double>() > 1e4)
      return fail(where + "scale must be in (0, 10000]");
    inst.scale = e["scale"].get<float>();
    if (!e.contains("seed") || !e["seed"].is_number_unsigned() || e["seed"].get<uint64_t>() > 0xFFFFFFFFull)
      return fail(where + "seed must be 0..4294967295");
    inst.seed = e["seed"].get<uint32_t>();
    out.instances.add(inst);
  }
  out.instances.takeChangedTypes();
  out.instances.markAllUnsaved();
  return out;
}
}  // namespace

Result<Scene> sceneFromJson(const std::string& text) {
  // Every field is type-checked above; this catches one that a check missed, so a foreign
  // document gives an error instead of ending the program.
  try {
    return sceneFromJsonUnguarded(text);
  } catch (const nlohmann::json::exception& e) {
    return Error{std::string("not a valid scene JSON: a value has the wrong type (") + e.what() + ")"};
  }
}

Status exportSceneJson(const std::string& path, const Scene& scene) {
  std::string text = sceneToJson(scene);
  return writeFileAtomic(path, text.data(), text.size());
}

Result<Scene> importSceneJson(const std::string& path) {
  auto bytes = readFileBytes(path, uint64_t(2) << 30);
  if (!bytes) return Error{bytes.error()};
  auto r = sceneFromJson(std::string(bytes->begin(), bytes->end()));
  if (!r) return Error{path + ": " + r.error()};
  return r;
}

}  // namespace oe
