#pragma once
// One line of the editor's log. The window prints them on stdout, where people at a terminal and
// the window tests read them ("history: sculpt", "task \"Saving a.oescene\" finished ...").
#include <functional>
#include <string>

namespace oe::editor {

using LogLine = std::function<void(const std::string&)>;

// Prints the line on stdout at once (a test may be waiting for it).
void printLine(const std::string& line);

}  // namespace oe::editor
