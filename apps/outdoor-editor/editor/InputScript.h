#pragma once
// A recorded input script: events fed to the editor's input handlers (the same ones the GLFW
// callbacks call), a few per frame, for end-to-end tests and demos. JSON, version 1:
//   {"version": 1, "events": [
//     {"cursor": [640, 360]}, {"press": "left"}, {"release": "left", "shift": true},
//     {"key": "2"}, {"key": "z", "ctrl": true}, {"hold": "w", "frames": 10},
//     {"scroll": 1}, {"wait": 5}, {"screenshot": "shot.png"},
//     {"menu": "new", "preset": "hills", "size": [256, 128, 256], "seed": 3},
//     {"menu": "saveAs", "path": "a.oescene"}, {"waitTask": true}, {"quit": true}]}
// Keys are letters, digits, "shift", "tab", "escape", "f1".."f12"; every event may carry "ctrl",
// "shift" and "alt". "menu" runs a command of the command table (Commands.h) by its id, given what
// it would otherwise ask for: new (preset, size, seed), open, saveAs, export, importHeightmap and
// importModel (a path), save, cancelTask (the progress dialog's Cancel), undo, ... "waitTask"
// waits until the long operation they start has finished; "waitStreamed" until a streamed world's
// view is complete and, the camera standing still, refined as far as a camera at rest gets.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/util/Result.h"
#include "editor/Commands.h"
#include "editor/Input.h"

namespace oe::editor {

struct ScriptHandlers {
  std::function<void(Key key, KeyAction action, int mods)> key;
  std::function<void(MouseButton button, KeyAction action, int mods)> button;
  std::function<void(double x, double y, int mods)> cursor;
  std::function<void(double dy, int mods)> scroll;
  std::function<void(const std::string& path)> screenshot;
  std::function<void()> quit;
  std::function<void(const Command&, const CommandArgs&)> command;
  std::function<bool()> busy;       // a long operation is running
  std::function<bool()> streaming;  // a streamed world's view is still being made
};

class InputScript {
 public:
  static Result<InputScript> load(const std::string& path);
  static Result<InputScript> parse(const std::string& json);
  // Runs the events due this frame.
  void step(const ScriptHandlers& h);
  bool finished() const { return next_ >= events_.size() && wait_ == 0; }

 private:
  struct Event {
    enum class Kind {
      Cursor,
      Press,
      Release,
      Key,
      Hold,
      Scroll,
      Wait,
      Screenshot,
      Quit,
      Menu,
      WaitTask,
      WaitStreamed
    } kind;
    double x = 0, y = 0;
    Key key = Key::Unknown;
    MouseButton button = MouseButton::Left;
    int mods = 0, frames = 0;
    std::string text;
    const Command* command = nullptr;
    CommandArgs args;
  };
  static Result<Event> parseEvent(const nlohmann::json& e);
  bool run(const Event& e, const ScriptHandlers& h);
  std::vector<Event> events_;
  size_t next_ = 0;
  int wait_ = 0;
  std::optional<Key> holdKey_;
  int holdMods_ = 0;
};

}  // namespace oe::editor
