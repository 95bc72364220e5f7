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
  float s = 1.0 / frame.materialScale[layer].x;
  vec4 x = texture(materials, vec3(p.zy * s, float(layer)));
  vec4 y = texture(materials, vec3(p.xz * s, float(layer)));
  vec4 z = texture(materials, vec3(p.xy * s, float(layer)));
  return x * blend.x + y * blend.y + z * blend.z;
}

float shadowFactor(vec3 p, vec3 n) {
  if (frame.sunDir.w < 0.5) return 1.0;
  vec4 l = frame.lightViewProj * vec4(p + n * frame.shadowParams.y, 1.0);
  vec3 uvz = l.xyz / l.w;
  vec2 uv = uvz.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  float t = frame.shadowParams.x, sum = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) sum += texture(shadowMap, vec3(uv + vec2(x, y) * t, uvz.z));
  return sum / 9.0;
}

void main() {
  vec3 n = normalize(inNormal);
  vec3 blend = pow(abs(n), vec3(4.0));
  blend /= blend.x + blend.y + blend.z;

  float w[16] = float[16](inW0.x, inW0.y, inW0.z, inW0.w, inW1.x, inW1.y, inW1.z, inW1.w,
                          inW2.x, inW2.y, inW2.z, inW2.w, inW3.x, inW3.y, inW3.z, inW3.w);
  // Height-aware blending: where materials meet, the one whose texture is locally higher (alpha)
  // wins, which breaks up the straight triangle edges of the weights.
  vec4 samples[3];
  float weights[3];
  uint count = 0u;
  float best = 0.0;
  for (uint i = 0u; i < 16u && count < 3u; ++i) {
    if (w[i] < 0.002) continue;
    vec4 t = triplanar(i, inWorld, blend);
    samples[count] = t;
    weights[count] = w[i] + t.a * 0.5;
    best = max(best, weights[count]);
    ++count;
  }
  vec3 albedo = vec3(0.0);
  float total = 0.0;
  for (uint i = 0u; i < count; ++i) {
    float k = max(weights[i] - best + 0.25, 0.0);
    albedo += samples[i].rgb * k;
    total += k;
  }
  albedo /= max(total, 1e-4);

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
