#pragma once
// What the logic tells whatever draws the scene: the window's renderer implements it. The
// document's own changes (chunks, instances) arrive through SceneChangeSink, from
// SceneSession::publishChanges; the editor adds what only it knows. Uploading, thumbnails and
// screenshots stay with the drawing side.
#include "core/session/SceneChanges.h"

namespace oe::editor {

class SceneView : public SceneChangeSink {
 public:
  // Another document replaced the one drawn: drop everything of the old one.
  virtual void sceneReplaced() = 0;
  // A model type was added: its palette picture is missing.
  virtual void catalogChanged() = 0;
};

}  // namespace oe::editor
