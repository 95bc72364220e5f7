#include "ImageChecks.h"

#include <algorithm>
#include <cstdlib>

namespace oe::test {

bool isSky(Rgb8 c) {
  return c.b > 150 && c.b >= c.r + 15 && c.b >= c.g;
}
bool isGreen(Rgb8 c) {
  return c.g > c.r + 8 && c.g > c.b + 8;
}
bool isGrey(Rgb8 c) {
  int mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  return mx - mn < 18 && mx > 40 && !isSky(c);
}
bool isRed(Rgb8 c) {
  return c.r > 150 && c.r > 2 * c.g && c.r > 2 * c.b;
}

double fractionDiffering(const Image8& a, const Image8& b, int threshold) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) return 1.0;
  size_t n = size_t(a.width) * size_t(a.height), diff = 0;
  for (size_t i = 0; i < n; ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(a.pixels[i * size_t(a.channels) + size_t(c)]) -
                               int(b.pixels[i * size_t(b.channels) + size_t(c)])));
    if (d > threshold) ++diff;
  }
  return double(diff) / double(n);
}

double meanAbsDifference(const Image8& a, const Image8& b) {
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      Rgb8 p = pixel(a, x, y), q = pixel(b, x, y);
      sum += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
    }
  return sum / (3.0 * double(a.width) * double(a.height));
}

}  // namespace oe::test
