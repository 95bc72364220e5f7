// Per-frame constants shared by every pass (std140). Mirrors FrameUniforms in FrameUniforms.h.
layout(set = 0, binding = 0, std140) uniform Frame {
  mat4 viewProj;
  mat4 lightViewProj;
  mat4 invViewProj;
  mat4 skyViewProj;   // top-down orthographic view of the terrain, for sky occlusion
  vec4 cameraPos;     // xyz
  vec4 sunDir;        // xyz: unit vector towards the sun; w: 1 when shadows are on
  vec4 sunColor;      // rgb, linear
  vec4 skyZenith;     // rgb
  vec4 skyHorizon;    // rgb
  vec4 groundColor;   // rgb, for hemisphere ambient
  vec4 fog;           // x: density per voxel, y: height falloff, z: exposure
  vec4 brush;         // xyz centre, w radius (<= 0: no brush)
  vec4 brushColor;    // rgb, a: ring width in voxels at distance 0
  vec4 shadowParams;  // x: 1 / shadow map size, y: normal offset (voxels), w: 1 / sky map size
  vec4 materialScale[16];    // x: metres per texture repeat
  vec4 materialAverage[16];  // rgb: mean linear albedo of the layer (its last mip)
} frame;

vec3 tonemapAces(vec3 x) {
  // Narkowicz's fit of the ACES filmic curve.
  x *= frame.fog.z;
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 skyColor(vec3 dir) {
  float h = clamp(dir.y, -1.0, 1.0);
  vec3 sky = mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, sqrt(max(h, 0.0)));
  sky = mix(sky, frame.groundColor.rgb * 0.6, smoothstep(0.0, -0.25, h));
  // Sun glow: s^8 and s^64 by squaring (pow is costly on CPU drivers).
  float s = max(dot(dir, frame.sunDir.xyz), 0.0);
  float s8 = s * s;
  s8 *= s8;
  s8 *= s8;
  float s64 = s8 * s8;
  s64 *= s64 * s64;
  sky += frame.sunColor.rgb * (0.35 * s8 + 0.25 * s64);
  return sky;
}

// The tone-mapped sky with the sun disc, seen through a point of the screen (NDC).
vec3 skyPixel(vec2 ndc) {
  vec4 farPoint = frame.invViewProj * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(farPoint.xyz / farPoint.w - frame.cameraPos.xyz);
  vec3 c = skyColor(dir);
  float s = dot(dir, frame.sunDir.xyz);
  c += frame.sunColor.rgb * 6.0 * smoothstep(0.9994, 0.9997, s);  // the sun disc
  return tonemapAces(c);
}

// sRGB transfer functions (the compute rasteriser stores 8-bit sRGB and averages in linear).
vec3 srgbEncode(vec3 c) {
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
vec3 srgbDecode(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}
