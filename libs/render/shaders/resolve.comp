#version 450
// The compute rasteriser's samples to the output image: each pixel averages its scale x scale
// samples (supersampling), with the sky where nothing was drawn, and is stored sRGB-encoded in
// the target's channel order (the renderer copies it into the target).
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
layout(set = 2, binding = 9, rgba8) uniform writeonly image2D outputImage;
layout(push_constant) uniform RasterPush {
  uvec4 size;   // x, y: sample image size; z: 1 to store blue first (BGRA targets)
  vec4 params;  // w: samples per pixel along each axis
  uvec4 range;  // unused here
} rp;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy), extent = imageSize(outputImage);
  if (p.x >= extent.x || p.y >= extent.y) return;
  int s = int(rp.params.w);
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
