#version 450
#include "frame.glsl"
#include "instance.glsl"

layout(constant_id = 0) const int kCheapSampling = 0;
layout(constant_id = 1) const int kAlphaToCoverage = 0;

#include "lighting.glsl"
#include "model_shading.glsl"

layout(set = 1, binding = 0) uniform sampler2DArray modelTextures;
layout(set = 1, binding = 1) uniform sampler2DArray impostors;

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) flat in vec3 inInstance;
layout(location = 4) flat in float inLayer;
layout(location = 5) flat in float inTint;

layout(location = 0) out vec4 outColor;

void main() {
  vec4 tex = hasFlag(kImpostor) ? texture(impostors, vec3(inUv, inLayer)) : texture(modelTextures, vec3(inUv, inLayer));
  float alpha = 1.0;
  // Impostors are alpha-tested even with multisampling: alpha-to-coverage would defer their depth
  // test until after shading, and a distant forest is many layers deep.
  if (kAlphaToCoverage == 1 && !hasFlag(kShadowPass | kImpostor)) {
    alpha = clamp((tex.a - 0.5) / max(fwidth(tex.a), 1e-4) + 0.5, 0.0, 1.0);
    if (alpha <= 0.0) discard;
  } else if (tex.a < 0.5) {
    discard;
  }
  if (!hasFlag(kShadowPass)) {
    float f = fadeAmount(inInstance);
    // Impostors fill in across the band; grass and flowers thin out beyond theirs.
    bool hide = hasFlag(kFadeOut) ? bayer4(gl_FragCoord.xy) < f : bayer4(gl_FragCoord.xy) >= f;
    if (hide) discard;
  }
  if (hasFlag(kShadowPass)) {
    outColor = vec4(0.0);
    return;
  }
  outColor = vec4(billboardColor(tex.rgb, inWorld, normalize(inNormal), hasFlag(kImpostor), inTint), alpha);
}
