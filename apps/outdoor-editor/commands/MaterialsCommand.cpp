// outdoor-editor materials --out sheet.png: the built-in terrain textures as a 4 x 4 swatch sheet
// (row-major in material id order: grass, dirt, rock, sand / snow, moss, gravel, mud / ...).
#include <cstdio>

#include "commands/Command.h"
#include "core/image/Png.h"
#include "render/scene/TerrainTextures.h"

namespace oe::cli {

Runner addMaterialsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("materials",
                                 "Write the generated terrain material textures as a 4x4 swatch sheet (PNG)");
  auto out = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "PNG file to write")->required();
  return [out]() {
    render::TextureArray t = render::makeTerrainTextures(256);
    const int tile = t.size, cols = 4, rows = (t.layers + cols - 1) / cols;
    Image8 im{tile * cols, tile * rows, 3, {}};
    im.pixels.assign(size_t(im.width) * size_t(im.height) * 3, 0);
    for (int layer = 0; layer < t.layers; ++layer) {
      int ox = (layer % cols) * tile, oy = (layer / cols) * tile;
      const uint8_t* src = t.mips[0].data() + size_t(layer) * size_t(tile) * size_t(tile) * 4;
      for (int y = 0; y < tile; ++y)
        for (int x = 0; x < tile; ++x)
          for (int c = 0; c < 3; ++c)
            im.pixels[(size_t(oy + y) * size_t(im.width) + size_t(ox + x)) * 3 + size_t(c)] =
                src[(size_t(y) * size_t(tile) + size_t(x)) * 4 + size_t(c)];
    }
    Status s = writePng(*out, im);
    if (!s) throw UserError(s.error());
    std::printf("wrote %s: %d materials, %dx%d each\n", out->c_str(), t.layers, tile, tile);
    return 0;
  };
}

}  // namespace oe::cli
