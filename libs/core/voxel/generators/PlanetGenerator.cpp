// "planet": a small round world centred in its box, with continents, mountains and snowy heights,
// so nothing in the pipeline assumes a ground plane.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/util/Noise.h"
#include "core/voxel/Materials.h"
#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {

class PlanetGenerator final : public Generator {
 public:
  PlanetGenerator(uint32_t seed, const Box& b) : seed_(seed) {
    centre_ = 0.5f * glm::vec3(b.min + b.max);
    IVec3 s = b.size();
    float minSize = float(std::min(s.x, std::min(s.y, s.z)));
    radius_ = 0.34f * minSize;
    amp_ = 0.07f * minSize;
  }

  void generateLevelChunk(ChunkCoord c, int level, Chunk& out) const override {
    const int step = 1 << level;
    const float fstep = float(step);
    IVec3 o = c.origin() * step;
    glm::vec3 lo(o), hi = lo + glm::vec3(float((kChunkEdge - 1) * step));
    glm::vec3 nearest = glm::clamp(centre_, lo, hi);
    float dmin = glm::length(nearest - centre_);
    float dmax = glm::length(glm::max(glm::abs(lo - centre_), glm::abs(hi - centre_)));
    constexpr float kBand = 9.0f;
    float band = kBand * fstep;
    if (dmin > radius_ + amp_ + band) return out.fill({kDensityAir, id(Material::Grass)});
    if (dmax < radius_ - amp_ - band) return out.fill({kDensitySolid, id(Material::Rock)});
    int8_t* dens = out.mutableDensities();
    MaterialId* mats = out.mutableMaterials();
    for (int z = 0; z < kChunkEdge; ++z)
      for (int y = 0; y < kChunkEdge; ++y)
        for (int x = 0; x < kChunkEdge; ++x) {
          glm::vec3 p = glm::vec3(o + IVec3(x, y, z) * step) - centre_;
          float r = glm::length(p);
          float dist;
          MaterialId m = id(Material::Rock);
          if (r < radius_ - amp_ - band) {
            dist = band;
          } else if (r > radius_ + amp_ + band) {
            dist = -band;
          } else {
            glm::vec3 dir = r > 0 ? p / r : glm::vec3(0, 1, 0);
            float e = elevation(dir);
            dist = radius_ + e - r;
            if (dist > -2.0f && dist < 3.0f)
              m = surface(dir, e);
            else if (dist < 6.0f)
              m = id(Material::Dirt);
          }
          int i = localIndex(x, y, z);
          dens[i] = quantizeDensity(dist / fstep);
          mats[i] = m;
        }
    out.compact();
  }

 private:
  float elevation(glm::vec3 d) const {
    float continents = noise::fbm3(d.x * 1.6f, d.y * 1.6f, d.z * 1.6f, seed_, 4);
    float ridges = noise::fbm3(d.x * 5.0f, d.y * 5.0f, d.z * 5.0f, seed_ + 1u, 3);
    return amp_ * (0.9f * continents + 0.35f * std::fabs(ridges) * std::max(continents, 0.0f) * 3.0f);
  }

  MaterialId surface(glm::vec3 dir, float e) const {
    // Slope from the elevation change over a small step along the surface.
    glm::vec3 t =
        glm::normalize(glm::cross(dir, std::fabs(dir.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    float step = 1.5f / radius_;
    float de = std::fabs(elevation(glm::normalize(dir + t * step)) - e) / 1.5f;
    if (e > 0.6f * amp_) return id(Material::Snow);
    if (de > 1.1f) return id(Material::Rock);
    if (e < -0.15f * amp_) return id(Material::Sand);
    return id(Material::Grass);
  }

  uint32_t seed_;
  glm::vec3 centre_;
  float radius_, amp_;
};

}  // namespace

std::unique_ptr<Generator> makePlanetGenerator(uint32_t seed, const Box& bounds) {
  return std::make_unique<PlanetGenerator>(seed, bounds);
}

}  // namespace oe
