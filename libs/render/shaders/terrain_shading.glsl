// Terrain surface colour shared by the raster pipeline (terrain.frag) and the compute rasteriser.
// The includer declares kCheapSampling, includes frame.glsl and lighting.glsl, and defines
// MATERIAL_TEXEL(uv, layer): a sample of the material array (implicit or explicit level of detail).

// The projection along the axis the surface faces most: one sample, no stretching beyond 55 degrees.
vec4 dominantPlanar(uint layer, vec3 p, vec3 n) {
  float s = 1.0 / frame.materialScale[layer].x;
  vec3 a = abs(n);
  vec2 uv = a.x > a.y && a.x > a.z ? p.zy : (a.y > a.z ? p.xz : p.xy);
  return MATERIAL_TEXEL(uv * s, layer);
}

// Tri-planar sample of one material layer: three projections blended by the normal, so steep
// walls and cave ceilings are not stretched.
vec4 triplanar(uint layer, vec3 p, vec3 blend) {
  // Projections with a negligible weight are skipped: most surfaces need one or two samples.
  float s = 1.0 / frame.materialScale[layer].x;
  vec4 c = vec4(0.0);
  if (blend.x > 0.02) c += blend.x * MATERIAL_TEXEL(p.zy * s, layer);
  if (blend.y > 0.02) c += blend.y * MATERIAL_TEXEL(p.xz * s, layer);
  if (blend.z > 0.02) c += blend.z * MATERIAL_TEXEL(p.xy * s, layer);
  return c;
}

// The display colour (tone mapped, with the brush ring) of the terrain at `world` with unit normal
// n, given its two strongest materials m1 and m2 and their weights, and the share of the ambient
// light that reaches it (the mesh's ambient occlusion, 0..1).
vec3 terrainColor(vec3 world, vec3 n, uint m1, float w1, uint m2, float w2, float occlusion) {
  vec3 blend = n * n;
  blend *= blend;  // |n|^4
  blend /= blend.x + blend.y + blend.z;
  blend = max(blend - 0.02, 0.0);
  blend /= blend.x + blend.y + blend.z;
  // Height-aware blending: a material's weight is raised where its texture is locally higher
  // (alpha), then sharpened, which breaks up the straight triangle edges of the weights.
  vec4 t1, t2;
  if (kCheapSampling == 1) {
    t1 = dominantPlanar(m1, world, n);
    t2 = vec4(frame.materialAverage[m2].rgb, 0.5);
  } else {
    t1 = triplanar(m1, world, blend);
    t2 = w2 > 0.002 ? triplanar(m2, world, blend) : t1;
  }
  float k1 = w1 * (0.35 + t1.a), k2 = max(w2, 0.0) * (0.35 + t2.a);
  k1 *= k1, k1 *= k1, k2 *= k2, k2 *= k2;
  vec3 albedo = (t1.rgb * k1 + t2.rgb * k2) / max(k1 + k2, 1e-6);

  vec3 l = frame.sunDir.xyz;
  float ndl = max(dot(n, l), 0.0);
  float shadow = ndl > 0.0 ? shadowFactor(world, n) : 0.0;
  vec3 ambient = mix(frame.groundColor.rgb, frame.skyZenith.rgb, n.y * 0.5 + 0.5) * 0.55;
  // The occlusion takes at most three quarters: a chamber deep in the rock stays faintly visible
  // to whoever edits it.
  ambient *= mix(0.3, 1.0, skyOpenness(world, n)) * mix(0.25, 1.0, occlusion);
  vec3 color = fogAndTonemap(albedo * (frame.sunColor.rgb * ndl * shadow + ambient), world);

  // Brush footprint: a ring where the brush sphere meets the surface, in a fixed display colour.
  if (frame.brush.w > 0.0) {
    float d = length(world - frame.brush.xyz);
    float width = frame.brushColor.a + 0.003 * length(world - frame.cameraPos.xyz);
    float ring = 1.0 - smoothstep(0.0, width, abs(d - frame.brush.w));
    float inside = d < frame.brush.w ? 0.15 : 0.0;
    color = mix(color, frame.brushColor.rgb, clamp(ring + inside, 0.0, 1.0));
  }
  return color;
}
