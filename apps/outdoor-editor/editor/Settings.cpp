#include "editor/Settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/util/Files.h"

namespace oe::editor {

std::string Settings::path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  std::filesystem::path base = xdg && *xdg     ? std::filesystem::path(xdg)
                               : home && *home ? std::filesystem::path(home) / ".config"
                                               : std::filesystem::path(".");
  return (base / "outdoor-editor" / "settings.json").string();
}

Settings Settings::load() {
  Settings s;
  std::ifstream f(path());
  if (!f) return s;
  std::stringstream ss;
  ss << f.rdbuf();
  auto j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (!j.is_object()) {
    s.problems.push_back(path() + " is not a JSON object; using the default settings");
    return s;
  }
  auto num = [&](const char* k, auto lo, auto hi, auto& out) {
    if (j.contains(k) && j[k].is_number() && j[k].template get<double>() >= lo &&
        j[k].template get<double>() <= hi)
      out = j[k].template get<std::remove_reference_t<decltype(out)>>();
  };
  num("windowWidth", 200, 16384, s.windowWidth);
  num("windowHeight", 150, 16384, s.windowHeight);
  num("cameraSpeed", 1, 1000, s.cameraSpeed);
  num("autosaveSeconds", 0, 86400, s.autosaveSeconds);
  if (j.contains("recentFiles") && j["recentFiles"].is_array())
    for (auto& r : j["recentFiles"])
      if (r.is_string() && s.recentFiles.size() < 8) s.recentFiles.push_back(r.get<std::string>());
  if (j.contains("keys")) s.keys.apply(j["keys"], &s.problems);
  if (j.contains("rasterByDevice") && j["rasterByDevice"].is_object())
    for (auto& [device, path] : j["rasterByDevice"].items()) {
      if (path == "pipeline" || path == "compute") {
        if (s.rasterByDevice.size() < kMaxRasterDevices) s.rasterByDevice[device] = path.get<std::string>();
      } else {
        s.problems.push_back("rasterByDevice: '" + device +
                             "' is not \"pipeline\" or \"compute\"; it is timed again");
      }
    }
  return s;
}

bool Settings::save() const {
  nlohmann::json j = {{"windowWidth", windowWidth},      {"windowHeight", windowHeight},
                      {"cameraSpeed", cameraSpeed},      {"autosaveSeconds", autosaveSeconds},
                      {"recentFiles", recentFiles},      {"keys", keys.toJson()},
                      {"rasterByDevice", rasterByDevice}};
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path()).parent_path(), ec);
  std::string text = j.dump(2) + "\n";
  return writeFileAtomic(path(), text.data(), text.size()).ok();
}

void Settings::addRecent(const std::string& file) {
  std::string abs = std::filesystem::absolute(file).lexically_normal().string();
  recentFiles.erase(std::remove(recentFiles.begin(), recentFiles.end(), abs), recentFiles.end());
  recentFiles.insert(recentFiles.begin(), abs);
  if (recentFiles.size() > 8) recentFiles.resize(8);
}

}  // namespace oe::editor
