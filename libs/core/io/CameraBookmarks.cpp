#include "core/io/CameraBookmarks.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace oe {

std::string cameraBookmarksJson(const std::vector<CameraBookmark>& cameras) {
  nlohmann::json a = nlohmann::json::array();
  for (const CameraBookmark& c : cameras)
    a.push_back({{"name", c.name},
                 {"position", {c.position.x, c.position.y, c.position.z}},
                 {"yaw", c.yaw},
                 {"pitch", c.pitch},
                 {"fov", c.fovYDegrees}});
  return a.dump();
}

Result<std::vector<CameraBookmark>> parseCameraBookmarks(const std::string& text) {
  auto a = nlohmann::json::parse(text, nullptr, false);
  if (!a.is_array()) return Error{"camera bookmarks must be a JSON array"};
  if (a.size() > 64) return Error{"more than 64 camera bookmarks"};
  std::vector<CameraBookmark> out;
  for (const auto& e : a) {
    auto num = [&](const char* k, float lo, float hi, float& v) {
      if (!e.contains(k) || !e[k].is_number()) return false;
      v = e[k].get<float>();
      return std::isfinite(v) && v >= lo && v <= hi;
    };
    CameraBookmark c;
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string() ||
        e["name"].get<std::string>().size() > 64)
      return Error{"a camera bookmark needs a name of at most 64 characters"};
    c.name = e["name"].get<std::string>();
    const auto& p = e.contains("position") ? e["position"] : nlohmann::json();
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      return Error{"camera bookmark '" + c.name + "': position must be [x, y, z]"};
    c.position = {p[0].get<float>(), p[1].get<float>(), p[2].get<float>()};
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(c.position[i]) || std::fabs(c.position[i]) > 1e7f)
        return Error{"camera bookmark '" + c.name + "': position out of range"};
    if (!num("yaw", -1000.0f, 1000.0f, c.yaw) || !num("pitch", -1.6f, 1.6f, c.pitch) ||
        !num("fov", 1.0f, 179.0f, c.fovYDegrees))
      return Error{"camera bookmark '" + c.name +
                   "': yaw, pitch (radians) and fov (1..179 degrees) are required"};
    out.push_back(c);
  }
  return out;
}

}  // namespace oe
