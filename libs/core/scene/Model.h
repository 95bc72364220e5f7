#pragma once
// A model as renderers and exporters see it: parts of triangles, each with one texture and a way
// to be drawn. Units are metres (1 voxel = 1 m), +y up, +z forward (where an animal looks); the
// origin is the point that sits on the ground.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/image/Image.h"

namespace oe {

struct ModelVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
  // 0: always drawn; k > 0: the vertex belongs to leaf card k (1-based), which an instance may drop
  // (the type's leaf cut-off ratio, see keepLeafCard).
  uint32_t card = 0;
};

enum class PartKind : uint8_t {
  Opaque,  // closed or one-sided surfaces, back faces culled
  Cutout,  // alpha-tested, double-sided cards (leaves, needles, grass blades)
};

struct ModelPart {
  std::string name;  // "trunk", "leaves", ...
  PartKind kind = PartKind::Opaque;
  int texture = 0;  // index into Model::textures
  std::vector<ModelVertex> vertices;
  std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from outside
};

// One camera-facing quad per instance, its bottom centre on the ground (grass tufts, flowers).
struct Billboard {
  glm::vec2 size{1.0f, 1.0f};  // width, height in metres
  int texture = 0;
};

struct Model {
  std::string name;
  std::vector<ModelPart> parts;
  std::optional<Billboard>
      billboard;                 // set: drawn as a billboard; parts then hold crossed quads for exporters
  std::vector<Image8> textures;  // RGBA (4 channels), sRGB colour, straight alpha
  uint32_t leafCards = 0;        // highest card index used by any vertex
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};

  size_t triangleCount() const;
  void computeBounds();  // from every part's vertices
};

// Whether leaf card `card` (1-based) of the instance with `seed` is drawn under a cut-off ratio
// (0: all cards kept, 1: none): one Bernoulli draw per card, the same on every run and platform.
// The vertex shader (shaders/model.vert) computes the same function.
bool keepLeafCard(uint32_t seed, uint32_t card, float cutoff);
uint32_t leafCardHash(uint32_t seed, uint32_t card);

}  // namespace oe
