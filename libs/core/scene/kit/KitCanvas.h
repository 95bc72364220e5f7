#pragma once
// A small float RGBA canvas with anti-aliased shapes, for synthesising the kit's textures.
// Colours are straight (not premultiplied) sRGB values in [0, 1]; y runs down like image rows.
// Edges are soft over about one texel; inside a shape alpha is 1.
#include <functional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/image/Image.h"

namespace oe::kit {

// Colour of a shape's texel from its place in the shape: `along` 0 (base) to 1 (tip), `across`
// -1 to 1 from one edge to the other.
using ShapeColour = std::function<glm::vec3(float along, float across)>;

struct Canvas {
  int width = 0, height = 0;
  std::vector<glm::vec4> texels;
  // wrap: shapes that cross an edge continue on the opposite one (tileable textures).
  bool wrap = false;

  Canvas(int w, int h, glm::vec4 fill = glm::vec4(0.0f)) : width(w), height(h), texels(size_t(w) * h, fill) {}
  glm::vec4& at(int x, int y) { return texels[size_t(y) * width + x]; }
  // Straight-alpha "over": paints rgb with coverage a onto what is there.
  void blend(int x, int y, glm::vec3 rgb, float a);
  Image8 toImage() const;  // 4 channels, rounded
};

// A stroke along a polyline, radius (texels) per point, round ends.
void drawStroke(Canvas& c, std::span<const glm::vec2> points, std::span<const float> radii,
                const ShapeColour& colour);
// A leaf from base to tip: rounded base, widest a third of the way, pointed tip.
void drawLeaf(Canvas& c, glm::vec2 base, glm::vec2 tip, float halfWidth, const ShapeColour& colour);
// An ellipse with radii (ru along unit axis u, rv across); `along` runs along u.
void drawEllipse(Canvas& c, glm::vec2 centre, glm::vec2 u, float ru, float rv, const ShapeColour& colour);

// n + 1 points of the quadratic Bezier curve p0, p1, p2.
std::vector<glm::vec2> bezier(glm::vec2 p0, glm::vec2 p1, glm::vec2 p2, int n);

}  // namespace oe::kit
