#include "editor/InputScript.h"

#include <cctype>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace oe::editor {
namespace {

using json = nlohmann::json;

std::optional<Key> scriptKey(std::string k) {
  for (char& c : k) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (k.size() == 1 && k[0] >= 'a' && k[0] <= 'z') return letterKey(char(k[0] - 'a' + 'A'));
  if (k.size() == 1 && k[0] >= '0' && k[0] <= '9') return digitKey(k[0] - '0');
  if (k == "shift") return Key::LeftShift;
  if (k == "tab") return Key::Tab;
  if (k == "escape") return Key::Escape;
  if (k.size() >= 2 && k[0] == 'f' && std::isdigit(static_cast<unsigned char>(k[1]))) {
    int n = std::atoi(k.c_str() + 1);
    if (n >= 1 && n <= 12) return functionKey(n);
  }
  return std::nullopt;
}

std::optional<MouseButton> scriptButton(const json& b) {
  std::string s = b.is_string() ? b.get<std::string>() : "";
  if (s == "left") return MouseButton::Left;
  if (s == "right") return MouseButton::Right;
  if (s == "middle") return MouseButton::Middle;
  return std::nullopt;
}

Result<int> scriptMods(const json& e) {
  int mods = 0;
  for (auto [name, bit] :
       {std::pair{"ctrl", kModCtrl}, std::pair{"shift", kModShift}, std::pair{"alt", kModAlt}}) {
    if (!e.contains(name)) continue;
    if (!e[name].is_boolean()) return Error{std::string(name) + " must be true or false"};
    if (e[name].get<bool>()) mods |= bit;
  }
  return mods;
}

// What a "menu" event gives its command: a path, or the new scene's preset, size and seed.
Result<CommandArgs> commandArgs(const json& e, const Command& c) {
  CommandArgs a;
  a.given = true;
  if (e.contains("path")) {
    if (!e["path"].is_string()) return Error{"path must be a string"};
    a.path = e["path"].get<std::string>();
  } else if (c.input == CommandInput::Path) {
    return Error{std::string(c.id) + " needs a path"};
  }
  if (e.contains("preset")) {
    if (!e["preset"].is_string()) return Error{"preset must be a string"};
    a.preset = e["preset"].get<std::string>();
  }
  if (e.contains("size")) {
    const auto& z = e["size"];
    if (!z.is_array() || z.size() != 3 || !z[0].is_number_integer() || !z[1].is_number_integer() ||
        !z[2].is_number_integer())
      return Error{"size must be [x, y, z]"};
    a.size = {z[0].get<int>(), z[1].get<int>(), z[2].get<int>()};
  }
  if (e.contains("seed")) {
    if (!e["seed"].is_number_unsigned()) return Error{"seed must be a whole number"};
    a.seed = e["seed"].get<uint32_t>();
  }
  return a;
}

}  // namespace

Result<InputScript> InputScript::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) return Error{"cannot open the input script '" + path + "'"};
  std::stringstream ss;
  ss << f.rdbuf();
  auto r = parse(ss.str());
  if (!r) return Error{path + ": " + r.error()};
  return r;
}

Result<InputScript> InputScript::parse(const std::string& text) {
  auto j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("events") || !j["events"].is_array())
    return Error{"an input script is a JSON object with an \"events\" array"};
  InputScript s;
  for (const auto& e : j["events"]) {
    auto ev = parseEvent(e);
    if (!ev) return Error{"event " + std::to_string(s.events_.size() + 1) + ": " + ev.error()};
    s.events_.push_back(std::move(ev.value()));
  }
  return s;
}

Result<InputScript::Event> InputScript::parseEvent(const json& e) {
  if (!e.is_object()) return Error{"must be an object"};
  Event ev{};
  auto mods = scriptMods(e);
  if (!mods) return Error{mods.error()};
  ev.mods = mods.value();
  if (e.contains("cursor")) {
    const auto& c = e["cursor"];
    if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
      return Error{"cursor must be [x, y]"};
    ev.kind = Event::Kind::Cursor, ev.x = c[0].get<double>(), ev.y = c[1].get<double>();
  } else if (e.contains("press") || e.contains("release")) {
    auto b = scriptButton(e.contains("press") ? e["press"] : e["release"]);
    if (!b) return Error{"the button must be left, right or middle"};
    ev.kind = e.contains("press") ? Event::Kind::Press : Event::Kind::Release, ev.button = *b;
  } else if (e.contains("key") || e.contains("hold")) {
    const auto& k = e.contains("key") ? e["key"] : e["hold"];
    auto key = k.is_string() ? scriptKey(k.get<std::string>()) : std::nullopt;
    if (!key) return Error{"unknown key " + k.dump()};
    ev.kind = e.contains("key") ? Event::Kind::Key : Event::Kind::Hold, ev.key = *key;
    if (e.contains("frames") && !e["frames"].is_number_integer())
      return Error{"frames must be a whole number"};
    ev.frames = e.value("frames", 1);
    if (ev.frames < 1 || ev.frames > 100000) return Error{"frames must be 1..100000"};
  } else if (e.contains("scroll")) {
    if (!e["scroll"].is_number()) return Error{"scroll must be a number"};
    ev.kind = Event::Kind::Scroll, ev.y = e["scroll"].get<double>();
  } else if (e.contains("wait")) {
    if (!e["wait"].is_number_integer() || e["wait"].get<int>() < 0 || e["wait"].get<int>() > 100000)
      return Error{"wait must be a whole number of frames"};
    ev.kind = Event::Kind::Wait, ev.frames = e["wait"].get<int>();
  } else if (e.contains("screenshot")) {
    if (!e["screenshot"].is_string()) return Error{"screenshot must be a path"};
    ev.kind = Event::Kind::Screenshot, ev.text = e["screenshot"].get<std::string>();
  } else if (e.contains("menu")) {
    ev.kind = Event::Kind::Menu;
    ev.command = e["menu"].is_string() ? findCommand(e["menu"].get<std::string>()) : nullptr;
    if (!ev.command || !ev.command->run) return Error{"unknown menu item " + e["menu"].dump()};
    auto args = commandArgs(e, *ev.command);
    if (!args) return Error{args.error()};
    ev.args = std::move(args.value());
  } else if (e.contains("waitTask")) {
    ev.kind = Event::Kind::WaitTask;
  } else if (e.contains("waitStreamed")) {
    ev.kind = Event::Kind::WaitStreamed;
  } else if (e.contains("quit")) {
    ev.kind = Event::Kind::Quit;
  } else {
    return Error{"unknown event " + e.dump()};
  }
  return ev;
}

void InputScript::step(const ScriptHandlers& h) {
  if (wait_ > 0) {
    if (--wait_ == 0 && holdKey_) h.key(*holdKey_, KeyAction::Release, holdMods_), holdKey_.reset();
    return;
  }
  // Events run until one asks for frames to pass; at most one screenshot per frame.
  while (next_ < events_.size()) {
    if (events_[next_].kind == Event::Kind::WaitTask && h.busy && h.busy()) return;
    if (events_[next_].kind == Event::Kind::WaitStreamed && h.streaming && h.streaming()) return;
    if (run(events_[next_++], h)) return;
  }
}

// One event; returns true when the rest must wait for the next frame (wait_ frames more).
bool InputScript::run(const Event& e, const ScriptHandlers& h) {
  switch (e.kind) {
    case Event::Kind::Cursor:
      h.cursor(e.x, e.y, e.mods);
      return false;
    case Event::Kind::Press:
    case Event::Kind::Release:
      h.button(e.button, e.kind == Event::Kind::Press ? KeyAction::Press : KeyAction::Release, e.mods);
      return false;
    case Event::Kind::Key:
      h.key(e.key, KeyAction::Press, e.mods);
      h.key(e.key, KeyAction::Release, e.mods);
      return false;
    case Event::Kind::Hold:
      h.key(e.key, KeyAction::Press, e.mods);
      holdKey_ = e.key, holdMods_ = e.mods, wait_ = e.frames;
      return true;
    case Event::Kind::Scroll:
      h.scroll(e.y, e.mods);
      return false;
    case Event::Kind::Wait:
      wait_ = e.frames;
      return true;
    case Event::Kind::Screenshot:
      h.screenshot(e.text);
      wait_ = 1;
      return true;
    case Event::Kind::Quit:
      h.quit();
      return true;
    case Event::Kind::Menu:
      if (h.command) h.command(*e.command, e.args);
      wait_ = 1;  // the task starts drawing its progress next frame
      return true;
    case Event::Kind::WaitTask:
    case Event::Kind::WaitStreamed:
      return false;
  }
  return false;
}

}  // namespace oe::editor
