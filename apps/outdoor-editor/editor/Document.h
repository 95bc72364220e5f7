#pragma once
// The scene being edited, as the editor's logic names it: the core's SceneSession, the same edit
// path `apply` and the tests use.
#include "core/session/SceneSession.h"

namespace oe::editor {

using Document = oe::SceneSession;

}  // namespace oe::editor
