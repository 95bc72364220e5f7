// Lit, fogged and tone-mapped colour of models, billboards and impostors, shared by the raster
// pipelines (model.frag, billboard.frag) and the compute rasteriser. Needs lighting.glsl.

// A mesh part: n is the unit normal facing the viewer; leaves (cutout) pass some light through,
// a wrapped diffuse term instead of a hard terminator.
vec3 modelColor(vec3 albedo, vec3 world, vec3 n, bool cutout) {
  float ndl = dot(n, frame.sunDir.xyz);
  ndl = cutout ? clamp(ndl * 0.6 + 0.4, 0.0, 1.0) : max(ndl, 0.0);
  float shadow = ndl > 0.0 ? shadowFactor(world, n) : 0.0;
  vec3 ambient = mix(frame.groundColor.rgb, frame.skyZenith.rgb, n.y * 0.5 + 0.5) * 0.55;
  ambient *= mix(0.35, 1.0, skyOpenness(world, n));
  return fogAndTonemap(albedo * (frame.sunColor.rgb * ndl * shadow + ambient), world);
}

// A camera-facing billboard (grass, flowers: tinted per instance) or a tree's impostor.
vec3 billboardColor(vec3 albedo, vec3 world, vec3 n, bool impostor, float tint) {
  float ndl = clamp(dot(n, frame.sunDir.xyz) * 0.6 + 0.4, 0.0, 1.0);
  float shadow = shadowFactor(world + vec3(0.0, 0.3, 0.0), vec3(0.0, 1.0, 0.0));
  vec3 ambient = mix(frame.groundColor.rgb, frame.skyZenith.rgb, n.y * 0.5 + 0.5) * 0.55;
  // Billboards stand in the open (or are far away): the sky term would cost four more taps.
  if (!impostor) ambient *= mix(0.35, 1.0, skyOpenness(world, vec3(0.0, 1.0, 0.0)));
  vec3 color = albedo * (impostor ? 1.0 : tint) * (frame.sunColor.rgb * ndl * shadow + ambient);
  return fogAndTonemap(color, world);
}
