#include "render/scene/TerrainTextures.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include <tbb/parallel_for.h>

#include "core/util/Noise.h"

namespace oe::render {
namespace {

struct Rgb {
  float r, g, b;
};

// Periodic gradient noise: lattice coordinates wrap at `period`, so the texture tiles.
float pnoise(float x, float y, int period, uint32_t seed) {
  float fx = std::floor(x), fy = std::floor(y);
  int ix = int(fx), iy = int(fy);
  float rx = x - fx, ry = y - fy;
  auto fade = [](float t) { return t * t * t * (t * (t * 6 - 15) + 10); };
  auto grad = [&](int gx, int gy, float dx, float dy) {
    uint32_t h = noise::hash(((gx % period) + period) % period, ((gy % period) + period) % period, 0, seed);
    float a = float(h & 1023) * (6.2831853f / 1024.0f);
    return std::cos(a) * dx + std::sin(a) * dy;
  };
  float u = fade(rx), v = fade(ry);
  float n00 = grad(ix, iy, rx, ry), n10 = grad(ix + 1, iy, rx - 1, ry);
  float n01 = grad(ix, iy + 1, rx, ry - 1), n11 = grad(ix + 1, iy + 1, rx - 1, ry - 1);
  return 1.4f * ((n00 + (n10 - n00) * u) + ((n01 + (n11 - n01) * u) - (n00 + (n10 - n00) * u)) * v);
}

// Fractal periodic noise over a unit tile (u, v in [0, 1)), base frequency `freq` cells per tile.
float fbm(float u, float v, int freq, int octaves, uint32_t seed) {
  float sum = 0, amp = 1, norm = 0;
  for (int i = 0; i < octaves; ++i) {
    sum += amp * pnoise(u * float(freq), v * float(freq), freq, seed + uint32_t(i) * 31u);
    norm += amp;
    amp *= 0.5f;
    freq *= 2;
  }
  return sum / norm;
}

// Distance to the nearest feature point of a periodic cell grid (for gravel and pebbles), in cells.
float cells(float u, float v, int freq, uint32_t seed) {
  float x = u * float(freq), y = v * float(freq);
  int ix = int(std::floor(x)), iy = int(std::floor(y));
  float best = 9.0f;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      int cx = ix + dx, cy = iy + dy;
      uint32_t h = noise::hash(((cx % freq) + freq) % freq, ((cy % freq) + freq) % freq, 7, seed);
      float px = float(cx) + float(h & 255) / 255.0f, py = float(cy) + float((h >> 8) & 255) / 255.0f;
      best = std::min(best, std::hypot(x - px, y - py));
    }
  return best;
}

Rgb mix(Rgb a, Rgb b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}
Rgb scale(Rgb a, float s) {
  return {a.r * s, a.g * s, a.b * s};
}

// The material's noise at (u, v): seed, then coarse, medium and fine octaves.
struct MaterialNoise {
  uint32_t s;
  float n1, n2, n3;
};

// Linear albedo and blend height of the stony materials; false for the others.
bool shadeStone(MaterialId m, float u, float v, const MaterialNoise& n, Rgb* c, float* h) {
  const uint32_t s = n.s;
  const float n1 = n.n1, n2 = n.n2, n3 = n.n3;
  switch (Material(m)) {
    case Material::Rock: {
      float cracks = std::pow(1.0f - std::fabs(fbm(u, v, 8, 4, s + 4)), 8.0f);
      *c = scale(mix({0.22f, 0.21f, 0.20f}, {0.38f, 0.36f, 0.33f}, 0.5f + 0.5f * n1),
                 (0.85f + 0.2f * n2) * (1.0f - 0.3f * cracks));
      *h = 0.7f + 0.3f * n1 - 0.4f * cracks;
      break;
    }
    case Material::Gravel:
    case Material::Pebbles: {
      int freq = m == id(Material::Gravel) ? 48 : 20;
      float d = cells(u, v, freq, s + 5);
      float stone = std::clamp(1.6f - 2.2f * d, 0.0f, 1.0f);
      Rgb base = m == id(Material::Gravel) ? Rgb{0.28f, 0.26f, 0.24f} : Rgb{0.40f, 0.38f, 0.35f};
      *c = scale(mix({0.10f, 0.09f, 0.08f}, base, stone), 0.85f + 0.3f * n3);
      *h = 0.3f + 0.6f * stone;
      break;
    }
    case Material::Sandstone: {
      float bands = std::sin((v + 0.08f * n1) * 6.2831853f * 10.0f);
      *c = scale({0.55f, 0.38f, 0.22f}, 0.88f + 0.08f * bands + 0.08f * n3);
      *h = 0.6f + 0.2f * bands;
      break;
    }
    case Material::Granite: {
      float speck = n3 > 0.35f ? 0.5f : n3 < -0.4f ? 1.4f : 1.0f;
      *c = scale(mix({0.36f, 0.33f, 0.32f}, {0.46f, 0.38f, 0.36f}, 0.5f + 0.5f * n2), speck);
      *h = 0.7f + 0.2f * n1;
      break;
    }
    case Material::Basalt:
      *c = scale({0.07f, 0.07f, 0.075f}, 0.85f + 0.25f * n2);
      *h = 0.7f + 0.2f * n1;
      break;
    default:
      return false;
  }
  return true;
}

// Linear albedo and blend height of the soft materials (and of unknown ones: magenta).
void shadeGround(MaterialId m, float u, float v, const MaterialNoise& n, Rgb* c, float* h) {
  const uint32_t s = n.s;
  const float n1 = n.n1, n2 = n.n2, n3 = n.n3;
  switch (Material(m)) {
    case Material::Grass: {
      float blades = fbm(u * 0.25f, v, 64, 2, s + 3);
      *c = mix({0.07f, 0.15f, 0.03f}, {0.16f, 0.25f, 0.06f}, 0.5f + 0.5f * n1);
      *c = scale(*c, 0.8f + 0.35f * blades + 0.1f * n3);
      *h = 0.5f + 0.3f * blades;
      break;
    }
    case Material::DryGrass:
      *c = scale(mix({0.32f, 0.27f, 0.10f}, {0.45f, 0.38f, 0.16f}, 0.5f + 0.5f * n1), 0.85f + 0.3f * n3);
      *h = 0.5f + 0.3f * n2;
      break;
    case Material::Dirt:
      *c = scale(mix({0.17f, 0.11f, 0.06f}, {0.26f, 0.18f, 0.10f}, 0.5f + 0.5f * n1), 0.85f + 0.25f * n3);
      *h = 0.35f + 0.2f * n2;
      break;
    case Material::Sand: {
      float ripples = std::sin((v + 0.05f * n1) * 6.2831853f * 24.0f);
      *c = scale({0.62f, 0.52f, 0.33f}, 0.92f + 0.05f * ripples + 0.06f * n3);
      *h = 0.3f + 0.1f * ripples;
      break;
    }
    case Material::Snow:
      *c = scale({0.82f, 0.86f, 0.92f}, 0.95f + 0.05f * n2);
      *h = 0.6f + 0.2f * n1;
      break;
    case Material::Moss:
      *c = scale({0.09f, 0.16f, 0.04f}, 0.8f + 0.3f * n2 + 0.1f * n3);
      *h = 0.55f + 0.2f * n2;
      break;
    case Material::Mud:
      *c = scale({0.13f, 0.09f, 0.06f}, 0.85f + 0.2f * n1 + 0.1f * n3);
      *h = 0.2f + 0.1f * n1;
      break;
    case Material::Clay:
      *c = scale({0.45f, 0.23f, 0.14f}, 0.9f + 0.15f * n1 + 0.05f * n3);
      *h = 0.4f + 0.1f * n2;
      break;
    case Material::ForestFloor: {
      float leaf = cells(u, v, 24, s + 6);
      *c = scale(mix({0.14f, 0.09f, 0.04f}, {0.24f, 0.20f, 0.08f}, std::clamp(leaf * 1.5f, 0.0f, 1.0f)),
                 0.85f + 0.2f * n1);
      *h = 0.4f + 0.3f * leaf;
      break;
    }
    case Material::Ice:
      *c = scale({0.52f, 0.68f, 0.82f}, 0.9f + 0.1f * n1 + 0.05f * n3);
      *h = 0.5f;
      break;
    default:
      *c = {0.5f, 0.0f, 0.5f};
      *h = 0.5f;
  }
}

// Linear albedo and blend height of material m at tile coordinates (u, v).
void shade(MaterialId m, float u, float v, Rgb* c, float* h) {
  uint32_t s = 1000u + m * 97u;
  MaterialNoise n{s, fbm(u, v, 4, 5, s), fbm(u, v, 16, 3, s + 1), fbm(u, v, 64, 2, s + 2)};
  if (!shadeStone(m, u, v, n, c, h)) shadeGround(m, u, v, n, c, h);
}

uint8_t toSrgb8(float linear) {
  float x = std::clamp(linear, 0.0f, 1.0f);
  float s = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(s * 255.0f));
}

float fromSrgb8(uint8_t v) {
  float s = float(v) / 255.0f;
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

Image8 layerImage(const TextureArray& t, int layer) {
  size_t bytes = size_t(t.size) * size_t(t.size) * 4;
  Image8 im{t.size, t.size, 4, {}};
  im.pixels.assign(t.mips[0].begin() + long(size_t(layer) * bytes),
                   t.mips[0].begin() + long(size_t(layer + 1) * bytes));
  return im;
}

std::vector<glm::vec3> meanAlbedo(const TextureArray& t) {
  std::vector<glm::vec3> out;
  for (int layer = 0; layer < t.layers; ++layer) {
    const uint8_t* p = t.mips.back().data() + size_t(layer) * 4;
    out.push_back({fromSrgb8(p[0]), fromSrgb8(p[1]), fromSrgb8(p[2])});
  }
  return out;
}

float materialTiling(MaterialId m) {
  switch (Material(m)) {
    case Material::Rock:
    case Material::Granite:
    case Material::Sandstone:
    case Material::Basalt:
      return 9.0f;
    case Material::Snow:
    case Material::Ice:
      return 12.0f;
    case Material::Gravel:
    case Material::Pebbles:
      return 3.0f;
    default:
      return 5.0f;
  }
}

TextureArray makeTerrainTextures(int size) {
  assert(size >= 8 && (size & (size - 1)) == 0);
  TextureArray t;
  t.size = size;
  t.layers = kMaterialCount;
  t.mipLevels = int(std::log2(size)) + 1;
  t.mips.resize(size_t(t.mipLevels));
  t.mips[0].resize(size_t(size) * size_t(size) * 4 * size_t(t.layers));
  tbb::parallel_for(0, t.layers * size, [&](int row) {
    int layer = row / size, y = row % size;
    uint8_t* out = t.mips[0].data() + (size_t(layer) * size * size + size_t(y) * size) * 4;
    for (int x = 0; x < size; ++x) {
      Rgb c;
      float h;
      shade(MaterialId(layer), (float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size), &c, &h);
      out[4 * x + 0] = toSrgb8(c.r);
      out[4 * x + 1] = toSrgb8(c.g);
      out[4 * x + 2] = toSrgb8(c.b);
      out[4 * x + 3] = uint8_t(std::lround(std::clamp(h, 0.0f, 1.0f) * 255.0f));
    }
  });
  // Mips: 2x2 box filter, averaging colour in linear space.
  std::array<float, 256> lin;
  for (int i = 0; i < 256; ++i) lin[size_t(i)] = fromSrgb8(uint8_t(i));
  for (int level = 1; level < t.mipLevels; ++level) {
    int s = size >> level, ps = s * 2;
    const auto& prev = t.mips[size_t(level - 1)];
    auto& cur = t.mips[size_t(level)];
    cur.resize(size_t(s) * s * 4 * size_t(t.layers));
    for (int layer = 0; layer < t.layers; ++layer)
      for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) {
          const uint8_t* p = prev.data() + (size_t(layer) * ps * ps) * 4;
          uint8_t* o = cur.data() + (size_t(layer) * s * s + size_t(y) * s + size_t(x)) * 4;
          for (int ch = 0; ch < 4; ++ch) {
            float sum = 0;
            for (int k = 0; k < 4; ++k) {
              uint8_t v = p[(size_t(2 * y + (k >> 1)) * ps + size_t(2 * x + (k & 1))) * 4 + size_t(ch)];
              sum += ch < 3 ? lin[v] : float(v);
            }
            o[ch] = ch < 3 ? toSrgb8(sum / 4) : uint8_t(std::lround(sum / 4));
          }
        }
  }
  return t;
}

}  // namespace oe::render
