#version 450
// The compute rasteriser's image to the target: each pixel averages its scale x scale samples
// (supersampling), with the sky where nothing was drawn.
#include "frame.glsl"

layout(set = 2, binding = 5, std430) readonly buffer Depth { uint depthBuffer[]; };
layout(set = 2, binding = 6, std430) readonly buffer Colour { uint colourBuffer[]; };
layout(push_constant) uniform RasterPush {
  uvec4 size;
  vec4 params;  // w: samples per pixel along each axis
} rp;

layout(location = 0) in vec2 inNdc;
layout(location = 0) out vec4 outColor;

vec3 srgbDecode(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

void main() {
  int s = int(rp.params.w);
  ivec2 base = ivec2(gl_FragCoord.xy) * s;
  vec3 sum = vec3(0.0);
  int skySamples = 0;
  for (int y = 0; y < s; ++y)
    for (int x = 0; x < s; ++x) {
      uint i = uint(base.y + y) * rp.size.x + uint(base.x + x);
      if (depthBuffer[i] == 0xFFFFFFFFu)
        ++skySamples;
      else
        sum += srgbDecode(unpackUnorm4x8(colourBuffer[i]).rgb);
    }
  if (skySamples > 0) sum += float(skySamples) * skyPixel(inNdc);
  outColor = vec4(sum / float(s * s), 1.0);
}
