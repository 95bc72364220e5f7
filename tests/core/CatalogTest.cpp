// The model catalog: built-in kit, JSON round trip, validation, users' model files and paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include <glm/geometric.hpp>

#include <unistd.h>

#include "core/image/Png.h"
#include "core/scene/Catalog.h"
#include "core/scene/ModelLibrary.h"
#include "core/scene/ModelLod.h"
#include "core/scene/ScenePaths.h"
#include "core/scene/sources/ModelImport.h"
#include "core/util/Base64.h"

namespace oe {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const char* name) {
  fs::path d =
      fs::temp_directory_path() / ("oe_catalog_" + std::string(name) + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeText(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

TEST(Catalog, BuiltInKitHasEveryModelAndLoadsThem) {
  Catalog c = Catalog::builtIn();
  for (const char* name : {"broadleaf", "conifer", "birch", "bush", "grass", "flowers", "rock_boulder",
                           "rock_slab", "rock_spire", "fallen_log", "stag", "broadleaf_with_undergrowth"})
    EXPECT_TRUE(c.find(name)) << name;
  EXPECT_EQ(c.find("stag")->facing, Facing::AwayFromViewer);
  EXPECT_GT(c.find("broadleaf")->leafCutoff, 0.0f);
  ModelLibrary lib(c, {});
  for (uint32_t i = 0; i < c.size(); ++i) {
    const Model* m = lib.model(i);
    ASSERT_TRUE(m) << c[i].name << ": " << lib.error(i);
    EXPECT_GT(m->triangleCount(), 0u) << c[i].name;
  }
  // The composite holds its parts' triangles and leaf cards.
  const Model* tree = lib.model(*c.indexOf("broadleaf"));
  const Model* combo = lib.model(*c.indexOf("broadleaf_with_undergrowth"));
  EXPECT_GT(combo->triangleCount(), tree->triangleCount());
  EXPECT_GE(combo->leafCards, tree->leafCards);
  EXPECT_GT(combo->boundsMax.x - combo->boundsMin.x, 0.0f);
}

TEST(Catalog, JsonRoundTripAndUserTypes) {
  Catalog c = Catalog::builtIn();
  auto back = parseCatalogJson(c.toJson());
  ASSERT_TRUE(back) << back.error();
  ASSERT_EQ(back.value().size(), c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    const ModelType &a = c[i], &b = back.value()[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.source.generator, b.source.generator);
    EXPECT_EQ(a.source.parts.size(), b.source.parts.size());
    EXPECT_EQ(a.leafCutoff, b.leafCutoff);
    EXPECT_EQ(a.scaleMax, b.scaleMax);
    EXPECT_EQ(a.facing, b.facing);
    EXPECT_EQ(a.alignToNormal, b.alignToNormal);
    EXPECT_EQ(a.footprintRadius, b.footprintRadius);
  }
  const char* user = R"({"version": 1, "types": [
      {"name": "big oak", "source": {"procedural": "broadleaf", "seed": 9}, "scale": 1.6, "leafCutoff": 0.5},
      {"name": "my tower", "category": "user", "source": {"file": "models/tower.glb"}}]})";
  ASSERT_TRUE(c.addJson(user));
  EXPECT_EQ(c.find("big oak")->baseScale, 1.6f);
  auto onlyUser = parseCatalogJson(c.toJson(true));
  ASSERT_TRUE(onlyUser);
  EXPECT_EQ(onlyUser.value().size(), 2u);
  // Adding the same names again is refused as a whole.
  size_t n = c.size();
  EXPECT_FALSE(c.addJson(user));
  EXPECT_EQ(c.size(), n);
}

TEST(Catalog, BadDocumentsAreRefusedWithAMessageAndChangeNothing) {
  Catalog c = Catalog::builtIn();
  size_t n = c.size();
  const char* bad[] = {
      "not json",
      "[]",
      R"({"types": [{"name": "x"}]})",
      R"({"types": [{"name": "x", "source": {"procedural": "palm"}}]})",
      R"({"types": [{"name": "x", "source": {"procedural": "bush"}, "leafCutoff": 1.5}]})",
      R"({"types": [{"name": "x", "source": {"procedural": "bush"}, "scale": -1}]})",
      R"({"types": [{"name": "x", "source": {"procedural": "bush"}, "scaleRange": [2, 1]}]})",
      R"({"types": [{"name": "x", "source": {"procedural": "bush"}, "wobble": 3}]})",
      R"({"types": [{"name": "x", "source": {"file": "../../etc/passwd"}}]})",
      R"({"types": [{"name": "x", "source": {"file": "/etc/passwd"}}]})",
      R"({"types": [{"name": "BAD/NAME", "source": {"procedural": "bush"}}]})",
      R"({"types": [{"name": "x", "source": {"procedural": "bush"}}, {"name": "x", "source": {"procedural": "bush"}}]})",
      R"({"types": [{"name": "ok", "source": {"procedural": "bush"}}, {"name": "y", "source": {"composite": []}}]})",
      R"({"version": 7, "types": []})",
      R"({"types": [{"name": "x", "source": {"procedural": "bush", "file": "a.obj"}}]})",
      R"({"types": [{"name": "x", "source": {"procedural": "bush"}, "tiltDegrees": 1e400}]})",
  };
  for (const char* doc : bad) {
    Status s = c.addJson(doc);
    EXPECT_FALSE(s) << doc;
    EXPECT_FALSE(s.error().empty());
    EXPECT_EQ(c.size(), n) << doc;
  }
  ModelType nan;
  nan.name = "nan";
  nan.baseScale = NAN;
  EXPECT_FALSE(c.add(nan));
}

TEST(ScenePaths, RelativePathsMustStayInsideTheScenesFolder) {
  for (const char* ok : {"a.glb", "models/tree.gltf", "models/../b.obj", "./x/y.fbx"})
    EXPECT_TRUE(checkRelativeModelPath(ok)) << ok;
  for (const char* bad : {"", "/etc/passwd", "../a.glb", "models/../../a.glb", "a/b/../../../c"})
    EXPECT_FALSE(checkRelativeModelPath(bad)) << bad;
  fs::path d = tempDir("paths");
  fs::create_directories(d / "scene");
  writeText(d / "outside.obj", "v 0 0 0\n");
  std::error_code ec;
  fs::create_symlink(d / "outside.obj", d / "scene" / "link.obj", ec);
  ASSERT_FALSE(ec);
  EXPECT_FALSE(resolveModelPath(d / "scene", "link.obj"));
  writeText(d / "scene" / "inside.obj", "v 0 0 0\n");
  auto in = resolveModelPath(d / "scene", "inside.obj");
  ASSERT_TRUE(in) << in.error();
  EXPECT_TRUE(fs::exists(in.value()));
  fs::remove_all(d);
}

// A textured quad pyramid as OBJ + MTL + PNG.
void writeObj(const fs::path& dir) {
  Image8 tex{8, 8, 4, std::vector<uint8_t>(8 * 8 * 4, 200)};
  for (size_t i = 0; i < 64; ++i)
    tex.pixels[i * 4 + 0] = 20, tex.pixels[i * 4 + 3] = 255;  // cyan-ish, opaque
  ASSERT_TRUE(writePng((dir / "pyr.png").string(), tex));
  writeText(dir / "pyr.mtl", "newmtl stone\nKd 1 1 1\nmap_Kd pyr.png\n");
  writeText(dir / "pyr.obj",
            "mtllib pyr.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 0 2 0\n"
            "vt 0 0\nvt 1 0\nvt 0.5 1\nusemtl stone\n"
            "f 1/1 2/2 5/3\nf 2/1 3/2 5/3\nf 3/1 4/2 5/3\nf 4/1 1/2 5/3\nf 1/1 4/2 3/3 2/2\n");
}

// A glTF 2.0 triangle with an embedded buffer and an embedded PNG texture with transparency.
void writeGltf(const fs::path& path) {
  float pos[9] = {0, 0, 0, 1, 0, 0, 0, 3, 0};
  float nrm[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  float uv[6] = {0, 1, 1, 1, 0, 0};
  uint16_t idx[3] = {0, 1, 2};
  std::vector<uint8_t> bin(sizeof pos + sizeof nrm + sizeof uv + sizeof idx + 2);
  std::memcpy(bin.data(), pos, sizeof pos);
  std::memcpy(bin.data() + 36, nrm, sizeof nrm);
  std::memcpy(bin.data() + 72, uv, sizeof uv);
  std::memcpy(bin.data() + 96, idx, sizeof idx);
  Image8 tex{4, 4, 4, std::vector<uint8_t>(4 * 4 * 4, 0)};
  for (int i = 0; i < 16; ++i)
    tex.pixels[size_t(i) * 4 + 1] = 180, tex.pixels[size_t(i) * 4 + 3] = i < 8 ? 255 : 0;
  fs::path png = path.parent_path() / "leaf_tmp.png";
  ASSERT_TRUE(writePng(png.string(), tex));
  std::ifstream in(png, std::ios::binary);
  std::vector<uint8_t> pngBytes((std::istreambuf_iterator<char>(in)), {});
  fs::remove(png);
  std::string json = R"({"asset": {"version": "2.0"},
    "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "translation": [0, 1, 0]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}, "alphaMode": "MASK"}],
    "textures": [{"source": 0}],
    "images": [{"uri": "data:image/png;base64,)" +
                     base64Encode(pngBytes.data(), pngBytes.size()) + R"("}],
    "buffers": [{"byteLength": 104, "uri": "data:application/octet-stream;base64,)" +
                     base64Encode(bin.data(), bin.size()) + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 72, "byteLength": 24}, {"buffer": 0, "byteOffset": 96, "byteLength": 6}],
    "accessors": [
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 3, 0]},
      {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"},
      {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"}]})";
  writeText(path, json);
}

TEST(ModelImport, ObjWithMaterialAndTexture) {
  fs::path d = tempDir("obj");
  writeObj(d);
  auto m = importModel(d / "pyr.obj");
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m.value().triangleCount(), 6u);  // 4 sides + the quad base split in two
  EXPECT_NEAR(m.value().boundsMax.y, 2.0f, 1e-5f);
  EXPECT_NEAR(m.value().boundsMin.x, -1.0f, 1e-5f);
  ASSERT_EQ(m.value().textures.size(), 1u);
  const Image8& t = m.value().textures[0];
  EXPECT_EQ(t.width, kModelTextureSize);
  EXPECT_EQ(t.channels, 4);
  EXPECT_LT(t.pixels[0], 40);   // the red of the PNG
  EXPECT_GT(t.pixels[1], 180);  // its green
  EXPECT_EQ(m.value().parts[0].kind, PartKind::Opaque);
  fs::remove_all(d);
}

TEST(ModelImport, GltfWithEmbeddedTextureAndNodeTransform) {
  fs::path d = tempDir("gltf");
  writeGltf(d / "leaf.gltf");
  auto m = importModel(d / "leaf.gltf");
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m.value().triangleCount(), 1u);
  EXPECT_NEAR(m.value().boundsMin.y, 1.0f, 1e-5f);  // the node's translation is baked in
  EXPECT_NEAR(m.value().boundsMax.y, 4.0f, 1e-5f);
  EXPECT_EQ(m.value().parts[0].kind, PartKind::Cutout);  // its texture has transparent texels
  fs::remove_all(d);
}

TEST(ModelImport, BadFilesGiveAnErrorAndLeaveTheCatalogUnchanged) {
  fs::path d = tempDir("bad");
  writeText(d / "garbage.glb", std::string("glTF\x02\0\0\0garbage garbage", 23));
  writeText(d / "garbage.obj", "this is not an obj file {{{\n\x01\x02");
  writeText(d / "notes.txt", "hello");
  writeText(
      d / "broken.gltf",
      R"({"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 9}}]}]})");
  writeObj(d);
  fs::remove(d / "pyr.png");  // its texture is missing
  Catalog c = Catalog::builtIn();
  size_t n = c.size();
  for (const char* f :
       {"missing.obj", "garbage.glb", "garbage.obj", "notes.txt", "broken.gltf", "pyr.obj", "../x.obj"}) {
    auto r = addUserModel(c, {d}, f, "mine");
    EXPECT_FALSE(r) << f;
    if (!r) {
      EXPECT_FALSE(r.error().empty());
    }
    EXPECT_EQ(c.size(), n) << f;
  }
  writeObj(d);
  auto ok = addUserModel(c, {d}, "pyr.obj", "pyramid");
  ASSERT_TRUE(ok) << ok.error();
  EXPECT_EQ(c[ok.value()].source.path, "pyr.obj");
  ModelLibrary lib(c, {d});
  EXPECT_TRUE(lib.model(ok.value()));
  fs::remove_all(d);
}

}  // namespace
}  // namespace oe

namespace oe {
namespace {

TEST(ModelLod, SimplifiedTreesKeepTheirShapeWithFewerTriangles) {
  Catalog c = Catalog::builtIn();
  ModelLibrary lib(c, {});
  for (const char* name : {"broadleaf", "conifer", "birch"}) {
    const Model& m = *lib.model(*c.indexOf(name));
    Model s = simplifiedModel(m);
    EXPECT_LT(s.triangleCount(), m.triangleCount() * 7 / 10) << name;
    auto cards = [](const Model& x) {
      std::set<uint32_t> ids;
      double area = 0;
      for (const ModelPart& p : x.parts)
        for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
          const ModelVertex &a = p.vertices[p.indices[t]], &b = p.vertices[p.indices[t + 1]],
                            &d = p.vertices[p.indices[t + 2]];
          if (!a.card) continue;
          ids.insert(a.card);
          area += 0.5 * glm::length(glm::cross(b.position - a.position, d.position - a.position));
        }
      return std::pair<size_t, double>(ids.size(), area);
    };
    auto [n0, a0] = cards(m);
    auto [n1, a1] = cards(s);
    EXPECT_NEAR(double(n1) / double(n0), 0.5, 0.1) << name;
    EXPECT_NEAR(a1 / a0, 1.0, 0.2) << name;  // the grown cards cover about the same area
    EXPECT_NEAR(s.boundsMax.y, m.boundsMax.y, 0.25f * m.boundsMax.y) << name;
  }
}

}  // namespace
}  // namespace oe
