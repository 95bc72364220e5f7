#version 450
#include "frame.glsl"

// 1 on devices where every texture sample is expensive (CPU drivers run both sides of a branch):
// one sample of the main material along the dominant axis, the second material by its mean colour.
layout(constant_id = 0) const int kCheapSampling = 0;
// 1 for chunks cross-fading between levels of detail (LodFades): the pixels whose ordered-dither
// threshold lies in [fade.x, fade.y) are drawn, the rest discarded.
layout(constant_id = 1) const int kFades = 0;
layout(push_constant) uniform TerrainPush {
  layout(offset = 64) vec4 fade;  // over ModelPush::draw (kTerrainFadeOffset)
} tp;

layout(set = 0, binding = 1) uniform sampler2DArray materials;
#include "lighting.glsl"
#define MATERIAL_TEXEL(uv, layer) texture(materials, vec3(uv, float(layer)))
#include "terrain_shading.glsl"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inW0;
layout(location = 3) in vec4 inW1;
layout(location = 4) in vec4 inW2;
layout(location = 5) in vec4 inW3;
layout(location = 6) in float inAmbient;

layout(location = 0) out vec4 outColor;

void main() {
  if (kFades != 0) {
    float b = bayer4(gl_FragCoord.xy);
    if (b < tp.fade.x || b >= tp.fade.y) discard;
  }
  // The two strongest of the 16 interpolated material weights; only they are sampled.
  vec4 weights[4] = vec4[4](inW0, inW1, inW2, inW3);
  float w1 = -1.0, w2 = -1.0;
  uint m1 = 0u, m2 = 0u;
  for (int v = 0; v < 4; ++v)
    for (int c = 0; c < 4; ++c) {
      float wi = weights[v][c];
      uint idx = uint(v * 4 + c);
      if (wi > w1) {
        w2 = w1, m2 = m1, w1 = wi, m1 = idx;
      } else if (wi > w2) {
        w2 = wi, m2 = idx;
      }
    }
  outColor = vec4(terrainColor(inWorld, normalize(inNormal), m1, w1, m2, w2, inAmbient), 1.0);
}
