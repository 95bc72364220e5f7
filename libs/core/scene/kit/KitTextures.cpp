#include "core/scene/kit/KitTextures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>

#include "core/image/AlphaMips.h"
#include "core/scene/kit/KitTextureSynth.h"

namespace oe {
namespace {

struct Entry {
  const char* name;
  bool cutout;
  Image8 (*synth)();
};

const Entry& entry(KitTexture t) {
  static const Entry entries[] = {
      {"bark", false, kit::synthBark},
      {"birch_bark", false, kit::synthBirchBark},
      {"leaf_cluster", true, kit::synthLeafCluster},
      {"needle_spray", true, kit::synthNeedleSpray},
      {"birch_leaves", true, kit::synthBirchLeaves},
      {"grass_blades", true, kit::synthGrassBlades},
      {"flowers", true, kit::synthFlowers},
      {"rock", false, kit::synthRock},
      {"wood", false, kit::synthWood},
      {"fur", false, kit::synthFur},
      {"antler", false, kit::synthAntler},
  };
  static_assert(sizeof(entries) / sizeof(entries[0]) == size_t(KitTexture::Count));
  return entries[size_t(t)];
}

}  // namespace

const char* kitTextureName(KitTexture t) {
  return entry(t).name;
}
bool kitTextureIsCutout(KitTexture t) {
  return entry(t).cutout;
}

const Image8& kitTexture(KitTexture t) {
  static std::array<Image8, size_t(KitTexture::Count)> cache;
  static std::array<std::once_flag, size_t(KitTexture::Count)> once;
  std::call_once(once[size_t(t)], [t] {
    Image8 img = entry(t).synth();
    if (entry(t).cutout) dilateTransparentTexels(img);
    cache[size_t(t)] = std::move(img);
  });
  return cache[size_t(t)];
}

}  // namespace oe
