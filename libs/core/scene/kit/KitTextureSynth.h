#pragma once
// The kit's texture synthesisers (see KitTextures.h for what each looks like). Each returns a new
// kKitTextureSize square RGBA image; cutout ones are not yet dilated.
#include "core/image/Image.h"

namespace oe::kit {

Image8 synthLeafCluster();
Image8 synthNeedleSpray();
Image8 synthBirchLeaves();
Image8 synthGrassBlades();
Image8 synthFlowers();

Image8 synthBark();
Image8 synthBirchBark();
Image8 synthRock();
Image8 synthWood();
Image8 synthFur();
Image8 synthAntler();

}  // namespace oe::kit
