#pragma once
// The editor's settings, kept in $XDG_CONFIG_HOME/outdoor-editor/settings.json (or
// ~/.config/outdoor-editor): window size, recent files, camera speed, autosave interval, key
// bindings. A missing or damaged file gives the defaults (a damaged entry: its default).
#include <map>
#include <string>
#include <vector>

#include "editor/KeyBindings.h"

namespace oe::editor {

inline constexpr size_t kMaxRasterDevices = 16;

struct Settings {
  int windowWidth = 1280, windowHeight = 720;
  std::vector<std::string> recentFiles;  // newest first, at most 8
  float cameraSpeed = 30.0f;
  int autosaveSeconds = 120;  // 0: off
  // The raster path ("pipeline" or "compute") measured faster on each device and driver
  // (rasterDeviceKey), so that it is timed once per device.
  std::map<std::string, std::string> rasterByDevice;
  KeyBindings keys;
  std::vector<std::string> problems;  // what load() could not read (shown once in the status bar)

  static std::string path();
  static Settings load();
  bool save() const;
  void addRecent(const std::string& file);
};

}  // namespace oe::editor
