#pragma once
// PNG reading and writing (through stb). Errors are messages, never crashes.
#include <cstdint>
#include <string>
#include <vector>

#include "core/util/Result.h"

namespace oe {

struct Image8 {
  int width = 0, height = 0, channels = 0;  // channels: 1..4
  std::vector<uint8_t> pixels;             // rows top to bottom, interleaved channels
};

// Writes atomically (temporary file, then rename).
Status writePng(const std::string& path, const Image8& image);
Result<Image8> readPng(const std::string& path);

}  // namespace oe
