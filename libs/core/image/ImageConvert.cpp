#include "core/image/ImageConvert.h"

#include <stb_image.h>
#include <stb_image_resize.h>

#include <string>

namespace oe {

Result<Image8> decodeImage(const uint8_t* data, size_t size) {
  if (size > (size_t(1) << 30)) return Error{"an embedded texture is larger than 1 GiB"};
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(data, int(size), &w, &h, &n))
    return Error{std::string("unreadable texture: ") + stbi_failure_reason()};
  if (w <= 0 || h <= 0 || w > kMaxDecodedImageSide || h > kMaxDecodedImageSide)
    return Error{"a texture is larger than 8192x8192"};
  uint8_t* px = stbi_load_from_memory(data, int(size), &w, &h, &n, 4);
  if (!px) return Error{std::string("unreadable texture: ") + stbi_failure_reason()};
  Image8 im;
  im.width = w, im.height = h, im.channels = 4;
  im.pixels.assign(px, px + size_t(w) * size_t(h) * 4);
  stbi_image_free(px);
  return im;
}

Image8 toRgba(const Image8& in) {
  Image8 rgba;
  rgba.width = in.width, rgba.height = in.height, rgba.channels = 4;
  rgba.pixels.resize(size_t(in.width) * size_t(in.height) * 4);
  for (size_t i = 0; i < size_t(in.width) * size_t(in.height); ++i) {
    const uint8_t* p = &in.pixels[i * size_t(in.channels)];
    uint8_t* q = &rgba.pixels[i * 4];
    if (in.channels >= 3)
      q[0] = p[0], q[1] = p[1], q[2] = p[2];
    else
      q[0] = q[1] = q[2] = p[0];
    q[3] = in.channels == 4 ? p[3] : in.channels == 2 ? p[1] : 255;
  }
  return rgba;
}

Image8 resizeRgbaSrgb(const Image8& rgba, int width, int height) {
  if (rgba.width == width && rgba.height == height) return rgba;
  Image8 out;
  out.width = width, out.height = height, out.channels = 4;
  out.pixels.resize(size_t(width) * size_t(height) * 4);
  stbir_resize_uint8_srgb(rgba.pixels.data(), rgba.width, rgba.height, 0, out.pixels.data(), width, height, 0,
                          4, 3, 0);
  return out;
}

}  // namespace oe
