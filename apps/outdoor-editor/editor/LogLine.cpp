#include "editor/LogLine.h"

#include <cstdio>

namespace oe::editor {

void printLine(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

}  // namespace oe::editor
