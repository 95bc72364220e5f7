#pragma once
// The per-frame uniform block; mirrors `Frame` in shaders/frame.glsl (std140).
#include <array>
#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/pick/Camera.h"

namespace oe::render {

inline constexpr int kMaterialLayers = 16;

struct FrameUniforms {
  glm::mat4 viewProj;
  glm::mat4 lightViewProj;
  glm::mat4 invViewProj;
  glm::mat4 skyViewProj;
  glm::vec4 cameraPos;
  glm::vec4 sunDir;
  glm::vec4 sunColor;
  glm::vec4 skyZenith;
  glm::vec4 skyHorizon;
  glm::vec4 groundColor;
  glm::vec4 skyGlow;  // rgb: added at the horizon towards the sun (DaylightSky::glow)
  glm::vec4 fog;
  glm::vec4 brush;
  glm::vec4 brushColor;
  glm::vec4 shadowParams;
  glm::vec4 materialScale[kMaterialLayers];
  glm::vec4 materialAverage[kMaterialLayers];
};
static_assert(sizeof(FrameUniforms) == 4 * 64 + 11 * 16 + 2 * kMaterialLayers * 16, "std140 layout");
static_assert(offsetof(FrameUniforms, cameraPos) == 256 && offsetof(FrameUniforms, materialScale) == 432);

struct FrameParams;

// The uniforms of a frame seen through `camera` (its aspect already the target's): the sun and
// sky colours for the sun's elevation, fog, the brush ring, the shadow parameters and the
// materials' tiling and mean colours. The light and sky matrices come from DepthMaps.
FrameUniforms makeFrameUniforms(const FrameParams& params, const Camera& camera, glm::vec3 sunDirection,
                                const glm::mat4& lightViewProj, const glm::mat4& skyViewProj,
                                uint32_t shadowMapSize,
                                const std::array<glm::vec4, kMaterialLayers>& materialAverages);

}  // namespace oe::render
