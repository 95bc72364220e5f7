#pragma once
// Textures of the built-in nature kit, synthesised by code (no files): 256 x 256 RGBA, sRGB colour,
// straight alpha, the same bytes on every platform. Cutout textures (leaves, needles, grass,
// flowers) have alpha 0 or 255 with a soft edge of a texel or two, and their transparent texels
// carry the colour of the nearest opaque ones, so filtering and mipmapping give no dark halo.
// Texture v = 0 is the image's top row.
#include <cstdint>
#include <vector>

#include "core/io/Png.h"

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

// Sets the RGB of fully transparent texels (alpha 0) of an RGBA image to the colour of the nearest
// texels with alpha > 0, growing outwards ring by ring (each new texel averages its already
// filled neighbours). Alpha is unchanged.
void dilateTransparentTexels(Image8& image);

// Fraction of texels whose alpha is above alphaRef (alpha / 255 > alphaRef).
float alphaCoverage(const Image8& image, float alphaRef = 0.5f);

// The mip chain of an RGBA image, level 0 included, down to 1 x 1: a 2 x 2 box filter with colour
// weighted by alpha (straight alpha stays straight), then each level's alpha scaled so that its
// coverage at alphaRef matches level 0's (Castano, "Computing alpha mipmaps"), so alpha-tested
// foliage does not thin out with distance. Images without 4 channels are only box filtered.
std::vector<Image8> buildCoverageMips(const Image8& level0, float alphaRef = 0.5f);

}  // namespace oe
