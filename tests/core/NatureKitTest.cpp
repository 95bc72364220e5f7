#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <tuple>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitTextures.h"
#include "core/scene/kit/MeshBuilder.h"
#include "core/scene/kit/NatureKit.h"

namespace oe {
namespace {

const std::vector<std::string> kTrees = {"broadleaf", "conifer", "birch"};
const std::vector<std::string> kWithCards = {"broadleaf", "conifer", "birch", "bush"};

Model build(const std::string& name, uint32_t seed = 1) {
  std::optional<Model> m = buildNatureModel(name, seed);
  EXPECT_TRUE(m.has_value()) << name;
  return m ? std::move(*m) : Model{};
}

// Cached builds for the read-only checks, so the test stays fast.
const Model& cached(const std::string& name, uint32_t seed) {
  static std::map<std::pair<std::string, uint32_t>, Model> cache;
  auto key = std::make_pair(name, seed);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, build(name, seed)).first;
  return it->second;
}

bool sameBytes(const Model& a, const Model& b) {
  if (a.parts.size() != b.parts.size()) return false;
  for (size_t i = 0; i < a.parts.size(); ++i) {
    const ModelPart &p = a.parts[i], &q = b.parts[i];
    if (p.vertices.size() != q.vertices.size() || p.indices != q.indices) return false;
    if (std::memcmp(p.vertices.data(), q.vertices.data(), p.vertices.size() * sizeof(ModelVertex)) != 0)
      return false;
  }
  return true;
}

using PosKey = std::tuple<uint32_t, uint32_t, uint32_t>;
PosKey keyOf(glm::vec3 p) {
  uint32_t k[3];
  std::memcpy(k, &p, 12);
  return {k[0], k[1], k[2]};
}

// Welds all Opaque parts by exact position; true when every edge has exactly two triangles, used
// once in each direction (closed and consistently oriented). Also returns the signed volume.
bool closedAndOriented(const Model& m, double* volume, std::string* why) {
  std::map<PosKey, uint32_t> ids;
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  *volume = 0.0;
  for (const ModelPart& p : m.parts) {
    if (p.kind != PartKind::Opaque) continue;
    std::vector<uint32_t> id(p.vertices.size());
    for (size_t i = 0; i < p.vertices.size(); ++i)
      id[i] = ids.emplace(keyOf(p.vertices[i].position), uint32_t(ids.size())).first->second;
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      uint32_t a = id[p.indices[t]], b = id[p.indices[t + 1]], c = id[p.indices[t + 2]];
      directed[{a, b}]++, directed[{b, c}]++, directed[{c, a}]++;
      glm::dvec3 pa = p.vertices[p.indices[t]].position, pb = p.vertices[p.indices[t + 1]].position,
                 pc = p.vertices[p.indices[t + 2]].position;
      *volume += glm::dot(pa, glm::cross(pb, pc)) / 6.0;
    }
  }
  for (const auto& [e, n] : directed) {
    auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) {
      *why = "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " used " +
             std::to_string(n) + " times, reverse " +
             std::to_string(back == directed.end() ? 0 : back->second);
      return false;
    }
  }
  return true;
}

TEST(NatureKit, CatalogAndUnknownName) {
  const std::vector<std::string> expected = {"broadleaf",  "conifer",    "birch",        "bush",
                                             "grass",      "flowers",    "rock_boulder", "rock_slab",
                                             "rock_spire", "fallen_log", "stag"};
  EXPECT_EQ(natureKitGenerators(), expected);
  EXPECT_FALSE(buildNatureModel("baobab", 1).has_value());
}

TEST(NatureKit, EveryModelIsWellFormed) {
  for (const std::string& name : natureKitGenerators()) {
    const Model& m = cached(name, 1);
    EXPECT_EQ(m.name, name);
    ASSERT_FALSE(m.parts.empty()) << name;
    EXPECT_GT(m.triangleCount(), 0u) << name;
    uint32_t maxCard = 0;
    for (const ModelPart& p : m.parts) {
      EXPECT_FALSE(p.name.empty()) << name;
      EXPECT_GE(p.texture, 0) << name;
      EXPECT_LT(p.texture, int(m.textures.size())) << name;
      ASSERT_EQ(p.indices.size() % 3, 0u) << name;
      for (uint32_t i : p.indices) ASSERT_LT(i, p.vertices.size()) << name << " " << p.name;
      for (const ModelVertex& v : p.vertices) {
        ASSERT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) && std::isfinite(v.position.z))
            << name << " " << p.name;
        ASSERT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y)) << name << " " << p.name;
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f) << name << " " << p.name;
        maxCard = std::max(maxCard, v.card);
      }
      for (size_t t = 0; t < p.indices.size(); t += 3) {
        glm::vec3 a = p.vertices[p.indices[t]].position, b = p.vertices[p.indices[t + 1]].position,
                  c = p.vertices[p.indices[t + 2]].position;
        ASSERT_GT(glm::length(glm::cross(b - a, c - a)), 1e-9f)
            << name << " " << p.name << " degenerate triangle " << t / 3;
      }
    }
    EXPECT_EQ(m.leafCards, maxCard) << name;
    for (int k = 0; k < 3; ++k) EXPECT_LE(m.boundsMin[k], m.boundsMax[k]) << name;
  }
}

TEST(NatureKit, SameSeedSameBytesOtherSeedOtherTree) {
  for (const std::string& name : natureKitGenerators()) {
    Model a = build(name, 7), b = build(name, 7);
    EXPECT_TRUE(sameBytes(a, b)) << name;
  }
  for (const std::string& name : kWithCards)
    EXPECT_FALSE(sameBytes(cached(name, 1), cached(name, 2))) << name;
  for (const char* name : {"rock_boulder", "stag", "fallen_log"})
    EXPECT_FALSE(sameBytes(cached(name, 1), cached(name, 2))) << name;
}

TEST(NatureKit, SizesMatchTheirKind) {
  struct Range {
    const char* name;
    float minH, maxH;  // height (bounds y extent)
    float minW, maxW;  // largest horizontal extent
  };
  const Range ranges[] = {
      {"broadleaf", 8.0f, 12.0f, 5.0f, 12.0f},  {"conifer", 10.0f, 14.0f, 2.5f, 7.0f},
      {"birch", 9.0f, 12.0f, 2.5f, 8.0f},       {"bush", 1.0f, 1.8f, 0.9f, 3.0f},
      {"grass", 0.5f, 0.8f, 0.4f, 1.0f},        {"flowers", 0.4f, 0.6f, 0.3f, 0.7f},
      {"rock_boulder", 0.5f, 3.0f, 0.8f, 3.0f}, {"rock_slab", 0.25f, 1.2f, 1.4f, 3.0f},
      {"rock_spire", 1.6f, 3.0f, 0.6f, 2.0f},   {"fallen_log", 0.4f, 0.9f, 4.0f, 6.0f},
      {"stag", 2.4f, 2.7f, 1.9f, 2.5f},
  };
  for (const Range& r : ranges)
    for (uint32_t seed = 1; seed <= 12; ++seed) {
      const Model& m = cached(r.name, seed);
      glm::vec3 ext = m.boundsMax - m.boundsMin;
      float w = std::max(ext.x, ext.z);
      EXPECT_GE(ext.y, r.minH) << r.name << " seed " << seed;
      EXPECT_LE(ext.y, r.maxH) << r.name << " seed " << seed;
      EXPECT_GE(w, r.minW) << r.name << " seed " << seed;
      EXPECT_LE(w, r.maxW) << r.name << " seed " << seed;
      // Standing on the origin: the base at (or a little below, for rocks) y = 0, centred in x/z.
      EXPECT_LE(m.boundsMin.y, 0.001f) << r.name;
      EXPECT_GE(m.boundsMin.y, -0.3f) << r.name;
      EXPECT_LT(std::fabs(0.5f * (m.boundsMin.x + m.boundsMax.x)), 0.3f * w + 0.05f) << r.name;
    }
  // The log lies along x and rests on the ground.
  const Model& log = cached("fallen_log", 1);
  EXPECT_GT(log.boundsMax.x - log.boundsMin.x, 3.0f * (log.boundsMax.z - log.boundsMin.z));
  EXPECT_FLOAT_EQ(log.boundsMin.y, 0.0f);
}

TEST(NatureKit, TriangleBudgets) {
  const std::map<std::string, size_t> budget = {
      {"broadleaf", 6000},  {"conifer", 6000},    {"birch", 6000},        {"bush", 2000},
      {"grass", 12},        {"flowers", 12},      {"rock_boulder", 1500}, {"rock_slab", 1500},
      {"rock_spire", 1500}, {"fallen_log", 1500}, {"stag", 3000}};
  for (const std::string& name : natureKitGenerators())
    for (uint32_t seed = 1; seed <= 12; ++seed)
      EXPECT_LE(cached(name, seed).triangleCount(), budget.at(name)) << name << " seed " << seed;
}

TEST(NatureKit, LeafCardsAreConsecutiveAndWhole) {
  const std::map<std::string, uint32_t> minCards = {
      {"broadleaf", 250}, {"conifer", 600}, {"birch", 300}, {"bush", 80}};
  for (const std::string& name : kWithCards)
    for (uint32_t seed = 1; seed <= 2; ++seed) {
      const Model& m = cached(name, seed);
      EXPECT_GE(m.leafCards, minCards.at(name)) << name;
      std::vector<int> perCard(m.leafCards + 1, 0);
      bool hasOpaque = false, hasCutout = false;
      for (const ModelPart& p : m.parts) {
        if (p.kind == PartKind::Opaque) {
          hasOpaque = true;
          for (const ModelVertex& v : p.vertices)
            ASSERT_EQ(v.card, 0u) << name << ": trunk vertices are never dropped";
        } else {
          hasCutout = true;
          for (const ModelVertex& v : p.vertices) {
            ASSERT_GE(v.card, 1u) << name;
            ASSERT_LE(v.card, m.leafCards) << name;
            perCard[v.card]++;
          }
        }
      }
      EXPECT_TRUE(hasOpaque && hasCutout) << name;
      for (uint32_t k = 1; k <= m.leafCards; ++k) EXPECT_GE(perCard[k], 4) << name << " card " << k;
    }
}

TEST(NatureKit, RocksAndLogAreClosedOpaqueSolids) {
  for (const char* name : {"rock_boulder", "rock_slab", "rock_spire", "fallen_log"})
    for (uint32_t seed = 1; seed <= 3; ++seed) {
      const Model& m = cached(name, seed);
      for (const ModelPart& p : m.parts) EXPECT_EQ(p.kind, PartKind::Opaque) << name;
      EXPECT_FALSE(m.billboard.has_value());
      double volume = 0.0;
      std::string why;
      EXPECT_TRUE(closedAndOriented(m, &volume, &why)) << name << " seed " << seed << ": " << why;
      EXPECT_GT(volume, 0.1) << name << ": faces point outwards";
    }
}

TEST(NatureKit, StagStandsOnFourLegsUnderItsAntlers) {
  for (uint32_t seed = 1; seed <= 3; ++seed) {
    const Model& m = cached("stag", seed);
    const ModelPart* antlers = nullptr;
    for (const ModelPart& p : m.parts) {
      EXPECT_EQ(p.kind, PartKind::Opaque);
      if (p.name == "antlers") antlers = &p;
    }
    ASSERT_NE(antlers, nullptr);
    float lo = 1e9f, hi = -1e9f;
    for (const ModelVertex& v : antlers->vertices)
      lo = std::min(lo, v.position.y), hi = std::max(hi, v.position.y);
    EXPECT_GT(lo, 1.6f);
    // A red deer stag's antlers rise ~0.7-0.9 m above the head.
    EXPECT_GT(hi, 2.4f);
    // Shoulder height: the top of the body over the front legs.
    float shoulder = 0.0f;
    for (const ModelVertex& v : m.parts[0].vertices)
      if (v.position.z > 0.2f && v.position.z < 0.55f && v.position.y < 1.5f)
        shoulder = std::max(shoulder, v.position.y);
    EXPECT_NEAR(shoulder, 1.3f, 0.12f);
    // Facing +z: the head (highest non-antler body point) is forward of the centre.
    glm::vec3 headTop(0.0f, -1.0f, 0.0f);
    for (const ModelVertex& v : m.parts[0].vertices)
      if (v.position.y > headTop.y) headTop = v.position;
    EXPECT_GT(headTop.z, 0.6f);
    EXPECT_GT(hi - headTop.y, 0.55f) << "antlers rise well above the ears";

    // Slice the mesh at y = 0.3 m: the cut points form separate legs.
    std::vector<glm::vec2> cut;
    for (const ModelPart& p : m.parts)
      for (size_t t = 0; t < p.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
          glm::vec3 a = p.vertices[p.indices[t + e]].position,
                    b = p.vertices[p.indices[t + (e + 1) % 3]].position;
          if ((a.y - 0.3f) * (b.y - 0.3f) < 0.0f) {
            glm::vec3 q = glm::mix(a, b, (0.3f - a.y) / (b.y - a.y));
            cut.push_back({q.x, q.z});
          }
        }
    ASSERT_FALSE(cut.empty());
    // Single-linkage clusters at 0.15 m.
    std::vector<int> cluster(cut.size(), -1);
    int clusters = 0;
    for (size_t i = 0; i < cut.size(); ++i) {
      if (cluster[i] >= 0) continue;
      std::vector<size_t> stack{i};
      cluster[i] = clusters;
      while (!stack.empty()) {
        size_t k = stack.back();
        stack.pop_back();
        for (size_t j = 0; j < cut.size(); ++j)
          if (cluster[j] < 0 && glm::length(cut[j] - cut[k]) < 0.15f)
            cluster[j] = clusters, stack.push_back(j);
      }
      ++clusters;
    }
    EXPECT_GE(clusters, 4) << "seed " << seed;
  }
}

TEST(NatureKit, GrassAndFlowersAreBillboardsWithCrossedQuads) {
  for (const char* name : {"grass", "flowers"}) {
    const Model& m = cached(name, 1);
    ASSERT_TRUE(m.billboard.has_value()) << name;
    EXPECT_GT(m.billboard->size.x, 0.2f);
    EXPECT_NEAR(m.billboard->size.y, m.boundsMax.y, 1e-4f);
    EXPECT_EQ(m.billboard->texture, 0);
    size_t quads = 0;
    for (const ModelPart& p : m.parts) {
      EXPECT_EQ(p.kind, PartKind::Cutout);
      for (const ModelVertex& v : p.vertices) EXPECT_EQ(v.card, 0u);
      quads += p.indices.size() / 6;
    }
    EXPECT_GE(quads, 2u);
    EXPECT_LE(quads, 3u);
    EXPECT_EQ(m.leafCards, 0u);
  }
}

TEST(NatureKit, TexturesAreSquareRgbaAndCutoutsHaveCleanEdges) {
  for (const std::string& name : natureKitGenerators()) {
    const Model& m = cached(name, 1);
    ASSERT_FALSE(m.textures.empty()) << name;
    for (const Image8& t : m.textures) {
      EXPECT_EQ(t.width, 256);
      EXPECT_EQ(t.height, 256);
      EXPECT_EQ(t.channels, 4);
      EXPECT_EQ(t.pixels.size(), 256u * 256u * 4u);
    }
    for (const ModelPart& p : m.parts) {
      const Image8& t = m.textures[size_t(p.texture)];
      size_t clear = 0, solid = 0, soft = 0;
      for (size_t i = 0; i < t.pixels.size(); i += 4) {
        uint8_t a = t.pixels[i + 3];
        clear += a == 0, solid += a == 255, soft += a > 0 && a < 255;
      }
      if (p.kind == PartKind::Opaque) {
        EXPECT_EQ(solid, 256u * 256u) << name << " " << p.name;
        continue;
      }
      EXPECT_GT(clear, 1000u) << name;
      EXPECT_GT(solid, 1000u) << name;
      EXPECT_LT(soft, (clear + solid) / 4) << name << ": alpha is mostly 0 or 255";
    }
  }
  // Transparent texels carry the neighbouring leaf colour: never black or grey, green for foliage.
  for (KitTexture k : {KitTexture::LeafCluster, KitTexture::NeedleSpray, KitTexture::BirchLeaves,
                       KitTexture::GrassBlades, KitTexture::Flowers}) {
    const Image8& t = kitTexture(k);
    size_t clear = 0, green = 0, grey = 0;
    for (size_t i = 0; i < t.pixels.size(); i += 4) {
      if (t.pixels[i + 3] != 0) continue;
      int r = t.pixels[i], g = t.pixels[i + 1], b = t.pixels[i + 2];
      ++clear;
      ASSERT_GT(std::max({r, g, b}), 30) << kitTextureName(k) << ": near-black transparent texel";
      green += g >= r && g > b + 8;
      grey += std::max({r, g, b}) - std::min({r, g, b}) < 16;
    }
    // Foliage: green almost everywhere (brown next to twigs). Flowers: white blossoms are fine.
    if (k != KitTexture::Flowers) {
      EXPECT_GT(green, clear * 85 / 100) << kitTextureName(k);
      EXPECT_LT(grey, clear / 100) << kitTextureName(k);
    } else {
      EXPECT_GT(green, clear / 2) << kitTextureName(k);
    }
  }
  EXPECT_TRUE(kitTextureIsCutout(KitTexture::LeafCluster));
  EXPECT_FALSE(kitTextureIsCutout(KitTexture::Bark));
}

TEST(NatureKit, CoverageMipsKeepAlphaTestedCoverage) {
  for (KitTexture k : {KitTexture::LeafCluster, KitTexture::NeedleSpray, KitTexture::BirchLeaves,
                       KitTexture::GrassBlades, KitTexture::Flowers}) {
    const Image8& base = kitTexture(k);
    std::vector<Image8> mips = buildCoverageMips(base, 0.5f);
    ASSERT_EQ(mips.size(), 9u) << kitTextureName(k);
    float c0 = alphaCoverage(base, 0.5f);
    EXPECT_GT(c0, 0.05f);
    for (size_t i = 0; i < mips.size(); ++i) {
      EXPECT_EQ(mips[i].width, 256 >> i);
      EXPECT_EQ(mips[i].height, 256 >> i);
      EXPECT_EQ(mips[i].channels, 4);
      if (mips[i].width >= 8) {
        EXPECT_NEAR(alphaCoverage(mips[i], 0.5f), c0, 0.05f) << kitTextureName(k) << " level " << i;
      }
    }
    // Colour stays leaf-coloured where alpha fades (weighted by alpha, and dilated underneath).
    const Image8& m4 = mips[4];
    for (size_t i = 0; i < m4.pixels.size(); i += 4)
      ASSERT_GT(std::max({m4.pixels[i], m4.pixels[i + 1], m4.pixels[i + 2]}), 30);
  }
  // One opaque texel among three transparent black ones: its colour survives the filter, and the 1x1
  // level stays covered as level 0 was (a quarter: rounds to no texel, so alpha stays below 0.5).
  Image8 tiny;
  tiny.width = tiny.height = 2, tiny.channels = 4;
  tiny.pixels = {10, 200, 10, 255, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  std::vector<Image8> chain = buildCoverageMips(tiny);
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[1].pixels[0], 10);  // colour weighted by alpha: the transparent black does not darken it
  EXPECT_EQ(chain[1].pixels[1], 200);
  EXPECT_LE(chain[1].pixels[3], 128);
}

Model modelOf(ModelPart part) {
  Model m;
  m.parts.push_back(std::move(part));
  return m;
}

TEST(NatureKitMeshBuilder, ClosedShapesAreWatertightAndFaceOutwards) {
  using namespace kit;
  double volume = 0.0;
  std::string why;

  ModelPart box;
  appendBox(box, {1, 2, 3}, {0.5f, 1.0f, 1.5f}, glm::normalize(glm::vec3(1, 0, 1)), {0, 1, 0}, 1.0f);
  EXPECT_TRUE(closedAndOriented(modelOf(box), &volume, &why)) << why;
  EXPECT_NEAR(volume, 8.0 * 0.5 * 1.0 * 1.5, 1e-4);
  computeSmoothNormals(box);  // right angles are creases: faces stay flat
  for (size_t t = 0; t < box.indices.size(); t += 3) {
    glm::vec3 a = box.vertices[box.indices[t]].position, b = box.vertices[box.indices[t + 1]].position,
              c = box.vertices[box.indices[t + 2]].position;
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (int k = 0; k < 3; ++k) EXPECT_GT(glm::dot(box.vertices[box.indices[t + k]].normal, n), 0.999f);
  }

  ModelPart tube;
  std::vector<TubeRing> rings = {
      {{0, 0, 0}, 0.3f}, {{0.2f, 1, 0}, 0.25f}, {{0.8f, 1.8f, 0.3f}, 0.2f}, {{1.5f, 2, 0.5f}, 0.1f}};
  TubeOptions o;
  o.sides = 9, o.capStart = true, o.capEnd = true, o.capBulge = 0.5f;
  appendTube(tube, rings, o);
  EXPECT_TRUE(closedAndOriented(modelOf(tube), &volume, &why)) << why;
  EXPECT_GT(volume, 0.05);
  computeSmoothNormals(tube);
  // Unit normals everywhere, caps included.
  for (const ModelVertex& v : tube.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);

  ModelPart cone;
  appendCone(cone, {0, 0, 0}, {0, 2, 0}, 0.5f, 24, [](glm::vec3, float) { return glm::vec2(0.0f); });
  EXPECT_TRUE(closedAndOriented(modelOf(cone), &volume, &why)) << why;
  EXPECT_NEAR(volume, 3.14159 * 0.25 * 2.0 / 3.0, 0.03);

  ModelPart blob;
  appendBlob(blob, 32, 20, [](glm::vec3 d) { return d; }, {1, 1});
  EXPECT_TRUE(closedAndOriented(modelOf(blob), &volume, &why)) << why;
  EXPECT_NEAR(volume, 4.18879, 0.15);
}

TEST(NatureKitMeshBuilder, CardFacesCrossOfItsAxesAndCarriesItsIndex) {
  ModelPart part;
  kit::appendCard(part, {0, 1, 0}, {0.5f, 0, 0}, {0, 0.5f, 0}, {0, 0, 1}, {0, 0, 1, 1}, 7);
  ASSERT_EQ(part.vertices.size(), 4u);
  ASSERT_EQ(part.indices.size(), 6u);
  for (const ModelVertex& v : part.vertices) EXPECT_EQ(v.card, 7u);
  glm::vec3 a = part.vertices[part.indices[0]].position, b = part.vertices[part.indices[1]].position,
            c = part.vertices[part.indices[2]].position;
  EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);  // counter-clockwise seen from +z
  // The image's top row (v = 0) is at the top of the card.
  for (const ModelVertex& v : part.vertices) EXPECT_EQ(v.uv.y, v.position.y > 1.0f ? 0.0f : 1.0f);
}

}  // namespace
}  // namespace oe
