#include "core/image/AlphaMips.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace oe {
namespace {

// Coverage count of quantised alpha values scaled by s.
size_t coveredTexels(const std::vector<float>& alpha, float scale, float alphaRef) {
  size_t n = 0;
  for (float a : alpha) {
    float q = std::floor(std::min(a * scale, 1.0f) * 255.0f + 0.5f);
    n += q > alphaRef * 255.0f;
  }
  return n;
}

}  // namespace

void dilateTransparentTexels(Image8& img) {
  if (img.channels != 4) return;
  int w = img.width, h = img.height;
  std::vector<uint8_t> filled(size_t(w) * h, 0);
  std::vector<int> frontier, next;
  // Soft-edge texels too take the colour of the opaque ones next to them: drawn with antialiasing
  // over the empty canvas, their colour is mixed with it, which alpha-to-coverage would show as
  // a pale outline around every card.
  for (int i = 0; i < w * h; ++i) filled[size_t(i)] = img.pixels[size_t(i) * 4 + 3] >= 250;
  // The first ring: transparent texels next to a filled one.
  auto ringOf = [&](const std::vector<int>* from) {
    std::vector<int> ring;
    std::vector<uint8_t> queued(size_t(w) * h, 0);
    auto consider = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= w || y >= h) return;
      int j = y * w + x;
      if (!filled[size_t(j)] && !queued[size_t(j)]) queued[size_t(j)] = 1, ring.push_back(j);
    };
    if (from) {
      for (int i : *from)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) consider(i % w + dx, i / w + dy);
    } else {
      for (int i = 0; i < w * h; ++i)
        if (filled[size_t(i)])
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) consider(i % w + dx, i / w + dy);
    }
    std::sort(ring.begin(), ring.end());  // a fixed order: results do not depend on discovery
    return ring;
  };
  frontier = ringOf(nullptr);
  while (!frontier.empty()) {
    std::vector<std::array<uint8_t, 3>> colours(frontier.size());
    for (size_t k = 0; k < frontier.size(); ++k) {
      int x = frontier[k] % w, y = frontier[k] / w;
      int sum[3] = {0, 0, 0}, n = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h || !filled[size_t(ny * w + nx)]) continue;
          for (int c = 0; c < 3; ++c) sum[c] += img.pixels[size_t(ny * w + nx) * 4 + c];
          ++n;
        }
      for (int c = 0; c < 3; ++c) colours[k][size_t(c)] = uint8_t((sum[c] + n / 2) / n);
    }
    for (size_t k = 0; k < frontier.size(); ++k) {
      for (int c = 0; c < 3; ++c) img.pixels[size_t(frontier[k]) * 4 + size_t(c)] = colours[k][size_t(c)];
      filled[size_t(frontier[k])] = 1;
    }
    next = ringOf(&frontier);
    frontier.swap(next);
  }
}

float alphaCoverage(const Image8& img, float alphaRef) {
  if (img.channels != 4 || img.width * img.height == 0) return 1.0f;
  size_t n = 0, total = size_t(img.width) * img.height;
  for (size_t i = 0; i < total; ++i) n += float(img.pixels[i * 4 + 3]) > alphaRef * 255.0f;
  return float(n) / float(total);
}

std::vector<Image8> buildCoverageMips(const Image8& level0, float alphaRef) {
  std::vector<Image8> mips{level0};
  int ch = level0.channels;
  if (level0.width <= 0 || level0.height <= 0 || ch <= 0) return mips;
  bool rgba = ch == 4;
  float target = rgba ? alphaCoverage(level0, alphaRef) : 0.0f;
  // Filter from unscaled float levels, so the coverage scaling does not compound down the chain.
  int w = level0.width, h = level0.height;
  std::vector<float> cur(level0.pixels.begin(), level0.pixels.end());
  for (float& f : cur) f /= 255.0f;
  while (w > 1 || h > 1) {
    int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
    std::vector<float> nxt(size_t(nw) * nh * ch);
    for (int y = 0; y < nh; ++y)
      for (int x = 0; x < nw; ++x) {
        float acc[4] = {0, 0, 0, 0}, plain[4] = {0, 0, 0, 0}, wsum = 0.0f;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            int sx = std::min(2 * x + dx, w - 1), sy = std::min(2 * y + dy, h - 1);
            const float* s = &cur[(size_t(sy) * w + sx) * ch];
            float a = rgba ? s[3] : 1.0f;
            for (int c = 0; c < ch; ++c) acc[c] += s[c] * a, plain[c] += s[c];
            wsum += a;
          }
        float* d = &nxt[(size_t(y) * nw + x) * ch];
        for (int c = 0; c < ch; ++c) d[c] = wsum > 0.0f ? acc[c] / wsum : plain[c] * 0.25f;
        if (rgba) d[3] = plain[3] * 0.25f;
      }
    w = nw, h = nh, cur.swap(nxt);

    float scale = 1.0f;
    if (rgba) {
      std::vector<float> alpha(size_t(w) * h);
      for (size_t i = 0; i < alpha.size(); ++i) alpha[i] = cur[i * 4 + 3];
      size_t want = size_t(std::floor(target * float(alpha.size()) + 0.5f));
      // Coverage grows with the scale: bisect for the smallest scale reaching the wanted count, then
      // keep whichever of it and the largest scale below it is closer.
      float lo = 0.0f, hi = 1.0f;
      while (coveredTexels(alpha, hi, alphaRef) < want && hi < 1e6f) hi *= 2.0f;
      for (int it = 0; it < 32; ++it) {
        float mid = 0.5f * (lo + hi);
        (coveredTexels(alpha, mid, alphaRef) >= want ? hi : lo) = mid;
      }
      long nHi = long(coveredTexels(alpha, hi, alphaRef)), nLo = long(coveredTexels(alpha, lo, alphaRef));
      scale = std::labs(nHi - long(want)) <= std::labs(long(want) - nLo) ? hi : lo;
    }
    Image8 img;
    img.width = w, img.height = h, img.channels = ch;
    img.pixels.resize(cur.size());
    for (size_t i = 0; i < cur.size(); ++i) {
      float v = cur[i];
      if (rgba && i % 4 == 3) v = std::min(v * scale, 1.0f);
      img.pixels[i] = uint8_t(std::floor(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f));
    }
    mips.push_back(std::move(img));
  }
  return mips;
}

}  // namespace oe
