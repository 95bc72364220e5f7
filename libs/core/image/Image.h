#pragma once
// The core's pixel images: 8 bits per channel (textures, screenshots, thumbnails) and one 16-bit
// channel (heightmaps). Codecs and operations on them live beside this file.
#include <cstdint>
#include <vector>

namespace oe {

struct Image8 {
  int width = 0, height = 0, channels = 0;  // channels: 1..4
  std::vector<uint8_t> pixels;              // rows top to bottom, interleaved channels
};

// One-channel images of 8 or 16 bits per sample (heightmaps).
struct Gray16 {
  int width = 0, height = 0;
  int bits = 16;                 // of the file read: 8 or 16 (samples are scaled to 16 bits)
  std::vector<uint16_t> pixels;  // rows top to bottom
};

}  // namespace oe
