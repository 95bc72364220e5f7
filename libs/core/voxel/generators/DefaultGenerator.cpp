// "default": the scene the editor opens. Seen from above (x right, z down), for a 256 x 128 x 256 world:
//   west      snowy ridged mountains
//   west-mid  a flat meadow for placing models
//   centre    a valley running north-south with a sandy lake bed in the north
//   east      a plateau ending in a cliff that faces the valley, with an overhang near its north
//             end and a cave mouth at its foot further south, leading into the plateau
// Versions 1 and 2 place these features relative to the world size (they keep their size in
// voxels). From version 3, a world larger than 256 x 128 x 256 keeps them in a middle of that size
// and surrounds it with country kilometres across (see country()); smaller worlds are as before.
// From version 4 the walk-in cave winds (its axis displaced by a slow noise) and, past its last
// bend, opens into a chamber with a flat floor under a rough dome.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vector_relational.hpp>

#include "core/util/Noise.h"
#include "core/voxel/generators/ColumnGenerator.h"
#include "core/voxel/generators/Presets.h"
#include "core/voxel/generators/WormCaves.h"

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
  DefaultGenerator(uint32_t seed, const Box& b, int version) : ColumnGenerator(seed, b) {
    IVec3 s = b.size();
    large_ = version >= 3 && (s.x > kMiddle.x || s.z > kMiddle.z);
    IVec3 frame = large_ ? glm::min(s, kMiddle) : s;  // what the hand-made features are laid out in
    X_ = float(frame.x), Y_ = float(frame.y), Z_ = float(frame.z);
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
    chamber_ = version >= 4;
    // The chamber: past the last bend, its floor a little below the tunnel's end.
    glm::vec3 on = glm::normalize(cave_[3] - cave_[2]);
    chamberCentre_ = cave_[3] + kChamberHalf.x * 0.8f * glm::vec3(on.x, 0.0f, on.z) + glm::vec3(0, 1, 0);
    featuresLo_ = glm::min(overhangCentre_ - overhangHalf_, cave_[0]);
    featuresHi_ = glm::max(overhangCentre_ + overhangHalf_, cave_[0]);
    for (const glm::vec3& p : cave_)
      featuresLo_ = glm::min(featuresLo_, p), featuresHi_ = glm::max(featuresHi_, p);
    if (chamber_) {
      featuresLo_ = glm::min(featuresLo_, chamberCentre_ - kChamberHalf);
      featuresHi_ = glm::max(featuresHi_, chamberCentre_ + kChamberHalf);
    }
    mountains_ = std::min(170.0f, 0.66f * float(s.y));
    middle_ = 0.47f * std::min(X_, Z_);
  }

  DefaultLandmarks landmarks() const {
    glm::vec3 in = glm::normalize(cave_[1] - cave_[0]);
    float px = x0_ + 0.33f * X_, pz = z0_ - 0.05f * Z_, vz = z0_ + 0.05f * Z_;
    float vx = x0_ - 0.03f * X_ + 10.0f * std::sin(vz / 31.0f);
    return {{meadow_[0], meadowLevel_, meadow_[1]},
            0.13f * X_,
            cave_[0] - glm::vec3(0, 5, 0),
            in,
            chamber_ ? chamberCentre_ - glm::vec3(0, kChamberFloor, 0) : cave_[3],
            {px, height(px, pz), pz},
            {vx, height(vx, vz), vz},
            X_};
  }

 protected:
  float height(float x, float z) const override {
    float w = countryWeight(x, z);
    float h = w < 1.0f ? baseHeight(x, z) : 0.0f;
    if (w > 0.0f) h += (country(x, z) - h) * w;
    // Plateau east of the cliff line; its north and south ends slope down gently.
    float fade = smoothstep(0.42f * Z_, 0.32f * Z_, std::fabs(z - z0_ + 0.02f * Z_)) * (1.0f - w);
    h += plateauRise_ * smoothstep(-1.5f, 1.5f, x - cliffX(z)) * fade;
    // Flat meadow.
    float dm = std::hypot(x - meadow_[0], z - meadow_[1]);
    h += (meadowLevel_ - h) * smoothstep(0.13f * X_ + 14.0f, 0.13f * X_, dm);
    return std::min(h, float(bounds_.max.y) - 2.0f);
  }

  MaterialId surfaceMaterial(float x, float z, float h, float slope) const override {
    float n = noise::fbm2(x / 24.0f, z / 24.0f, seed_ + 9u, 2);
    float snow = y0_ + 0.66f * Y_;
    if (large_) snow += (ground_ + 0.55f * mountains_ - snow) * countryWeight(x, z);
    if (h > snow + 4.0f * n && slope < 1.6f) return id(Material::Snow);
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
    if (near(lo - m, hi + m)) return true;
    if (chamber_ && near(chamberCentre_ - kChamberHalf - m, chamberCentre_ + kChamberHalf + m)) return true;
    if (!large_ || float(box.min.y) > ground_ + kCaveCeiling || box.max.y <= bounds_.min.y + 3) return false;
    // The country's caves: anywhere the box reaches beyond the middle.
    float fx = std::max(std::fabs(float(box.min.x) - x0_), std::fabs(float(box.max.x) - x0_));
    float fz = std::max(std::fabs(float(box.min.z) - z0_), std::fabs(float(box.max.z) - z0_));
    return std::hypot(fx, fz) > middle_ + kCaveFreeMargin;
  }

  // The country's tunnels are about 7 voxels wide: levels with 8-voxel cells leave them out, and
  // the overhang with them. The middle alone keeps its features at every level, as before.
  int coarsest3DLevel() const override { return large_ ? 2 : ColumnGenerator::coarsest3DLevel(); }
  float featureDepth() const override {
    return large_ ? kCaveDepth + kTunnelDepth : ColumnGenerator::featureDepth();
  }

  void apply3D(IVec3 ip, float depth, float& dist, MaterialId& m) const override {
    if (!large_) return handMade(glm::vec3(ip), dist, m);
    glm::vec3 p(ip), margin(16.0f);  // beyond it the features leave every density as it was
    if (glm::all(glm::greaterThan(p, featuresLo_ - margin)) &&
        glm::all(glm::lessThan(p, featuresHi_ + margin)))
      handMade(p, dist, m);
    if (dist < -1.0f || ip.y < bounds_.min.y + 4 || depth >= kCaveDepth || p.y >= ground_ + kCaveCeiling)
      return;
    if (std::hypot(p.x - x0_, p.z - z0_) <= middle_ + kCaveFreeMargin) return;
    // As the hills' caves, in a band under the surface narrowing towards its bottom, but only in
    // patches of cave country, and narrower just under the ground (fewer holes in the meadows).
    float patch = smoothstep(0.15f, 0.35f, noise::fbm2(p.x / 700.0f, p.z / 700.0f, seed_ + 28u, 2));
    if (patch <= 0.0f) return;
    // They also close towards kCaveCeiling, above which has3D leaves the chunks alone.
    float band = std::min(1.0f, (kCaveDepth - depth) / 16.0f) *
                 (0.4f + 0.6f * smoothstep(0.0f, 12.0f, depth)) *
                 smoothstep(ground_ + kCaveCeiling, ground_ + kCaveCeiling - 16.0f, p.y);
    carveWormCaves(ip, 0.07f * band * patch, seed_ + 30u, dist, m);
  }

 private:
  // The overhang and the walk-in cave.
  void handMade(glm::vec3 p, float& dist, MaterialId& m) const {
    // Overhang slab (union): a rounded box, slightly roughened.
    glm::vec3 q = glm::abs(p - overhangCentre_) - overhangHalf_;
    float box = glm::length(glm::max(q, glm::vec3(0.0f))) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f);
    float slab = -(box - 1.5f) + 0.8f * noise::gradient3(p.x / 5.0f, p.y / 5.0f, p.z / 5.0f, seed_ + 3u);
    if (slab > dist) dist = slab;
    if (slab > -3.0f) m = id(Material::Rock);
    // Cave tunnel (subtraction) with a flattened floor.
    float tunnel = 1e9f;
    glm::vec3 off(0.0f);
    glm::vec3 pp = chamber_ ? wound(p) : p;
    for (int i = 0; i + 1 < 4; ++i) {
      glm::vec3 d;
      float len = distToSegment(pp, cave_[i], cave_[i + 1], &d);
      if (d.y < 0.0f) len = glm::length(glm::vec3(d.x, d.y * 1.7f, d.z));
      if (len < tunnel) tunnel = len, off = d;
    }
    float radius = 6.0f + 1.2f * noise::gradient3(p.x / 9.0f, p.y / 9.0f, p.z / 9.0f, seed_ + 4u);
    float inside = radius - tunnel;  // > 0 inside the tunnel
    bool floor = off.y < -2.0f;
    if (chamber_) {
      float room = chamber(p);
      if (room > inside) inside = room, floor = p.y < chamberCentre_.y - kChamberFloor + 2.0f;
    }
    if (-inside < dist) dist = -inside;
    if (inside > -3.0f && dist > -1.0f) m = floor ? id(Material::Gravel) : id(Material::Rock);
  }

  // Version 4's winding: p displaced by a slow noise (up to 3 voxels across, 1.2 up and down),
  // fading in over the first 12 voxels so that the mouth stays where the landmarks say.
  glm::vec3 wound(glm::vec3 p) const {
    glm::vec3 in = glm::normalize(cave_[1] - cave_[0]);
    float w = smoothstep(0.0f, 12.0f, glm::dot(p - cave_[0], in));
    if (w <= 0.0f) return p;
    glm::vec3 q = p / 17.0f;
    return p + w * glm::vec3(3.0f * noise::gradient3(q.x, q.y, q.z, seed_ + 40u),
                             1.2f * noise::gradient3(q.x, q.y, q.z, seed_ + 41u),
                             3.0f * noise::gradient3(q.x, q.y, q.z, seed_ + 42u));
  }

  // How far inside the chamber p is (voxels, > 0 inside): an ellipsoid with rough walls, cut flat
  // kChamberFloor below its middle.
  float chamber(glm::vec3 p) const {
    glm::vec3 q = (p - chamberCentre_) / kChamberHalf;
    float r = glm::length(q);
    float shell = (1.0f - r) * kChamberHalf.y +
                  1.3f * noise::gradient3(p.x / 6.0f, p.y / 6.0f, p.z / 6.0f, seed_ + 43u);
    return std::min(shell, p.y - (chamberCentre_.y - kChamberFloor));
  }

  // 0 in the middle (which is as versions 1 and 2 made it), 1 in the country around it, with a
  // ragged edge between.
  float countryWeight(float x, float z) const {
    if (!large_) return 0.0f;
    float d = std::hypot(x - x0_, z - z0_) + 30.0f * noise::fbm2(x / 150.0f, z / 150.0f, seed_ + 25u, 2);
    return smoothstep(middle_, middle_ + 140.0f, d);
  }

  // The country, kilometres across: rolling hills, ranges of ridged mountains (more of them west
  // and north, as in the middle), broad valleys, cliffs where the lowland steps up and a lake bed
  // north-east of the middle.
  float country(float x, float z) const {
    float h = ground_ + 16.0f * noise::fbm2(x / 420.0f, z / 420.0f, seed_ + 20u, 5) +
              1.5f * noise::fbm2(x / 17.0f, z / 17.0f, seed_ + 1u, 2);
    float west = std::clamp((x0_ - x) / 1500.0f, -1.0f, 1.0f),
          north = std::clamp((z0_ - z) / 1500.0f, -1.0f, 1.0f);
    float range = noise::fbm2(x / 1300.0f, z / 1300.0f, seed_ + 21u, 3) + 0.35f * west + 0.2f * north;
    float mountain = smoothstep(0.05f, 0.45f, range);
    h += mountain * mountains_ * noise::ridged2(x / 320.0f, z / 320.0f, seed_ + 22u, 5);
    // Valleys where a broad noise crosses zero, deeper in the mountains.
    float v = std::fabs(noise::fbm2(x / 900.0f, z / 900.0f, seed_ + 23u, 3));
    h -= (12.0f + 40.0f * mountain) * smoothstep(0.12f, 0.0f, v);
    // Cliffs: the lowland steps up by a storey along a winding line (the noise's zero, its value
    // about a distance in metres there).
    float edge = (noise::fbm2(x / 700.0f, z / 700.0f, seed_ + 24u, 3) - 0.2f) * 500.0f;
    h += 28.0f * (1.0f - mountain) * smoothstep(-3.0f, 3.0f, edge);
    // The lake bed: a wide, nearly flat sandy floor under the sand line.
    float dl = std::hypot(x - (x0_ + 620.0f), z - (z0_ - 720.0f)) +
               60.0f * noise::fbm2(x / 200.0f, z / 200.0f, seed_ + 26u, 2);
    float bed = ground_ - 0.1f * Y_ - 5.0f + 1.0f * noise::fbm2(x / 40.0f, z / 40.0f, seed_ + 27u, 2);
    return h + (bed - h) * smoothstep(380.0f, 260.0f, dl);
  }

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

  // The middle's size from version 3, and the country's caves: up to how high above the ground
  // level (voxels), how deep under the surface, and how far beyond the middle they begin. The
  // walk-in cave reaches kTunnelDepth under the plateau.
  static constexpr IVec3 kMiddle{256, 128, 256};
  static constexpr float kCaveCeiling = 60.0f, kCaveDepth = 40.0f, kTunnelDepth = 20.0f,
                         kCaveFreeMargin = 80.0f;
  bool large_ = false;                      // version 3 or later, wider than kMiddle
  float mountains_ = 0.0f, middle_ = 0.0f;  // the country's highest mountains; the middle's radius
  glm::vec3 featuresLo_, featuresHi_;       // the overhang and the tunnel's box
  float X_, Y_, Z_, x0_, y0_, z0_;
  float ground_, plateauRise_, meadowLevel_;
  float meadow_[2];
  glm::vec3 overhangCentre_, overhangHalf_;
  glm::vec3 cave_[4];
  // Version 4's chamber: its half extents, its floor's depth under its middle.
  static constexpr glm::vec3 kChamberHalf{15.0f, 9.0f, 12.0f};
  static constexpr float kChamberFloor = 4.0f;
  bool chamber_ = false;
  glm::vec3 chamberCentre_{0.0f};
};

}  // namespace

std::unique_ptr<Generator> makeDefaultGenerator(uint32_t seed, const Box& bounds, int version) {
  return std::make_unique<DefaultGenerator>(seed, bounds, version);
}

DefaultLandmarks defaultLandmarks(uint32_t seed, const Box& bounds, int version) {
  return DefaultGenerator(seed, bounds, version).landmarks();
}

}  // namespace oe
