#version 450
// The compute rasteriser's samples to the output image: each pixel averages its scale x scale
// samples (supersampling), with the sky where nothing was drawn, and is stored sRGB-encoded in
// the target's channel order (the renderer copies it into the target). At one sample a pixel it
// may smooth edges instead (edgeSmoothed): a post-process in the manner of FXAA (T. Lottes, 2009),
// written from its description: find where the luma steps, which way the edge runs and how far it
// goes along the pixel's row or column, and blend the pixel with its neighbour across the edge by
// how far it sits from the middle of that edge.
#include "frame.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

#ifdef OE_ATOMIC64
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
layout(set = 2, binding = 5, std430) readonly buffer Depth { uint64_t depthBuffer[]; };
bool empty(uint i) { return (depthBuffer[i] >> 32u) == 0xFFFFFFFFul; }
#else
layout(set = 2, binding = 5, std430) readonly buffer Depth { uint depthBuffer[]; };
bool empty(uint i) { return depthBuffer[i] == 0xFFFFFFFFu; }
#endif
layout(set = 2, binding = 6, std430) readonly buffer Colour { uint colourBuffer[]; };
layout(set = 2, binding = 10, rgba8) uniform writeonly image2D outputImage;
layout(push_constant) uniform RasterPush {
  uvec4 size;   // x, y: sample image size; z: 1 to store blue first (BGRA targets)
  vec4 params;  // w: samples per pixel along each axis
  uvec4 range;  // x: 1 to smooth edges (one sample a pixel only)
} rp;

vec3 sky;  // this pixel's sky: its neighbours' differs too little to matter

// The sRGB-encoded colour of pixel q (clamped to the image), the sky where nothing was drawn.
vec3 colourAt(ivec2 q) {
  q = clamp(q, ivec2(0), ivec2(rp.size.xy) - 1);
  uint i = uint(q.y) * rp.size.x + uint(q.x);
  return empty(i) ? sky : unpackUnorm4x8(colourBuffer[i]).rgb;
}
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

vec3 smoothedEdge(ivec2 p) {
  vec3 c = colourAt(p);
  float m = luma(c), n = luma(colourAt(p + ivec2(0, -1))), s = luma(colourAt(p + ivec2(0, 1)));
  float w = luma(colourAt(p + ivec2(-1, 0))), e = luma(colourAt(p + ivec2(1, 0)));
  float hi = max(m, max(max(n, s), max(w, e))), lo = min(m, min(min(n, s), min(w, e)));
  float range = hi - lo;
  if (range < max(0.0625, 0.166 * hi)) return c;  // no edge worth smoothing
  float nw = luma(colourAt(p + ivec2(-1, -1))), ne = luma(colourAt(p + ivec2(1, -1)));
  float sw = luma(colourAt(p + ivec2(-1, 1))), se = luma(colourAt(p + ivec2(1, 1)));
  // Does the edge run along the row (luma changes from row to row) or along the column?
  float alongRow = abs(nw - 2.0 * w + sw) + 2.0 * abs(n - 2.0 * m + s) + abs(ne - 2.0 * e + se);
  float alongColumn = abs(nw - 2.0 * n + ne) + 2.0 * abs(w - 2.0 * m + e) + abs(sw - 2.0 * s + se);
  bool row = alongRow >= alongColumn;
  // Across the edge: towards the neighbour with the larger step.
  float before = row ? n : w, after = row ? s : e;
  bool towardsAfter = abs(after - m) >= abs(before - m);
  float other = towardsAfter ? after : before, gradient = abs(other - m);
  ivec2 across = row ? ivec2(0, towardsAfter ? 1 : -1) : ivec2(towardsAfter ? 1 : -1, 0);
  ivec2 along = row ? ivec2(1, 0) : ivec2(0, 1);
  // Walk along the edge both ways until the mean of the two sides stops matching this pixel's.
  float edgeLuma = 0.5 * (m + other), limit = 0.25 * gradient;
  int back = 0, forth = 0;
  float endBack = edgeLuma, endForth = edgeLuma;
  const int kSteps = 10;
  for (int k = 1; k <= kSteps; ++k) {
    ivec2 q = p - k * along;
    endBack = 0.5 * (luma(colourAt(q)) + luma(colourAt(q + across)));
    back = k;
    if (abs(endBack - edgeLuma) >= limit) break;
  }
  for (int k = 1; k <= kSteps; ++k) {
    ivec2 q = p + k * along;
    endForth = 0.5 * (luma(colourAt(q)) + luma(colourAt(q + across)));
    forth = k;
    if (abs(endForth - edgeLuma) >= limit) break;
  }
  // Only the nearer end counts, and only if it ends the way this pixel lies (the edge's staircase
  // step is there); the blend is largest at the end and none at the middle.
  bool nearerBack = back < forth;
  float end = nearerBack ? endBack : endForth;
  float blend = ((m - edgeLuma) < 0.0) != ((end - edgeLuma) < 0.0)
                    ? 0.5 - float(min(back, forth)) / float(back + forth) : 0.0;
  // Pixels thinner than the edge (a lone bright leaf pixel): blend by how far they stand out.
  float lowpass = (2.0 * (n + s + w + e) + nw + ne + sw + se) / 12.0;
  float sub = clamp(abs(lowpass - m) / range, 0.0, 1.0);
  sub = (3.0 - 2.0 * sub) * sub * sub;
  blend = max(blend, 0.75 * sub * sub);
  return mix(c, colourAt(p + across), blend);
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy), extent = imageSize(outputImage);
  if (p.x >= extent.x || p.y >= extent.y) return;
  int s = int(rp.params.w);
  if (s == 1 && rp.range.x == 1u) {
    sky = srgbEncode(skyPixel((vec2(p) + 0.5) / vec2(extent) * 2.0 - 1.0));
    vec3 c = smoothedEdge(p);
    imageStore(outputImage, p, vec4(rp.size.z == 1u ? c.bgr : c.rgb, 1.0));
    return;
  }
  ivec2 base = p * s;
  vec3 sum = vec3(0.0);
  int skySamples = 0;
  for (int y = 0; y < s; ++y)
    for (int x = 0; x < s; ++x) {
      uint i = uint(base.y + y) * rp.size.x + uint(base.x + x);
      if (empty(i))
        ++skySamples;
      else
        sum += srgbDecode(unpackUnorm4x8(colourBuffer[i]).rgb);
    }
  if (skySamples > 0) sum += float(skySamples) * skyPixel((vec2(p) + 0.5) / vec2(extent) * 2.0 - 1.0);
  vec3 c = srgbEncode(clamp(sum / float(s * s), 0.0, 1.0));
  imageStore(outputImage, p, vec4(rp.size.z == 1u ? c.bgr : c.rgb, 1.0));
}
