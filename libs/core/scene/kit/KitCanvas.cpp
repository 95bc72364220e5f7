#include "core/scene/kit/KitCanvas.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"

namespace oe::kit {
namespace {

// Calls f(x, y, px) for every texel centre px in the box (x, y wrapped or clipped).
template <class F>
void forBox(Canvas& c, glm::vec2 lo, glm::vec2 hi, F&& f) {
  int x0 = int(std::floor(lo.x)), x1 = int(std::ceil(hi.x)), y0 = int(std::floor(lo.y)),
      y1 = int(std::ceil(hi.y));
  if (!c.wrap)
    x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, c.width - 1),
    y1 = std::min(y1, c.height - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      int wx = ((x % c.width) + c.width) % c.width, wy = ((y % c.height) + c.height) % c.height;
      f(wx, wy, glm::vec2(float(x) + 0.5f, float(y) + 0.5f));
    }
}

}  // namespace

void Canvas::blend(int x, int y, glm::vec3 rgb, float a) {
  if (a <= 0.0f) return;
  glm::vec4& d = at(x, y);
  float outA = a + d.a * (1.0f - a);
  glm::vec3 outRgb = (rgb * a + glm::vec3(d) * (d.a * (1.0f - a))) / outA;
  d = glm::vec4(outRgb, outA);
}

Image8 Canvas::toImage() const {
  Image8 img;
  img.width = width, img.height = height, img.channels = 4;
  img.pixels.resize(size_t(width) * height * 4);
  for (size_t i = 0; i < texels.size(); ++i)
    for (int k = 0; k < 4; ++k) img.pixels[4 * i + k] = uint8_t(clamp01(texels[i][k]) * 255.0f + 0.5f);
  return img;
}

void drawStroke(Canvas& c, std::span<const glm::vec2> p, std::span<const float> r,
                const ShapeColour& colour) {
  if (p.size() < 2) return;
  glm::vec2 lo(1e30f), hi(-1e30f);
  float rmax = 0.0f;
  for (size_t i = 0; i < p.size(); ++i)
    lo = glm::min(lo, p[i]), hi = glm::max(hi, p[i]), rmax = std::max(rmax, r[i]);
  std::vector<float> cum(p.size(), 0.0f);
  for (size_t i = 1; i < p.size(); ++i) cum[i] = cum[i - 1] + glm::length(p[i] - p[i - 1]);
  float total = std::max(cum.back(), 1e-6f);
  forBox(c, lo - glm::vec2(rmax + 1.0f), hi + glm::vec2(rmax + 1.0f), [&](int x, int y, glm::vec2 q) {
    float best = 1e30f, bestAlong = 0.0f, bestAcross = 0.0f;
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      glm::vec2 d = p[i + 1] - p[i];
      float len2 = std::max(glm::dot(d, d), 1e-12f);
      float t = clamp01(glm::dot(q - p[i], d) / len2);
      glm::vec2 off = q - (p[i] + d * t);
      float rad = lerpf(r[i], r[i + 1], t);
      float dist = glm::length(off) - rad;
      if (dist < best) {
        best = dist;
        bestAlong = (cum[i] + t * (cum[i + 1] - cum[i])) / total;
        float side = d.x * off.y - d.y * off.x;
        bestAcross =
            std::clamp(glm::length(off) / std::max(rad, 1e-3f), 0.0f, 1.0f) * (side < 0.0f ? -1.0f : 1.0f);
      }
    }
    float a = clamp01(0.5f - best);
    if (a > 0.0f) c.blend(x, y, colour(bestAlong, bestAcross), a);
  });
}

void drawLeaf(Canvas& c, glm::vec2 base, glm::vec2 tip, float halfWidth, const ShapeColour& colour) {
  glm::vec2 axis = tip - base;
  float len = glm::length(axis);
  if (len < 1e-3f) return;
  glm::vec2 dir = axis / len, perp(-dir.y, dir.x);
  glm::vec2 lo = glm::min(base, tip) - glm::vec2(halfWidth + 1.5f),
            hi = glm::max(base, tip) + glm::vec2(halfWidth + 1.5f);
  forBox(c, lo, hi, [&](int x, int y, glm::vec2 q) {
    float s = glm::dot(q - base, dir) / len, across = glm::dot(q - base, perp);
    float d;
    if (s <= 0.0f) {
      d = glm::length(q - base);
    } else if (s >= 1.0f) {
      d = glm::length(q - tip);
    } else {
      // sqrt(s) (1 - s) peaks at s = 1/3 with 0.385.
      float hw = halfWidth * 2.598f * std::sqrt(s) * (1.0f - s);
      d = std::fabs(across) - hw;
    }
    float a = clamp01(0.5f - d);
    if (a > 0.0f)
      c.blend(x, y, colour(clamp01(s), std::clamp(across / std::max(halfWidth, 1e-3f), -1.0f, 1.0f)), a);
  });
}

void drawEllipse(Canvas& c, glm::vec2 centre, glm::vec2 u, float ru, float rv, const ShapeColour& colour) {
  glm::vec2 v(-u.y, u.x);
  float rm = std::max(ru, rv) + 1.5f;
  forBox(c, centre - glm::vec2(rm), centre + glm::vec2(rm), [&](int x, int y, glm::vec2 q) {
    float a0 = glm::dot(q - centre, u) / ru, b0 = glm::dot(q - centre, v) / rv;
    float k = std::sqrt(a0 * a0 + b0 * b0);
    // Distance to the edge, approximately, in texels.
    float d = (k - 1.0f) * std::min(ru, rv);
    float a = clamp01(0.5f - d);
    if (a > 0.0f) c.blend(x, y, colour(clamp01(0.5f * (a0 + 1.0f)), std::clamp(b0, -1.0f, 1.0f)), a);
  });
}

std::vector<glm::vec2> bezier(glm::vec2 p0, glm::vec2 p1, glm::vec2 p2, int n) {
  std::vector<glm::vec2> out;
  for (int i = 0; i <= n; ++i) {
    float t = float(i) / float(n);
    out.push_back(p0 * ((1 - t) * (1 - t)) + p1 * (2 * t * (1 - t)) + p2 * (t * t));
  }
  return out;
}

}  // namespace oe::kit
