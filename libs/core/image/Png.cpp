#include "core/image/Png.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdlib>
#include <cstring>

#include "core/util/Files.h"

namespace oe {
namespace {
void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* p = static_cast<const uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}
// Exported by Debian's libstb (stb_image_write's deflate); freed with free().
extern "C" unsigned char* stbi_zlib_compress(unsigned char* data, int data_len, int* out_len, int quality);

uint32_t crc32(const uint8_t* p, size_t n, uint32_t crc = 0) {
  static uint32_t table[256] = {};
  if (!table[1])
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      table[i] = c;
    }
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void putBe32(std::vector<uint8_t>& v, uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) v.push_back(uint8_t(x >> s));
}

void chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
  putBe32(out, uint32_t(data.size()));
  size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  putBe32(out, crc32(out.data() + start, out.size() - start));
}

}  // namespace

Status writePngGray16(const std::string& path, const Gray16& im) {
  if (im.width <= 0 || im.height <= 0 || im.pixels.size() != size_t(im.width) * size_t(im.height))
    return Error{"cannot write '" + path + "': invalid image"};
  // Rows with filter byte 0 and big-endian samples, deflated.
  std::vector<uint8_t> raw;
  raw.reserve(size_t(im.height) * (1 + 2 * size_t(im.width)));
  for (int y = 0; y < im.height; ++y) {
    raw.push_back(0);
    for (int x = 0; x < im.width; ++x) {
      uint16_t v = im.pixels[size_t(y) * size_t(im.width) + size_t(x)];
      raw.push_back(uint8_t(v >> 8));
      raw.push_back(uint8_t(v));
    }
  }
  int zlen = 0;
  unsigned char* z = stbi_zlib_compress(raw.data(), int(raw.size()), &zlen, 8);
  if (!z) return Error{"cannot encode PNG for '" + path + "'"};
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> ihdr;
  putBe32(ihdr, uint32_t(im.width));
  putBe32(ihdr, uint32_t(im.height));
  ihdr.insert(ihdr.end(), {16, 0, 0, 0, 0});  // 16 bits, grayscale, deflate, no filter method, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", std::vector<uint8_t>(z, z + zlen));
  std::free(z);
  chunk(png, "IEND", {});
  return writeFileAtomic(path, png.data(), png.size());
}

Result<Gray16> decodePngGray(const uint8_t* data, size_t size) {
  if (size > (size_t(512) << 20)) return Error{"the image is too large"};
  int w = 0, h = 0, c = 0;
  if (!stbi_info_from_memory(data, int(size), &w, &h, &c))
    return Error{std::string("not a readable image: ") + stbi_failure_reason()};
  if (c != 1) return Error{"the image has " + std::to_string(c) + " channels; a heightmap must be grayscale"};
  if (w > 16384 || h > 16384) return Error{"the image is larger than 16384 pixels on a side"};
  Gray16 g;
  g.width = w;
  g.height = h;
  g.bits = stbi_is_16_bit_from_memory(data, int(size)) ? 16 : 8;
  int n = 0;
  stbi_us* p = stbi_load_16_from_memory(data, int(size), &w, &h, &n, 1);
  if (!p) return Error{std::string("not a readable PNG: ") + stbi_failure_reason()};
  g.pixels.assign(p, p + size_t(w) * size_t(h));
  stbi_image_free(p);
  return g;
}

Result<Gray16> readPngGray(const std::string& path) {
  auto bytes = readFileBytes(path, uint64_t(512) << 20);
  if (!bytes) return Error{bytes.error()};
  auto g = decodePngGray(bytes->data(), bytes->size());
  if (!g) return Error{"'" + path + "': " + g.error()};
  return g;
}

Result<std::vector<uint8_t>> encodePng(const Image8& im) {
  if (im.width <= 0 || im.height <= 0 || im.channels < 1 || im.channels > 4 ||
      im.pixels.size() != size_t(im.width) * size_t(im.height) * size_t(im.channels))
    return Error{"invalid image"};
  std::vector<uint8_t> bytes;
  if (!stbi_write_png_to_func(appendBytes, &bytes, im.width, im.height, im.channels, im.pixels.data(),
                              im.width * im.channels))
    return Error{"cannot encode PNG"};
  return bytes;
}

Status writePng(const std::string& path, const Image8& im) {
  auto bytes = encodePng(im);
  if (!bytes) return Error{"cannot write '" + path + "': " + bytes.error()};
  return writeFileAtomic(path, bytes->data(), bytes->size());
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
