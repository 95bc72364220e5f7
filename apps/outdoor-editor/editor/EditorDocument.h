#pragma once
// The editor edits its scene through the core's SceneSession.
#include "core/session/SceneSession.h"

namespace oe::editor {
using EditorDocument = oe::SceneSession;
}  // namespace oe::editor
