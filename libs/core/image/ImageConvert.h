#pragma once
// Decoding any image format stb reads, and converting and resizing 8-bit images.
#include <cstddef>
#include <cstdint>

#include "core/image/Image.h"
#include "core/util/Result.h"

namespace oe {

inline constexpr int kMaxDecodedImageSide = 8192;

// PNG, JPEG, TGA, BMP, ... from memory, as RGBA. Refuses more than 1 GiB of input or a side over
// kMaxDecodedImageSide, and says why a file cannot be read.
Result<Image8> decodeImage(const uint8_t* data, size_t size);
// Any 1..4 channel image as RGBA: gray is spread to RGB, a missing alpha is opaque.
Image8 toRgba(const Image8& image);
// An RGBA image with sRGB colour and straight alpha, resized (returned as is when the size matches).
Image8 resizeRgbaSrgb(const Image8& rgba, int width, int height);

}  // namespace oe
