// Opaque textures: bark, birch bark, rock, end-grain wood, fur, antler. Per-texel functions of
// (u, v) in [0, 1) built on periodic noise, so the tiling ones repeat without a seam.
#include <cmath>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitCanvas.h"
#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitNoise.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextureSynth.h"
#include "core/scene/kit/KitTextures.h"

namespace oe::kit {
namespace {

constexpr int S = kKitTextureSize;

template <class F>
Image8 perTexel(F&& f) {
  Canvas c(S, S);
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x)
      c.at(x, y) = glm::vec4(f((float(x) + 0.5f) / S, (float(y) + 0.5f) / S, x, y), 1.0f);
  return c.toImage();
}

float texelRandom(int x, int y, uint32_t seed) {
  return unitFromHash(hash3(x, y, 0, seed));
}

}  // namespace

Image8 synthBark() {
  return perTexel([](float u, float v, int x, int y) {
    // Furrows: where stretched noise (fine across, coarse along the trunk) crosses zero.
    float warp = 0.06f * periodicNoise2(u * 4.0f, v * 8.0f, 4, 8, 11u);
    float n = periodicFbm2((u + warp) * 7.0f, v * 2.0f, 7, 2, 12u, 3);
    float ridge = smooth01((std::fabs(n) - 0.03f) / 0.3f);
    float plates = 0.5f + 0.5f * periodicFbm2(u * 16.0f, v * 4.0f, 16, 4, 13u, 3);
    glm::vec3 furrow(0.13f, 0.09f, 0.06f), top(0.40f, 0.32f, 0.24f), warm(0.45f, 0.33f, 0.22f);
    glm::vec3 col = glm::mix(furrow, glm::mix(top, warm, plates), ridge);
    col *= 0.88f + 0.24f * texelRandom(x, y, 14u);
    return col;
  });
}

Image8 synthBirchBark() {
  Canvas c(S, S);
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x) {
      float u = (float(x) + 0.5f) / S, v = (float(y) + 0.5f) / S;
      float n = periodicFbm2(u * 4.0f, v * 16.0f, 4, 16, 21u, 3);  // faint horizontal banding
      glm::vec3 col =
          glm::mix(glm::vec3(0.80f, 0.79f, 0.75f), glm::vec3(0.94f, 0.93f, 0.89f), 0.5f + 0.5f * n);
      col *= 0.95f + 0.08f * texelRandom(x, y, 22u);
      c.at(x, y) = glm::vec4(col, 1.0f);
    }
  c.wrap = true;
  KitRandom rng(0xb14cb4ull);
  glm::vec3 black(0.07f, 0.06f, 0.06f);
  // Lenticels: thin dark horizontal dashes.
  for (int i = 0; i < 150; ++i) {
    float px = rng.range(0.0f, S), py = rng.range(0.0f, S);
    glm::vec2 p(px, py);
    float len = rng.range(5.0f, 22.0f), th = rng.range(0.9f, 1.9f);
    float shade = rng.range(0.0f, 0.25f);
    drawEllipse(c, p, {1.0f, 0.0f}, len, th, [=](float, float) { return black + glm::vec3(shade); });
  }
  // Larger black patches with ragged edges, wider than tall (as below a branch scar).
  for (int i = 0; i < 9; ++i) {
    float px = rng.range(0.0f, S), py = rng.range(0.0f, S);
    glm::vec2 p(px, py);
    float w = rng.range(18.0f, 40.0f), h = rng.range(4.0f, 9.0f);
    for (int k = 0; k < 5; ++k) {
      float qx = rng.symmetric(w * 0.6f), qy = rng.symmetric(h * 0.8f);
      float ru = w * rng.range(0.4f, 0.8f), rv = h * rng.range(0.5f, 1.0f);
      drawEllipse(c, p + glm::vec2(qx, qy), {1.0f, 0.0f}, ru, rv, [=](float, float) { return black; });
    }
  }
  return c.toImage();
}

Image8 synthRock() {
  return perTexel([](float u, float v, int x, int y) {
    float n = periodicFbm2(u * 6.0f, v * 6.0f, 6, 6, 31u, 5);
    float tint = periodicFbm2(u * 3.0f, v * 3.0f, 3, 3, 32u, 2);
    glm::vec3 col = glm::vec3(0.50f, 0.49f, 0.46f) * (0.82f + 0.3f * n);
    col = glm::mix(col, col * glm::vec3(1.06f, 1.0f, 0.9f), 0.5f + 0.5f * tint);  // warmer patches
    float r = texelRandom(x, y, 33u);
    if (r < 0.05f)
      col *= 0.55f;  // dark grains
    else if (r > 0.965f)
      col *= 1.3f;  // light grains
    return col;
  });
}

Image8 synthWood() {
  return perTexel([](float u, float v, int x, int y) {
    glm::vec2 d(u - 0.5f, v - 0.5f);
    float r = glm::length(d) * 2.0f;  // 0 centre, 1 at the rim
    float wobble = 0.03f * fbm3({u * 6.0f, v * 6.0f, 0.5f}, 41u, 3);
    float ring = (r + wobble) * 18.0f;
    float f = ring - std::floor(ring);
    float late = smooth01((f - 0.7f) / 0.2f) * (1.0f - smooth01((f - 0.95f) / 0.05f));
    glm::vec3 early(0.74f, 0.58f, 0.39f), lateWood(0.55f, 0.39f, 0.24f);
    glm::vec3 col = glm::mix(early, lateWood, late);
    col *= 0.92f + 0.12f * texelRandom(x, y, 42u);
    // Radial cracks: thin dark wedges where an angular noise runs high.
    float ax = d.x / std::fmax(glm::length(d), 1e-4f), ay = d.y / std::fmax(glm::length(d), 1e-4f);
    float crack = fbm3({ax * 3.0f, ay * 3.0f, 7.0f}, 43u, 2);
    if (crack > 0.62f && r > 0.3f) col *= 0.6f;
    if (r > 0.9f) col = glm::vec3(0.22f, 0.15f, 0.10f) * (0.9f + 0.2f * texelRandom(x, y, 44u));  // bark rim
    return col;
  });
}

Image8 synthFur() {
  // Shade by v: dark back, warm flank, pale belly and rump, darker lower legs, black hooves/nose.
  struct Key {
    float v;
    glm::vec3 c;
  };
  static const Key keys[] = {
      {0.00f, {0.22f, 0.14f, 0.08f}}, {0.18f, {0.42f, 0.27f, 0.15f}}, {0.45f, {0.55f, 0.37f, 0.21f}},
      {0.60f, {0.73f, 0.60f, 0.43f}}, {0.75f, {0.80f, 0.70f, 0.54f}}, {0.80f, {0.42f, 0.31f, 0.20f}},
      {0.90f, {0.30f, 0.23f, 0.16f}}, {0.92f, {0.08f, 0.07f, 0.06f}}, {1.00f, {0.06f, 0.05f, 0.05f}}};
  return perTexel([](float u, float v, int x, int y) {
    glm::vec3 col = keys[0].c;
    for (size_t k = 0; k + 1 < sizeof(keys) / sizeof(keys[0]); ++k)
      if (v >= keys[k].v && v <= keys[k + 1].v)
        col = glm::mix(keys[k].c, keys[k + 1].c, (v - keys[k].v) / (keys[k + 1].v - keys[k].v));
    // Hair streaks: long along u, fine across v.
    float streak = periodicFbm2(u * 8.0f, v * 64.0f, 8, 64, 51u, 2);
    col *= 0.9f + 0.14f * streak + 0.06f * texelRandom(x, y, 52u);
    return col;
  });
}

Image8 synthAntler() {
  return perTexel([](float u, float v, int x, int y) {
    glm::vec3 base(0.38f, 0.29f, 0.20f), mid(0.62f, 0.52f, 0.40f), tip(0.90f, 0.86f, 0.76f);
    glm::vec3 col =
        v < 0.5f ? glm::mix(base, mid, v * 2.0f) : glm::mix(mid, tip, smooth01((v - 0.5f) * 2.0f));
    // Grooves along the antler, and the knobbly burr near the base.
    float groove = periodicFbm2(u * 12.0f, v * 2.0f, 12, 2, 61u, 3);
    col *= 0.86f + 0.2f * (0.5f + 0.5f * groove);
    if (v < 0.12f) col *= 0.8f + 0.3f * texelRandom(x / 2, y / 2, 62u);
    return col;
  });
}

}  // namespace oe::kit
