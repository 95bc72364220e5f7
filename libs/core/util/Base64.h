#pragma once
// Standard base64 (RFC 4648, with padding). decode fails on any character outside the alphabet,
// wrong padding or a length that is not a multiple of 4.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace oe {

std::string base64Encode(const uint8_t* data, size_t n);
std::optional<std::vector<uint8_t>> base64Decode(std::string_view text);

}  // namespace oe
