#include "core/io/Png.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdlib>

#include "core/util/Files.h"

namespace oe {
namespace {
void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* p = static_cast<const uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}
}  // namespace

Status writePng(const std::string& path, const Image8& im) {
  if (im.width <= 0 || im.height <= 0 || im.channels < 1 || im.channels > 4 ||
      im.pixels.size() != size_t(im.width) * size_t(im.height) * size_t(im.channels))
    return Error{"cannot write '" + path + "': invalid image"};
  std::vector<uint8_t> bytes;
  if (!stbi_write_png_to_func(appendBytes, &bytes, im.width, im.height, im.channels, im.pixels.data(),
                              im.width * im.channels))
    return Error{"cannot encode PNG for '" + path + "'"};
  return writeFileAtomic(path, bytes.data(), bytes.size());
}

Result<Image8> readPng(const std::string& path) {
  auto bytes = readFileBytes(path, uint64_t(512) << 20);
  if (!bytes) return Error{bytes.error()};
  int w = 0, h = 0, c = 0;
  stbi_uc* p = stbi_load_from_memory(bytes->data(), int(bytes->size()), &w, &h, &c, 0);
  if (!p) return Error{"'" + path + "' is not a readable PNG: " + stbi_failure_reason()};
  Image8 im{w, h, c, std::vector<uint8_t>(p, p + size_t(w) * size_t(h) * size_t(c))};
  stbi_image_free(p);
  return im;
}

}  // namespace oe
