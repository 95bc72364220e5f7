// One corner of a camera-facing quad, shared by billboard.vert and the compute rasteriser: grass
// tufts and flowers, and the impostors of distant trees (which pick the captured view nearest the
// direction they are seen from). Needs instance_math.glsl.
struct BillboardCorner {
  vec3 world;
  vec3 normal;  // lit as a rounded shape leaning towards the viewer: brighter towards the top
  vec2 uv;
  float layer;
};

// c: the corner, (0,0) bottom left to (1,1) top right; toViewer: from the base towards the viewer
// (or the sun); size: width and height in metres; views > 0: an impostor with that many views
// from layer `layer` on.
BillboardCorner billboardCorner(vec3 base, vec4 rotation, vec2 size, vec2 c, vec3 toViewer, float layer,
                                float views) {
  vec2 flat2 = toViewer.xz;
  if (dot(flat2, flat2) < 1e-8) flat2 = vec2(0.0, 1.0);
  flat2 = normalize(flat2);
  vec3 facing = vec3(flat2.x, 0.0, flat2.y);
  vec3 right = vec3(facing.z, 0.0, -facing.x);
  BillboardCorner o;
  o.world = base + right * (c.x - 0.5) * size.x + vec3(0.0, c.y * size.y, 0.0);
  o.uv = vec2(c.x, 1.0 - c.y);
  o.normal = normalize(facing * 0.6 + vec3(0.0, 0.8, 0.0) + right * (c.x - 0.5) * 0.8);
  o.layer = layer;
  if (views > 0.0) {
    // The captured view nearest the direction the instance is seen from, in its own frame.
    vec3 fwd = rotateByQuat(rotation, vec3(0.0, 0.0, 1.0));
    float seen = atan(dot(facing, vec3(fwd.z, 0.0, -fwd.x)), dot(facing, vec3(fwd.x, 0.0, fwd.z)));
    o.layer = layer + mod(floor(seen / (6.2831853 / views) + 0.5), views);
    o.uv.y = c.y;  // captures have the ground on row 0 (see GpuModels::captureImpostor)
  }
  return o;
}
