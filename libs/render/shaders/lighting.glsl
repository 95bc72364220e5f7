// Sun shadows and sky openness shared by the terrain and model passes. The includer declares
// the constant kCheapSampling first.
layout(set = 0, binding = 2) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = 3) uniform sampler2DShadow skyMap;

float shadowFactor(vec3 p, vec3 n) {
  if (frame.sunDir.w < 0.5) return 1.0;
  vec4 l = frame.lightViewProj * vec4(p + n * frame.shadowParams.y, 1.0);
  vec3 uvz = l.xyz / l.w;
  vec2 uv = uvz.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  // Four bilinear comparison taps (each already a 2x2 percentage-closer filter).
  if (kCheapSampling == 1) return texture(shadowMap, vec3(uv, uvz.z));  // one bilinear comparison tap
  float t = frame.shadowParams.x, sum = 0.0;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) sum += texture(shadowMap, vec3(uv + (vec2(x, y) - 0.5) * t, uvz.z));
  return sum * 0.25;
}

// How open the point is to the sky: 0 under a roof (a cave, an overhang), 1 in the open. Compares
// the point, lifted a little along its normal, with the topmost surface seen from straight above.
float skyOpenness(vec3 p, vec3 n) {
  vec4 l = frame.skyViewProj * vec4(p + n * 1.2 + vec3(0.0, 0.6, 0.0), 1.0);
  vec3 uvz = l.xyz / l.w;
  vec2 uv = uvz.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  if (kCheapSampling == 1) return texture(skyMap, vec3(uv, uvz.z));
  float t = 8.0 * frame.shadowParams.w, sum = 0.0;  // taps about 2 voxels apart: a soft edge
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) sum += texture(skyMap, vec3(uv + (vec2(x, y) - 0.5) * t, uvz.z));
  return sum * 0.25;
}

// Distance fog towards the horizon's haze in the view direction (aerial perspective matching the
// sky), then tone mapping.
vec3 fogAndTonemap(vec3 color, vec3 world) {
  vec3 toFrag = world - frame.cameraPos.xyz;
  float dist = length(toFrag);
  float fogAmount = 1.0 - exp(-fogDepth(frame.cameraPos.xyz, world));
  return tonemapAces(mix(color, hazeColor(toFrag / max(dist, 1e-4)), fogAmount));
}

// An ordered 4x4 Bayer threshold in (0, 1) for dithered fades between levels of detail.
float bayer4(vec2 fragCoord) {
  // Bit-interleaved form of the 4x4 Bayer matrix: no local array (which GPUs may spill to memory).
  uvec2 p = uvec2(fragCoord) & 3u;
  uint x = p.x ^ p.y;
  uint v = ((x & 1u) << 3u) | ((p.y & 1u) << 2u) | ((x & 2u) >> 0u) | ((p.y & 2u) >> 1u);
  return (float(v) + 0.5) / 16.0;
}
