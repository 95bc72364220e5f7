#pragma once
// Pixel classification and image comparison for render tests.
#include <cstdint>

#include "core/image/Png.h"

namespace oe::test {

struct Rgb8 {
  int r, g, b;
};
inline Rgb8 pixel(const Image8& im, int x, int y) {
  const uint8_t* p = &im.pixels[(size_t(y) * size_t(im.width) + size_t(x)) * size_t(im.channels)];
  return {p[0], p[1], p[2]};
}
bool isSky(Rgb8 c);    // light, blue-dominant
bool isGreen(Rgb8 c);  // grass
bool isGrey(Rgb8 c);   // rock, gravel
bool isRed(Rgb8 c);    // the brush ring

// Fraction of pixels whose largest channel difference exceeds threshold (images of equal size).
double fractionDiffering(const Image8& a, const Image8& b, int threshold);
// Mean absolute difference of the colour channels, in 0..255 (images of equal size).
double meanAbsDifference(const Image8& a, const Image8& b);

}  // namespace oe::test
