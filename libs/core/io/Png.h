#pragma once
// PNG reading and writing (through stb). Errors are messages, never crashes.
#include <cstdint>
#include <string>
#include <vector>

#include "core/util/Result.h"

namespace oe {

struct Image8 {
  int width = 0, height = 0, channels = 0;  // channels: 1..4
  std::vector<uint8_t> pixels;              // rows top to bottom, interleaved channels
};

// Writes atomically (temporary file, then rename).
Status writePng(const std::string& path, const Image8& image);
Result<std::vector<uint8_t>> encodePng(const Image8& image);
Result<Image8> readPng(const std::string& path);

// One-channel images of 8 or 16 bits per sample (heightmaps).
struct Gray16 {
  int width = 0, height = 0;
  int bits = 16;                 // of the file read: 8 or 16 (samples are scaled to 16 bits)
  std::vector<uint16_t> pixels;  // rows top to bottom
};
Status writePngGray16(const std::string& path, const Gray16& image);
// Fails unless the PNG is grayscale (one channel) of 8 or 16 bits.
Result<Gray16> readPngGray(const std::string& path);
Result<Gray16> decodePngGray(const uint8_t* data, size_t size);

}  // namespace oe
