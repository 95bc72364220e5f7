#version 450
// Shades the frame the passes drew and resolves it into the output image. Each pixel's scale x
// scale samples hold the ids of the fragments that won them (a visibility buffer); each distinct
// fragment is shaded once, at the first of its samples, and weighted by its share of the samples
// (as multisampling shades once per triangle a pixel), with the sky where nothing was drawn. The
// result is stored sRGB-encoded in the target's channel order (the renderer copies it there).
#include "raster.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 2, binding = 10, rgba8) uniform writeonly image2D outputImage;

const int kMaxSamples = 16;  // scale 4

uint fragmentAt(uint index) {
#ifdef OE_ATOMIC64
  return idAt(index);
#else
  return colourBuffer[index];  // the id pass stored it
#endif
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy), extent = imageSize(outputImage);
  if (p.x >= extent.x || p.y >= extent.y) return;
  int s = int(rp.params.w), samples = s * s;
  ivec2 base = p * s;
  uint ids[kMaxSamples];
  int skySamples = 0;
  for (int k = 0; k < samples; ++k) {
    uint i = uint(base.y + k / s) * rp.size.x + uint(base.x + k % s);
    bool empty = depthAt(i) == kEmptyDepth;
    ids[k] = empty ? 0xFFFFFFFFu : fragmentAt(i);
    if (empty || (ids[k] >> 9u) >= rp.size.w) ids[k] = 0xFFFFFFFFu, ++skySamples;
  }
  vec3 sum = vec3(0.0);
  for (int k = 0; k < samples; ++k) {
    uint id = ids[k];
    if (id == 0xFFFFFFFFu) continue;
    int weight = 0;
    for (int j = k; j < samples; ++j)
      if (ids[j] == id) ++weight, ids[j] = j == k ? id : 0xFFFFFFFFu;
    Tri t = setupTriangle(id >> 9u, (id >> 1u) & 0xFFu);
    Edges e = setupEdges(t, int(id & 1u));
    sum += float(weight) * clamp(shadePixel(t, e, base + ivec2(k % s, k / s)), 0.0, 1.0);
  }
  if (skySamples > 0) sum += float(skySamples) * skyPixel((vec2(p) + 0.5) / vec2(extent) * 2.0 - 1.0);
  vec3 c = srgbEncode(clamp(sum / float(samples), 0.0, 1.0));
  imageStore(outputImage, p, vec4(rp.size.z == 1u ? c.bgr : c.rgb, 1.0));
}
