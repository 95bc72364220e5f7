// Quaternion rotation and the per-instance leaf-card draw shared by the raster pipelines and the
// compute rasteriser. Mirrors oe::leafCardHash (core/scene/Model.cpp).
// Draw flags (ModelPush::shape.x, flags:: in GpuModels.h).
const uint kCutout = 1u, kUnlit = 2u, kShadowPass = 4u, kFadeOut = 8u, kImpostor = 16u, kFadeIn = 32u;

vec3 rotateByQuat(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

uint leafCardHash(uint seed, uint card) {
  uint h = seed ^ (card * 0x9E3779B9u);
  h = h * 747796405u + 2891336453u;
  h = ((h >> ((h >> 28u) + 4u)) ^ h) * 277803737u;
  return (h >> 22u) ^ h;
}

bool keepLeafCard(uint seed, uint card, float cutoff) {
  if (card == 0u) return true;
  return float(leafCardHash(seed, card) >> 8u) * (1.0 / 16777216.0) >= cutoff;
}


// Per-instance brightness of grass and flowers, so a meadow is not uniform.
float billboardTint(uint seed) { return 0.85 + 0.3 * float(seed & 255u) / 255.0; }
