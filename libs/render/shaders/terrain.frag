#version 450
#include "frame.glsl"

// 1 on devices where every texture sample is expensive (CPU drivers run both sides of a branch):
// one sample of the main material along the dominant axis, the second material by its mean colour.
layout(constant_id = 0) const int kCheapSampling = 0;

layout(set = 0, binding = 1) uniform sampler2DArray materials;
#include "lighting.glsl"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inW0;
layout(location = 3) in vec4 inW1;
layout(location = 4) in vec4 inW2;
layout(location = 5) in vec4 inW3;

layout(location = 0) out vec4 outColor;

// Tri-planar sample of one material layer: three projections blended by the normal, so steep
// walls and cave ceilings are not stretched.
// The projection along the axis the surface faces most: one sample, no stretching beyond 55 degrees.
vec4 dominantPlanar(uint layer, vec3 p, vec3 n) {
  float s = 1.0 / frame.materialScale[layer].x;
  vec3 a = abs(n);
  vec2 uv = a.x > a.y && a.x > a.z ? p.zy : (a.y > a.z ? p.xz : p.xy);
  return texture(materials, vec3(uv * s, float(layer)));
}

vec4 triplanar(uint layer, vec3 p, vec3 blend) {
  // Projections with a negligible weight are skipped: most surfaces need one or two samples.
  float s = 1.0 / frame.materialScale[layer].x;
  vec4 c = vec4(0.0);
  if (blend.x > 0.02) c += blend.x * texture(materials, vec3(p.zy * s, float(layer)));
  if (blend.y > 0.02) c += blend.y * texture(materials, vec3(p.xz * s, float(layer)));
  if (blend.z > 0.02) c += blend.z * texture(materials, vec3(p.xy * s, float(layer)));
  return c;
}

void main() {
  vec3 n = normalize(inNormal);
  vec3 blend = n * n;
  blend *= blend;  // |n|^4
  blend /= blend.x + blend.y + blend.z;
  blend = max(blend - 0.02, 0.0);
  blend /= blend.x + blend.y + blend.z;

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
  // Height-aware blending: a material's weight is raised where its texture is locally higher
  // (alpha), then sharpened, which breaks up the straight triangle edges of the weights.
  vec4 t1, t2;
  if (kCheapSampling == 1) {
    t1 = dominantPlanar(m1, inWorld, n);
    t2 = vec4(frame.materialAverage[m2].rgb, 0.5);
  } else {
    t1 = triplanar(m1, inWorld, blend);
    t2 = w2 > 0.002 ? triplanar(m2, inWorld, blend) : t1;
  }
  float k1 = w1 * (0.35 + t1.a), k2 = max(w2, 0.0) * (0.35 + t2.a);
  k1 *= k1, k1 *= k1, k2 *= k2, k2 *= k2;
  vec3 albedo = (t1.rgb * k1 + t2.rgb * k2) / max(k1 + k2, 1e-6);

  vec3 l = frame.sunDir.xyz;
  float ndl = max(dot(n, l), 0.0);
  float shadow = ndl > 0.0 ? shadowFactor(inWorld, n) : 0.0;
  vec3 ambient = mix(frame.groundColor.rgb, frame.skyZenith.rgb, n.y * 0.5 + 0.5) * 0.55;
  ambient *= mix(0.3, 1.0, skyOpenness(inWorld, n));
  vec3 color = albedo * (frame.sunColor.rgb * ndl * shadow + ambient);

  // Distance fog towards the sky colour in the view direction.
  vec3 toFrag = inWorld - frame.cameraPos.xyz;
  float dist = length(toFrag);
  float fogAmount = 1.0 - exp(-dist * frame.fog.x);
  color = mix(color, skyColor(toFrag / max(dist, 1e-4)), fogAmount);


  color = tonemapAces(color);
  // Brush footprint: a ring where the brush sphere meets the surface, in a fixed display colour.
  if (frame.brush.w > 0.0) {
    float d = length(inWorld - frame.brush.xyz);
    float width = frame.brushColor.a + 0.003 * dist;
    float ring = 1.0 - smoothstep(0.0, width, abs(d - frame.brush.w));
    float inside = d < frame.brush.w ? 0.15 : 0.0;
    color = mix(color, frame.brushColor.rgb, clamp(ring + inside, 0.0, 1.0));
  }
  outColor = vec4(color, 1.0);
}
