// "default": the scene the editor opens. Seen from above (x right, z down), for a 256 x 128 x 256 world:
//   west      snowy ridged mountains
//   west-mid  a flat meadow for placing models
//   centre    a valley running north-south with a sandy lake bed in the north
//   east      a plateau ending in a cliff that faces the valley, with an overhang near its north
//             end and a cave mouth at its foot further south, leading into the plateau
// Features are placed relative to the world size and keep their size in voxels.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/util/Noise.h"
#include "core/voxel/generators/ColumnGenerator.h"
#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {

float smoothstep(float e0, float e1, float x) {
  float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float distToSegment(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3* d) {
  glm::vec3 ab = b - a;
  float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  *d = p - (a + t * ab);
  return glm::length(*d);
}

class DefaultGenerator final : public ColumnGenerator {
 public:
  DefaultGenerator(uint32_t seed, const Box& b) : ColumnGenerator(seed, b) {
    IVec3 s = b.size();
    X_ = float(s.x), Y_ = float(s.y), Z_ = float(s.z);
    x0_ = 0.5f * float(b.min.x + b.max.x), z0_ = 0.5f * float(b.min.z + b.max.z), y0_ = float(b.min.y);
    ground_ = y0_ + 0.28f * Y_;
    plateauRise_ = std::min(26.0f, 0.2f * Y_);
    meadow_[0] = x0_ - 0.2f * X_;
    meadow_[1] = z0_ + 0.2f * Z_;
    meadowLevel_ = std::round(baseHeight(meadow_[0], meadow_[1])) + 0.5f;
    // Overhang: a slab at the top of the cliff, reaching out over the valley.
    float zo = z0_ - 0.12f * Z_, xo = cliffX(zo);
    float top = baseHeight(xo + 12, zo) + plateauRise_;
    overhangCentre_ = {xo - 3.0f, top - 2.0f, zo};
    overhangHalf_ = {8.0f, 2.5f, 13.0f};
    // Cave: a tunnel from the foot of the cliff into the plateau, sloping gently down.
    float zc = z0_ + 0.12f * Z_, xc = cliffX(zc);
    float floorY = baseHeight(xc - 8, zc) + 4.0f;
    cave_[0] = {xc - 10, floorY + 1, zc};
    cave_[1] = {xc + 16, floorY, zc + 5};
    cave_[2] = {xc + 32, floorY - 2, zc - 3};
    cave_[3] = {xc + 46, floorY - 5, zc + 6};
  }

  DefaultLandmarks landmarks() const {
    glm::vec3 in = glm::normalize(cave_[1] - cave_[0]);
    float px = x0_ + 0.33f * X_, pz = z0_ - 0.05f * Z_, vz = z0_ + 0.05f * Z_;
    float vx = x0_ - 0.03f * X_ + 10.0f * std::sin(vz / 31.0f);
    return {{meadow_[0], meadowLevel_, meadow_[1]},
            0.13f * X_,
            cave_[0] - glm::vec3(0, 5, 0),
            in,
            {px, height(px, pz), pz},
            {vx, height(vx, vz), vz}};
  }

 protected:
  float height(float x, float z) const override {
    float h = baseHeight(x, z);
    // Plateau east of the cliff line; its north and south ends slope down gently.
    float fade = smoothstep(0.42f * Z_, 0.32f * Z_, std::fabs(z - z0_ + 0.02f * Z_));
    h += plateauRise_ * smoothstep(-1.5f, 1.5f, x - cliffX(z)) * fade;
    // Flat meadow.
    float dm = std::hypot(x - meadow_[0], z - meadow_[1]);
    h += (meadowLevel_ - h) * smoothstep(0.13f * X_ + 14.0f, 0.13f * X_, dm);
    return std::min(h, float(bounds_.max.y) - 2.0f);
  }

  MaterialId surfaceMaterial(float x, float z, float h, float slope) const override {
    float n = noise::fbm2(x / 24.0f, z / 24.0f, seed_ + 9u, 2);
    if (h > y0_ + 0.66f * Y_ + 4.0f * n && slope < 1.6f) return id(Material::Snow);
    if (slope > 1.2f) return id(Material::Rock);
    if (slope > 0.65f) return n > 0.1f ? id(Material::Gravel) : id(Material::Dirt);
    if (h < ground_ - 0.1f * Y_ + 1.5f * n) return id(Material::Sand);
    if (h < ground_ - 0.08f * Y_) return id(Material::Mud);
    if (n > 0.3f) return id(Material::DryGrass);
    return id(Material::Grass);
  }

  bool has3D(const Box& box) const override {
    auto near = [&](glm::vec3 lo, glm::vec3 hi) {
      return float(box.max.x) > lo.x && float(box.min.x)<hi.x&& float(box.max.y)> lo.y &&
             float(box.min.y)<hi.y&& float(box.max.z)> lo.z && float(box.min.z) < hi.z;
    };
    glm::vec3 m(12.0f);
    if (near(overhangCentre_ - overhangHalf_ - m, overhangCentre_ + overhangHalf_ + m)) return true;
    glm::vec3 lo = cave_[0], hi = cave_[0];
    for (const glm::vec3& p : cave_) lo = glm::min(lo, p), hi = glm::max(hi, p);
    return near(lo - m, hi + m);
  }

  void apply3D(IVec3 ip, float /*depth*/, float& dist, MaterialId& m) const override {
    glm::vec3 p(ip);
    // Overhang slab (union): a rounded box, slightly roughened.
    glm::vec3 q = glm::abs(p - overhangCentre_) - overhangHalf_;
    float box = glm::length(glm::max(q, glm::vec3(0.0f))) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f);
    float slab = -(box - 1.5f) + 0.8f * noise::gradient3(p.x / 5.0f, p.y / 5.0f, p.z / 5.0f, seed_ + 3u);
    if (slab > dist) dist = slab;
    if (slab > -3.0f) m = id(Material::Rock);
    // Cave tunnel (subtraction) with a flattened floor.
    float tunnel = 1e9f;
    glm::vec3 off(0.0f);
    for (int i = 0; i + 1 < 4; ++i) {
      glm::vec3 d;
      glm::vec3 pp = p;
      float len = distToSegment(pp, cave_[i], cave_[i + 1], &d);
      if (d.y < 0.0f) len = glm::length(glm::vec3(d.x, d.y * 1.7f, d.z));
      if (len < tunnel) tunnel = len, off = d;
    }
    float radius = 6.0f + 1.2f * noise::gradient3(p.x / 9.0f, p.y / 9.0f, p.z / 9.0f, seed_ + 4u);
    float inside = radius - tunnel;  // > 0 inside the tunnel
    if (-inside < dist) dist = -inside;
    if (inside > -3.0f && dist > -1.0f) m = off.y < -2.0f ? id(Material::Gravel) : id(Material::Rock);
  }

 private:
  float baseHeight(float x, float z) const {
    float hills = noise::fbm2(x / 85.0f, z / 85.0f, seed_, 5);
    float h = ground_ + 0.1f * Y_ * hills + 1.5f * noise::fbm2(x / 17.0f, z / 17.0f, seed_ + 1u, 2);
    // Mountains along the west edge.
    float west = smoothstep(x0_ - 0.3f * X_, x0_ - 0.5f * X_, x);
    h += west * 0.55f * Y_ * noise::ridged2(x / 55.0f, z / 55.0f, seed_ + 2u, 4);
    // Valley running north-south, with a lake basin in the north.
    float vx = x0_ - 0.03f * X_ + 10.0f * std::sin(z / 31.0f);
    h -= 0.09f * Y_ * std::exp(-((x - vx) * (x - vx)) / (2.0f * 15.0f * 15.0f));
    float dl = std::hypot(x - vx, z - (z0_ - 0.3f * Z_));
    h -= 0.06f * Y_ * smoothstep(30.0f, 8.0f, dl);
    return h;
  }

  float cliffX(float z) const {
    return x0_ + 0.16f * X_ + 5.0f * noise::fbm2(0.5f, z / 45.0f, seed_ + 6u, 3);
  }

  float X_, Y_, Z_, x0_, y0_, z0_;
  float ground_, plateauRise_, meadowLevel_;
  float meadow_[2];
  glm::vec3 overhangCentre_, overhangHalf_;
  glm::vec3 cave_[4];
};

}  // namespace

std::unique_ptr<Generator> makeDefaultGenerator(uint32_t seed, const Box& bounds) {
  return std::make_unique<DefaultGenerator>(seed, bounds);
}

DefaultLandmarks defaultLandmarks(uint32_t seed, const Box& bounds) {
  return DefaultGenerator(seed, bounds).landmarks();
}

}  // namespace oe
