// Per-frame constants shared by every pass (std140). Mirrors FrameUniforms in FrameUniforms.h.
layout(set = 0, binding = 0, std140) uniform Frame {
  mat4 viewProj;
  mat4 lightViewProj;
  mat4 invViewProj;
  mat4 skyViewProj;  // top-down orthographic view of the terrain, for sky occlusion
  vec4 cameraPos;    // xyz
  vec4 sunDir;       // xyz: unit vector towards the sun; w: 1 when shadows are on
  vec4 sunColor;     // rgb, linear
  vec4 skyZenith;    // rgb
  vec4 skyHorizon;   // rgb
  vec4 groundColor;  // rgb, for hemisphere ambient
  vec4 skyGlow;      // rgb: added at the horizon towards the sun (warm when it is low)
  vec4 fog;    // x: density per voxel at kFogHeight, y: its falloff per voxel up, z: exposure, w: fog floor
  vec4 brush;  // xyz centre, w radius (<= 0: no brush)
  vec4 brushColor;           // rgb, a: ring width in voxels at distance 0
  vec4 shadowParams;         // x: 1 / shadow map size, y: normal offset (voxels), w: 1 / sky map size
  vec4 materialScale[16];    // x: metres per texture repeat
  vec4 materialAverage[16];  // rgb: mean linear albedo of the layer (its last mip)
}
frame;

vec3 tonemapAces(vec3 x) {
  // Narkowicz's fit of the ACES filmic curve.
  x *= frame.fog.z;
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// The sky above the horizon in direction dir (its height clamped at 0), with the sun's glow. The
// colours come from the sun's elevation (DaylightSky.h): a low sun's warm light tints the horizon,
// most towards the sun and a little all round, fading within a few degrees up.
vec3 daySky(vec3 dir) {
  float up = max(dir.y, 0.0);
  vec3 sky = mix(frame.skyHorizon.rgb, frame.skyZenith.rgb, sqrt(up));
  float band = 1.0 - up;
  band *= band;
  band *= band;
  band *= band;  // (1 - y)^8
  float toward = dot(dir, frame.sunDir.xyz) * 0.5 + 0.5;
  toward *= toward;
  sky += frame.skyGlow.rgb * band * (0.2 + 0.8 * toward * toward);
  // Sun glow: s^8 and s^64 by squaring (pow is costly on CPU drivers).
  float s = max(dot(dir, frame.sunDir.xyz), 0.0);
  float s8 = s * s;
  s8 *= s8;
  s8 *= s8;
  float s64 = s8 * s8;
  s64 *= s64 * s64;
  return sky + frame.sunColor.rgb * (0.35 * s8 + 0.25 * s64);
}

// The haze that distant ground fades into along dir: the sky in that direction, taken at the
// horizon where dir looks down (looking down from high up, not the colour below the horizon).
vec3 hazeColor(vec3 dir) {
  return daySky(normalize(vec3(dir.x, max(dir.y, 0.0), dir.z) + vec3(0.0, 1e-4, 0.0)));
}

// The fog's optical depth along the segment from a to b. Its density is frame.fog.x at
// kFogHeight above the world's fog floor (frame.fog.w) and falls by e every 1 / frame.fog.y of
// height, as air thins: looking down from high up sees through less of it than looking along the
// ground (the integral's closed form, from the segment's lower end; the exponent is clamped, so a
// camera kilometres up or down gives no inf or NaN). The first few hundred metres stay nearly
// clear (the length counts as len^2 / (len + kFogClear)), so near ground keeps its colours and the
// far distance still fades.
const float kFogHeight = 100.0, kFogClear = 300.0;
float fogDepth(vec3 a, vec3 b) {
  float k = frame.fog.y, rise = k * abs(b.y - a.y), len = length(b - a);
  float shape = rise > 1e-3 ? (1.0 - exp(-rise)) / rise : 1.0 - 0.5 * rise;
  float low = min(a.y, b.y) - frame.fog.w - kFogHeight;
  return frame.fog.x * (len * len / (len + kFogClear)) * exp(clamp(-k * low, -80.0, 80.0)) * shape;
}

// The sky seen in direction dir. Below the horizon nothing is drawn there (beyond the world's
// edge): it shows ground far off in the haze, as if a plain at the fog floor went on (at least 10
// voxels below the eye), fogged as the terrain is for the distance the ray travels to it.
vec3 skyColor(vec3 dir) {
  if (dir.y >= 0.0) return daySky(dir);
  float d = max(frame.cameraPos.y - frame.fog.w, 10.0) / max(-dir.y, 1e-4);
  float fogAmount = 1.0 - exp(-fogDepth(frame.cameraPos.xyz, frame.cameraPos.xyz + d * dir));
  return mix(frame.groundColor.rgb * 0.6, hazeColor(dir), fogAmount);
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
