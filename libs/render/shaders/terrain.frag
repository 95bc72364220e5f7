#version 450
#include "frame.glsl"

layout(set = 0, binding = 1) uniform sampler2DArray materials;
layout(set = 0, binding = 2) uniform sampler2DShadow shadowMap;

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inW0;
layout(location = 3) in vec4 inW1;
layout(location = 4) in vec4 inW2;
layout(location = 5) in vec4 inW3;

layout(location = 0) out vec4 outColor;

// Tri-planar sample of one material layer: three projections blended by the normal, so steep
// walls and cave ceilings are not stretched.
vec4 triplanar(uint layer, vec3 p, vec3 blend) {
  // Projections with a negligible weight are skipped: most surfaces need one or two samples.
  float s = 1.0 / frame.materialScale[layer].x;
  vec4 c = vec4(0.0);
  if (blend.x > 0.02) c += blend.x * texture(materials, vec3(p.zy * s, float(layer)));
  if (blend.y > 0.02) c += blend.y * texture(materials, vec3(p.xz * s, float(layer)));
  if (blend.z > 0.02) c += blend.z * texture(materials, vec3(p.xy * s, float(layer)));
  return c;
}

float shadowFactor(vec3 p, vec3 n) {
  if (frame.sunDir.w < 0.5) return 1.0;
  vec4 l = frame.lightViewProj * vec4(p + n * frame.shadowParams.y, 1.0);
  vec3 uvz = l.xyz / l.w;
  vec2 uv = uvz.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  // Four bilinear comparison taps (each already a 2x2 percentage-closer filter).
  float t = frame.shadowParams.x, sum = 0.0;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) sum += texture(shadowMap, vec3(uv + (vec2(x, y) - 0.5) * t, uvz.z));
  return sum * 0.25;
}

void main() {
  vec3 n = normalize(inNormal);
  vec3 blend = pow(abs(n), vec3(4.0));
  blend /= blend.x + blend.y + blend.z;
  blend = max(blend - 0.02, 0.0);
  blend /= blend.x + blend.y + blend.z;

  // Height-aware blending: a material's weight is raised where its texture is locally higher
  // (alpha), then sharpened, which breaks up the straight triangle edges of the weights. Written
  // without dynamically indexed arrays, which are slow on CPU Vulkan drivers.
  vec3 albedoSum = vec3(0.0);
  float weightSum = 0.0;
  vec4 weights[4] = vec4[4](inW0, inW1, inW2, inW3);
  for (int v = 0; v < 4; ++v) {
    for (int c = 0; c < 4; ++c) {
      float wi = weights[v][c];
      if (wi < 0.002) continue;
      vec4 t = triplanar(uint(v * 4 + c), inWorld, blend);
      float k = wi * (0.35 + t.a);
      k *= k;
      k *= k;
      albedoSum += t.rgb * k;
      weightSum += k;
    }
  }
  vec3 albedo = albedoSum / max(weightSum, 1e-6);

  vec3 l = frame.sunDir.xyz;
  float ndl = max(dot(n, l), 0.0);
  float shadow = ndl > 0.0 ? shadowFactor(inWorld, n) : 0.0;
  vec3 ambient = mix(frame.groundColor.rgb, frame.skyZenith.rgb, n.y * 0.5 + 0.5) * 0.55;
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
