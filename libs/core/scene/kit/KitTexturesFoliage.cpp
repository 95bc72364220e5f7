// Cutout textures: leaf clusters, needle sprays, birch leaves, grass blades, flowers. Shapes are
// drawn back to front on a transparent canvas; earlier (deeper) ones are a little darker, which
// reads as self-shadowing within the cluster.
#include <cmath>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitCanvas.h"
#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextureSynth.h"
#include "core/scene/kit/KitTextures.h"

namespace oe::kit {
namespace {

constexpr int S = kKitTextureSize;

glm::vec2 rotate2(glm::vec2 v, float a) {
  float c = kcos(a), s = ksin(a);
  return {v.x * c - v.y * s, v.x * s + v.y * c};
}

bool insideMargin(glm::vec2 p, float m) {
  return p.x >= m && p.y >= m && p.x <= S - m && p.y <= S - m;
}

// A leaf's colour: lighter towards the tip, a pale midrib, one half in the shade of the fold.
ShapeColour leafColour(glm::vec3 base, float depth) {
  return [base, depth](float along, float across) {
    glm::vec3 c = base * (0.82f + 0.26f * along) * depth;
    if (std::fabs(across) < 0.07f && along < 0.9f) c = glm::mix(c, glm::vec3(0.55f, 0.66f, 0.32f), 0.18f);
    if (across < 0.0f) c *= 0.88f;
    return c;
  };
}

ShapeColour flat(glm::vec3 c) {
  return [c](float, float) { return c; };
}

ShapeColour twigColour(glm::vec3 c) {
  return [c](float, float across) { return c * (1.05f - 0.3f * std::fabs(across)); };
}

void drawPath(Canvas& c, const std::vector<glm::vec2>& pts, float r0, float r1, const ShapeColour& col) {
  std::vector<float> r(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) r[i] = lerpf(r0, r1, float(i) / float(pts.size() - 1));
  drawStroke(c, pts, r, col);
}

glm::vec2 along(const std::vector<glm::vec2>& pts, float t, glm::vec2* tangent) {
  float f = t * float(pts.size() - 1);
  size_t i = std::min(size_t(f), pts.size() - 2);
  float k = f - float(i);
  if (tangent) *tangent = glm::normalize(pts[i + 1] - pts[i]);
  return glm::mix(pts[i], pts[i + 1], k);
}

struct LeafSpec {
  glm::vec2 base, tip;
  float halfWidth;
  glm::vec3 colour;
};

// Twigs with leaves: a main twig from the bottom centre and alternating side twigs, leaves along
// all of them and one at each tip. Shared by the broadleaf and birch textures.
struct ClusterStyle {
  uint64_t seed;
  int sideTwigs;
  float leafLength, leafLengthJitter, leafWidth, spacing;
  glm::vec3 leafLo, leafHi, twig;
  float twigRadius;
};

Image8 drawCluster(const ClusterStyle& st) {
  Canvas c(S, S);
  KitRandom rng(st.seed);
  glm::vec2 top(128.0f + rng.symmetric(8.0f), 34.0f);
  std::vector<glm::vec2> main =
      bezier({128.0f, float(S) + 4.0f}, {122.0f + rng.symmetric(8.0f), 150.0f}, top, 24);
  std::vector<std::vector<glm::vec2>> twigs{main};
  for (int i = 0; i < st.sideTwigs; ++i) {
    float t = 0.2f + 0.62f * (float(i) + rng.range(0.1f, 0.9f)) / float(st.sideTwigs);
    glm::vec2 tan;
    glm::vec2 p = along(main, t, &tan);
    float side = (i % 2 == 0) ? 1.0f : -1.0f;
    float len = rng.range(52.0f, 80.0f) * (1.1f - 0.45f * t);
    glm::vec2 dir = rotate2(tan, side * rng.range(0.65f, 1.05f));
    glm::vec2 end = p + dir * len;
    glm::vec2 mid = p + dir * (0.55f * len) + glm::vec2(0.0f, -0.12f * len);  // curving upwards
    twigs.push_back(bezier(p, mid, end, 10));
  }
  // Twigs first (they lie behind the leaves), main twig thickest.
  for (size_t k = 0; k < twigs.size(); ++k)
    drawPath(c, twigs[k], k == 0 ? st.twigRadius : st.twigRadius * 0.6f, st.twigRadius * 0.35f,
             twigColour(st.twig));
  std::vector<LeafSpec> leaves;
  for (size_t k = 0; k < twigs.size(); ++k) {
    const auto& tw = twigs[k];
    float len = 0.0f;
    for (size_t i = 1; i < tw.size(); ++i) len += glm::length(tw[i] - tw[i - 1]);
    float start = k == 0 ? 0.25f : 0.15f;
    int n = std::max(1, int(len * (1.0f - start) / st.spacing));
    for (int i = 0; i <= n; ++i) {
      float t = i == n ? 1.0f : start + (1.0f - start) * (float(i) + rng.range(0.0f, 0.5f)) / float(n);
      glm::vec2 tan;
      glm::vec2 p = along(tw, t, &tan);
      float side = ((i + int(k)) % 2 == 0) ? 1.0f : -1.0f;
      float ang = i == n ? rng.symmetric(0.25f) : side * rng.range(0.6f, 1.15f);
      float l = st.leafLength + rng.symmetric(st.leafLengthJitter);
      glm::vec2 base = p + rotate2(tan, ang) * 2.0f;
      glm::vec2 tip = base + rotate2(tan, ang) * l;
      if (!insideMargin(tip, 5.0f) || !insideMargin(base, 5.0f + st.leafWidth * l)) continue;
      float hue = rng.uniform(), shade = rng.range(0.9f, 1.08f);
      glm::vec3 col = glm::mix(st.leafLo, st.leafHi, hue) * shade;
      leaves.push_back({base, tip, st.leafWidth * l, col});
    }
  }
  for (size_t i = 0; i < leaves.size(); ++i) {
    // Shuffle the drawing order a little so no twig is always on top.
    size_t j = i + size_t(rng.next() % uint64_t(std::min<size_t>(4, leaves.size() - i)));
    std::swap(leaves[i], leaves[j]);
  }
  for (size_t i = 0; i < leaves.size(); ++i) {
    const LeafSpec& l = leaves[i];
    float depth = 0.72f + 0.28f * float(i) / float(leaves.size());
    drawLeaf(c, l.base, l.tip, l.halfWidth, leafColour(l.colour, depth));
  }
  return c.toImage();
}

}  // namespace

Image8 synthLeafCluster() {
  return drawCluster({0x1eafc105ull,
                      7,
                      40.0f,
                      8.0f,
                      0.36f,
                      13.0f,
                      {0.20f, 0.40f, 0.10f},
                      {0.37f, 0.56f, 0.16f},
                      {0.30f, 0.22f, 0.13f},
                      3.2f});
}

Image8 synthBirchLeaves() {
  return drawCluster({0xb14c4ull,
                      8,
                      27.0f,
                      5.0f,
                      0.42f,
                      11.0f,
                      {0.42f, 0.60f, 0.18f},
                      {0.62f, 0.74f, 0.27f},
                      {0.26f, 0.15f, 0.11f},
                      2.0f});
}

Image8 synthNeedleSpray() {
  Canvas c(S, S);
  KitRandom rng(0x5eed1e);
  std::vector<glm::vec2> main =
      bezier({-2.0f, 130.0f}, {128.0f, 122.0f + rng.symmetric(4.0f)}, {252.0f, 126.0f}, 24);
  std::vector<std::vector<glm::vec2>> twigs{main};
  // Dense side shoots, each with a few shoots of its own, so the spray is a nearly closed mass.
  const int sideShoots = 12;
  for (int i = 0; i < sideShoots; ++i) {
    float t = 0.06f + 0.072f * float(i) + rng.range(0.0f, 0.025f);
    glm::vec2 tan;
    glm::vec2 p = along(main, t, &tan);
    float side = (i % 2 == 0) ? 1.0f : -1.0f;
    float len = rng.range(78.0f, 100.0f) * (1.0f - 0.5f * t);
    glm::vec2 dir = rotate2(tan, side * rng.range(0.6f, 0.85f));
    glm::vec2 end = p + dir * len;
    std::vector<glm::vec2> shoot = bezier(p, glm::mix(p, end, 0.5f) + rotate2(tan, side * 1.57f) * 3.0f, end, 6);
    twigs.push_back(shoot);
    for (int j = 0; j < 2; ++j) {
      glm::vec2 tan2;
      glm::vec2 q = along(shoot, 0.3f + 0.3f * float(j) + rng.range(0.0f, 0.08f), &tan2);
      float s2 = j == 0 ? -side : side;
      glm::vec2 e2 = q + rotate2(tan2, s2 * rng.range(0.6f, 0.8f)) * (0.45f * len);
      twigs.push_back(bezier(q, glm::mix(q, e2, 0.5f), e2, 4));
    }
  }
  glm::vec3 twig(0.30f, 0.21f, 0.13f);
  for (size_t k = 0; k < twigs.size(); ++k)
    drawPath(c, twigs[k], k == 0 ? 2.4f : 1.3f, 0.7f, twigColour(twig));
  // Needles point forwards (towards the tip), shorter towards the tips of the twigs.
  for (size_t k = 0; k < twigs.size(); ++k) {
    const auto& tw = twigs[k];
    float len = 0.0f;
    for (size_t i = 1; i < tw.size(); ++i) len += glm::length(tw[i] - tw[i - 1]);
    int n = int(len / 1.9f);
    for (int i = 0; i < n; ++i) {
      float t = (float(i) + rng.uniform()) / float(n);
      glm::vec2 tan;
      glm::vec2 p = along(tw, t, &tan);
      for (int side = -1; side <= 1; side += 2) {
        float l = (k == 0 ? lerpf(60.0f, 28.0f, t) : lerpf(30.0f, 15.0f, t)) * rng.range(0.8f, 1.15f);
        glm::vec2 dir = rotate2(tan, float(side) * rng.range(0.7f, 1.2f));
        glm::vec2 a = p + dir * 1.0f, b = p + dir * l;
        if (!insideMargin(b, 3.0f)) continue;
        glm::vec3 col =
            glm::mix(glm::vec3(0.045f, 0.13f, 0.075f), glm::vec3(0.10f, 0.23f, 0.11f), rng.uniform());
        glm::vec3 tipCol = col * 1.35f + glm::vec3(0.02f, 0.04f, 0.02f);
        glm::vec2 pts[2] = {a, b};
        float rad[2] = {1.3f, 0.75f};
        drawStroke(c, pts, rad, [col, tipCol](float s, float) { return glm::mix(col, tipCol, s); });
      }
    }
  }
  return c.toImage();
}

Image8 synthGrassBlades() {
  Canvas c(S, S);
  KitRandom rng(0x96a55ull);
  const int blades = 17;
  for (int i = 0; i < blades; ++i) {
    float x0 = 128.0f + rng.symmetric(52.0f) * (0.4f + 0.6f * float(i % 5) / 4.0f);
    float height = rng.range(130.0f, 225.0f);
    float lean = rng.symmetric(0.55f) + (x0 - 128.0f) * 0.006f;  // outer blades lean outwards
    glm::vec2 base(x0, float(S) + 3.0f);
    glm::vec2 tip = base + glm::vec2(ksin(lean), -kcos(lean)) * height;
    tip.x += lean * height * 0.35f;  // the tip droops further than a straight lean
    tip.x = std::fmin(std::fmax(tip.x, 6.0f), float(S) - 6.0f);
    tip.y = std::fmax(tip.y, 6.0f);
    glm::vec2 mid = glm::mix(base, tip, 0.55f) - glm::vec2(lean * height * 0.2f, 0.0f);
    std::vector<glm::vec2> pts = bezier(base, mid, tip, 14);
    std::vector<float> r(pts.size());
    float w = rng.range(3.2f, 4.8f);
    for (size_t k = 0; k < pts.size(); ++k) r[k] = w * (1.0f - float(k) / float(pts.size() - 1)) + 0.45f;
    bool dry = i % 6 == 3;  // a few straw-coloured blades
    glm::vec3 lo = dry ? glm::vec3(0.30f, 0.34f, 0.12f) : glm::vec3(0.12f, 0.27f, 0.07f);
    glm::vec3 hi =
        dry ? glm::vec3(0.55f, 0.56f, 0.26f) : glm::vec3(0.40f, 0.58f, 0.17f) * rng.range(0.9f, 1.1f);
    float depth = 0.8f + 0.2f * float(i) / float(blades);
    drawStroke(c, pts, r, [=](float s, float across) {
      glm::vec3 col = glm::mix(lo, hi, smooth01(s * 1.2f)) * depth;
      if (across < 0.0f) col *= 0.86f;  // the blade's fold
      return col;
    });
  }
  return c.toImage();
}

Image8 synthFlowers() {
  Canvas c(S, S);
  KitRandom rng(0xf10e4ull);
  glm::vec3 stem(0.20f, 0.38f, 0.12f), leaf(0.22f, 0.42f, 0.13f);
  const int stems = 7;
  struct Head {
    glm::vec2 at;
    int kind;
  };
  std::vector<Head> heads;
  for (int i = 0; i < stems; ++i) {
    float x0 = 70.0f + 116.0f * (float(i) + rng.range(0.2f, 0.8f)) / float(stems);
    glm::vec2 base(x0, float(S) + 3.0f);
    float tx = rng.symmetric(30.0f), ty = rng.range(38.0f, 105.0f);
    glm::vec2 top(x0 + tx, ty);
    top.x = std::fmin(std::fmax(top.x, 40.0f), float(S) - 40.0f);
    std::vector<glm::vec2> pts =
        bezier(base, glm::mix(base, top, 0.5f) + glm::vec2(rng.symmetric(14.0f), 0.0f), top, 12);
    drawPath(c, pts, 2.0f, 1.3f, twigColour(stem));
    for (int k = 0; k < 2; ++k) {  // two narrow leaves low on the stem
      glm::vec2 tan;
      glm::vec2 p = along(pts, rng.range(0.12f, 0.45f), &tan);
      float side = k == 0 ? 1.0f : -1.0f;
      float ang = side * rng.range(0.35f, 0.7f), len = rng.range(34.0f, 50.0f);
      glm::vec2 tip = p + rotate2(tan, ang) * len;
      drawLeaf(c, p, tip, 5.0f, leafColour(leaf * rng.range(0.9f, 1.1f), 0.95f));
    }
    heads.push_back({top, i % 3});
  }
  for (const Head& h : heads) {
    if (h.kind == 0) {  // white daisy: a ring of petals round a yellow centre
      int petals = 11;
      float phase = rng.uniform();
      for (int p = 0; p < petals; ++p) {
        glm::vec2 d = rotate2({1.0f, 0.0f}, kTwoPi * (float(p) + phase) / float(petals));
        drawLeaf(c, h.at + d * 2.0f, h.at + d * 17.0f, 4.2f, [](float s, float) {
          return glm::mix(glm::vec3(0.86f, 0.86f, 0.80f), glm::vec3(0.97f, 0.97f, 0.93f), s);
        });
      }
      drawEllipse(c, h.at, {1.0f, 0.0f}, 5.5f, 5.5f, flat({0.93f, 0.72f, 0.12f}));
    } else if (h.kind == 1) {  // yellow buttercup: five round petals
      for (int p = 0; p < 5; ++p) {
        glm::vec2 d = rotate2({0.0f, -1.0f}, kTwoPi * float(p) / 5.0f);
        drawEllipse(c, h.at + d * 7.0f, d, 7.5f, 6.5f, [](float s, float) {
          return glm::mix(glm::vec3(0.98f, 0.86f, 0.16f), glm::vec3(0.90f, 0.70f, 0.08f), s);
        });
      }
      drawEllipse(c, h.at, {1.0f, 0.0f}, 3.5f, 3.5f, flat({0.75f, 0.55f, 0.1f}));
    } else {  // purple spike: small florets up the stem's top
      for (int p = 0; p < 9; ++p) {
        float t = float(p) / 8.0f;
        glm::vec2 q =
            h.at + glm::vec2((p % 2 == 0 ? -1.0f : 1.0f) * 5.0f * (1.0f - 0.6f * t), 22.0f - 44.0f * t);
        glm::vec3 col = glm::mix(glm::vec3(0.42f, 0.22f, 0.58f), glm::vec3(0.66f, 0.44f, 0.82f), t);
        drawEllipse(c, q, {1.0f, 0.0f}, 6.0f - 2.5f * t, 5.0f - 2.0f * t,
                    [col](float, float b) { return col * (1.0f - 0.15f * b); });
      }
    }
  }
  return c.toImage();
}

}  // namespace oe::kit
