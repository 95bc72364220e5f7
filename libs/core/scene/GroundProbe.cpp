#include "core/scene/GroundProbe.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace oe {
namespace {
// The mesher places its surface where linear interpolation between integer samples reaches
// iso + 0.5 (MarchingCubes.cpp); the same level here keeps both surfaces together.
constexpr float kLevel = float(kIsoValue) + 0.5f;

float sample(const World& w, int x, int y, int z) {
  return float(w.get({x, y, z}).density) - kLevel;
}
}  // namespace

float densityField(const World& w, glm::vec3 p) {
  glm::vec3 f = glm::floor(p);
  glm::vec3 t = p - f;
  int x = int(f.x), y = int(f.y), z = int(f.z);
  float c[2][2][2];
  for (int i = 0; i < 8; ++i)
    c[i & 1][(i >> 1) & 1][i >> 2] = sample(w, x + (i & 1), y + ((i >> 1) & 1), z + (i >> 2));
  auto lerp = [](float a, float b, float s) { return a + (b - a) * s; };
  float y0 = lerp(lerp(c[0][0][0], c[1][0][0], t.x), lerp(c[0][0][1], c[1][0][1], t.x), t.z);
  float y1 = lerp(lerp(c[0][1][0], c[1][1][0], t.x), lerp(c[0][1][1], c[1][1][1], t.x), t.z);
  return lerp(y0, y1, t.y);
}

std::optional<GroundHit> probeGround(const World& w, float x, float z, float nearY, float yMin, float yMax) {
  if (!std::isfinite(x) || !std::isfinite(z) || !std::isfinite(nearY) || !std::isfinite(yMin) ||
      !std::isfinite(yMax))
    return std::nullopt;
  const Box& b = w.bounds();
  yMin = std::max(yMin, float(b.min.y) - 1.0f);
  yMax = std::min(yMax, float(b.max.y) + 1.0f);
  if (!(yMin < yMax) || x < float(b.min.x) - 1 || x > float(b.max.x) + 1 || z < float(b.min.z) - 1 ||
      z > float(b.max.z) + 1)
    return std::nullopt;
  int ix = int(std::floor(x)), iz = int(std::floor(z));
  float tx = x - float(ix), tz = z - float(iz);
  auto column = [&](int y) {
    float a = sample(w, ix, y, iz), bb = sample(w, ix + 1, y, iz), c = sample(w, ix, y, iz + 1),
          d = sample(w, ix + 1, y, iz + 1);
    return (a + (bb - a) * tx) * (1 - tz) + (c + (d - c) * tx) * tz;
  };
  int y0 = int(std::floor(yMin)), y1 = int(std::ceil(yMax));
  std::optional<float> best;
  float below = column(y0);
  for (int y = y0; y < y1; ++y) {
    float above = column(y + 1);
    if (below > 0.0f && above <= 0.0f) {
      float h = float(y) + below / (below - above);
      if (h >= yMin && h <= yMax && (!best || std::fabs(h - nearY) < std::fabs(*best - nearY))) best = h;
    }
    below = above;
  }
  if (!best) return std::nullopt;
  GroundHit hit;
  hit.point = {x, *best, z};
  const float e = 0.5f;
  glm::vec3 g(
      densityField(w, hit.point + glm::vec3(e, 0, 0)) - densityField(w, hit.point - glm::vec3(e, 0, 0)),
      densityField(w, hit.point + glm::vec3(0, e, 0)) - densityField(w, hit.point - glm::vec3(0, e, 0)),
      densityField(w, hit.point + glm::vec3(0, 0, e)) - densityField(w, hit.point - glm::vec3(0, 0, e)));
  float len = glm::length(g);
  hit.normal = len > 1e-6f ? -g / len : glm::vec3(0, 1, 0);
  int iy = int(std::floor(*best));
  Voxel v = w.get({int(std::lround(x)), iy, int(std::lround(z))});
  if (!v.solid()) v = w.get({int(std::lround(x)), iy - 1, int(std::lround(z))});
  hit.material = v.material;
  return hit;
}

}  // namespace oe
