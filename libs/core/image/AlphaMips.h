#pragma once
// Preparing alpha-tested (cutout) textures for filtering and mipmapping: transparent texels take
// their opaque neighbours' colour, and mip levels keep level 0's alpha coverage.
#include <vector>

#include "core/image/Image.h"

namespace oe {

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
