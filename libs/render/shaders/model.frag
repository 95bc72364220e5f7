#version 450
#include "frame.glsl"
#include "instance.glsl"

layout(constant_id = 0) const int kCheapSampling = 0;
// 1 when the pass is multisampled: cutout edges go through alpha-to-coverage instead of a hard test.
layout(constant_id = 1) const int kAlphaToCoverage = 0;

#include "lighting.glsl"
#include "model_shading.glsl"

layout(set = 1, binding = 0) uniform sampler2DArray modelTextures;

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) flat in vec3 inInstance;
layout(location = 4) flat in float inLayer;

layout(location = 0) out vec4 outColor;

void main() {
  vec4 tex = texture(modelTextures, vec3(inUv, inLayer));
  float alpha = 1.0;
  if (hasFlag(kCutout)) {
    if (kAlphaToCoverage == 1 && !hasFlag(kShadowPass | kUnlit)) {
      // Sharpened alpha (Golus): a crisp edge a pixel wide, then coverage antialiases it.
      alpha = clamp((tex.a - 0.5) / max(fwidth(tex.a), 1e-4) + 0.5, 0.0, 1.0);
      if (alpha <= 0.0) discard;
    } else if (tex.a < 0.5) {
      discard;
    }
  }
  // Dithered cross-fade towards the impostor: this level thins out as the impostor fills in.
  if (!hasFlag(kShadowPass)) {
    float b = bayer4(gl_FragCoord.xy);
    if (b < fadeAmount(inInstance)) discard;
    if (hasFlag(kFadeIn) && b >= fadeInAmount(inInstance)) discard;  // the nearer level still shows
  }
  if (hasFlag(kShadowPass)) {
    outColor = vec4(0.0);
    return;
  }
  vec3 albedo = tex.rgb;
  vec3 n = normalize(inNormal);
  if (!gl_FrontFacing) n = -n;  // cards are double-sided
  if (hasFlag(kUnlit)) {
    // Impostor capture: albedo plus a coarse normal in alpha-free form (lit again when drawn).
    outColor = vec4(albedo, 1.0);
    return;
  }
  outColor = vec4(modelColor(albedo, inWorld, n, hasFlag(kCutout)), alpha);
}
