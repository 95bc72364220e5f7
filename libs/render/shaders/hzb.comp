#version 450
// The occluders' depth pyramid for raster.glsl's hiddenBehindOccluders: the farthest depth of each
// 8x8-pixel block (level 0, from the depth buffer), then of each 32x32 block (level 1, from level
// 0). Unwritten pixels are the farthest (empty) depth, so nothing behind them is ever hidden.
#include "raster.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

void main() {
  int level = int(rp.range.w);
  uvec2 size = hzbSize(level), p = gl_GlobalInvocationID.xy;
  if (p.x >= size.x || p.y >= size.y) return;
  uint farthest = 0u;
  if (level == 0) {
    uvec2 lo = p * 8u, hi = min(lo + 8u, rp.size.xy);
    for (uint y = lo.y; y < hi.y; ++y)
      for (uint x = lo.x; x < hi.x; ++x) farthest = max(farthest, depthAt(y * rp.size.x + x));
  } else {
    uvec2 fine = hzbSize(0), lo = p * 4u, hi = min(lo + 4u, fine);
    for (uint y = lo.y; y < hi.y; ++y)
      for (uint x = lo.x; x < hi.x; ++x) farthest = max(farthest, hzb[y * fine.x + x]);
  }
  hzb[hzbOffset(level) + p.y * size.x + p.x] = farthest;
}
