#pragma once
// Textures of the built-in nature kit, synthesised by code (no files): 256 x 256 RGBA, sRGB colour,
// straight alpha, the same bytes on every platform. Cutout textures (leaves, needles, grass,
// flowers) have alpha 0 or 255 with a soft edge of a texel or two, and their transparent texels
// carry the colour of the nearest opaque ones, so filtering and mipmapping give no dark halo.
// Texture v = 0 is the image's top row.
#include <cstdint>
#include <vector>

#include "core/image/AlphaMips.h"
#include "core/image/Image.h"

namespace oe {

enum class KitTexture : uint8_t {
  Bark,         // brown, vertical furrows; tiles both ways (u around a trunk, v along it)
  BirchBark,    // white with black horizontal marks; tiles both ways
  LeafCluster,  // broadleaf twig with leaves, twig base at the bottom centre (cutout)
  NeedleSpray,  // conifer twig running left (base) to right (tip) through the middle (cutout)
  BirchLeaves,  // small light yellow-green leaves on thin twigs, base at the bottom centre (cutout)
  GrassBlades,  // tapering blades rising from the bottom edge (cutout)
  Flowers,      // stems with white, yellow and purple blossoms, from the bottom edge (cutout)
  Rock,         // grey, speckled; tiles both ways
  Wood,         // end grain of a cut or broken log: rings around the centre, bark at the rim
  Fur,          // deer fur; tiles in u, v picks the shade: 0 dark back, 0.65 pale belly, 0.95 black
  Antler,       // bone; tiles in u, v = 0 dark base to v = 1 pale tips
  Count
};

constexpr int kKitTextureSize = 256;

const char* kitTextureName(KitTexture t);
bool kitTextureIsCutout(KitTexture t);
// Synthesised on first use and kept (thread-safe).
const Image8& kitTexture(KitTexture t);

}  // namespace oe
