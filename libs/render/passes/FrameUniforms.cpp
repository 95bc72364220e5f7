#include "render/passes/FrameUniforms.h"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/matrix.hpp>

#include "render/FrameParams.h"
#include "render/passes/DaylightSky.h"
#include "render/passes/DepthMaps.h"
#include "render/scene/TerrainTextures.h"

namespace oe::render {

FrameUniforms makeFrameUniforms(const FrameParams& p, const Camera& cam, glm::vec3 sun,
                                const glm::mat4& lightViewProj, const glm::mat4& skyViewProj,
                                uint32_t shadowMapSize,
                                const std::array<glm::vec4, kMaterialLayers>& averages) {
  FrameUniforms u{};
  u.viewProj = cam.viewProjection();
  u.invViewProj = glm::inverse(u.viewProj);
  u.lightViewProj = lightViewProj;
  u.skyViewProj = skyViewProj;
  u.cameraPos = glm::vec4(cam.position, 1.0f);
  u.sunDir = glm::vec4(sun, p.shadows ? 1.0f : 0.0f);
  DaylightSky sky = daylightSky(p.sunElevationDegrees);
  u.sunColor = glm::vec4(sky.sun, 1.0f);
  u.skyZenith = glm::vec4(sky.zenith, 1.0f);
  u.skyHorizon = glm::vec4(sky.horizon, 1.0f);
  u.groundColor = glm::vec4(sky.ground, 1.0f);
  u.skyGlow = glm::vec4(sky.glow, 1.0f);
  // Fog thickens to about the same share at the far plane however far it is (0.0012 per voxel at
  // 100 m over the fog floor for the default 3 km), so a view of several kilometres fades into the
  // sky instead of ending in a wall. Its density falls with height (by e every 400 m: frame.glsl's
  // fogDepth), so the ground seen from high above stays clear where a view along it fades. The
  // floor (w) is set by the renderer from the world's box.
  // Exposure (z) opens up as the light fades with a low sun, as an eye or a camera adapts.
  float exposure = 1.0f / std::max(glm::length(sky.zenith) / glm::length(daylightSky(90.0f).zenith), 0.75f);
  u.fog = glm::vec4(0.0012f * 3000.0f / std::max(cam.farPlane, 1.0f), 1.0f / 400.0f, exposure, 0.0f);
  u.brush = p.brush.value_or(glm::vec4(0.0f));
  u.brushColor = glm::vec4(0.9f, 0.05f, 0.03f, 0.35f);  // linear display colour after tone mapping
  // Normal offset covers the simplified meshes of distant chunks (up to 0.5 voxel off the surface).
  u.shadowParams = glm::vec4(1.0f / float(shadowMapSize), 0.9f, 0.0f, 1.0f / float(kSkyMapSize));
  for (int i = 0; i < kMaterialLayers; ++i) {
    u.materialScale[i] = glm::vec4(materialTiling(MaterialId(i)), 0, 0, 0);
    u.materialAverage[i] = averages[size_t(i)];
  }
  return u;
}

}  // namespace oe::render
