#pragma once
// Parsing of command-line values with clear errors (UserError naming the option).
#include <charconv>
#include <cstring>
#include <cmath>
#include <string>
#include <vector>

#include "commands/Command.h"

namespace oe::cli {

// n finite numbers separated by `sep` characters (any of them), e.g. "1,2,3:4,5,6".
inline std::vector<float> parseFloats(const std::string& s, size_t n, const char* option, const char* seps = ",") {
  std::vector<float> out;
  const char* p = s.data();
  const char* end = p + s.size();
  auto bad = [&]() { return UserError(std::string(option) + " expects " + std::to_string(n) + " numbers (got '" + s + "')"); };
  while (out.size() < n) {
    float v = 0;
    auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc() || !std::isfinite(v)) throw bad();
    out.push_back(v);
    p = r.ptr;
    if (out.size() < n) {
      if (p == end || !std::strchr(seps, *p)) throw bad();
      ++p;
    }
  }
  if (p != end) throw bad();
  return out;
}

}  // namespace oe::cli
