#pragma once
// PNG reading and writing (through stb). Errors are messages, never crashes.
#include <cstdint>
#include <string>
#include <vector>

#include "core/image/Image.h"
#include "core/util/Result.h"

namespace oe {


// Writes atomically (temporary file, then rename).
Status writePng(const std::string& path, const Image8& image);
Result<std::vector<uint8_t>> encodePng(const Image8& image);
Result<Image8> readPng(const std::string& path);

Status writePngGray16(const std::string& path, const Gray16& image);
// Fails unless the PNG is grayscale (one channel) of 8 or 16 bits.
Result<Gray16> readPngGray(const std::string& path);
Result<Gray16> decodePngGray(const uint8_t* data, size_t size);

}  // namespace oe
