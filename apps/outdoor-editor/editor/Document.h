#pragma once
// The scene being edited, as the editor's logic names it: one alias, so that the class behind it
// can change in one line.
#include "editor/EditorDocument.h"

namespace oe::editor {

using Document = EditorDocument;

}  // namespace oe::editor
