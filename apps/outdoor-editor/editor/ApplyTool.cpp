#include "editor/ApplyTool.h"

#include <glm/geometric.hpp>

#include "editor/ToolStroke.h"

namespace oe::editor {
namespace {

template <class R>
std::string errorOf(const R& r) {
  return r ? std::string() : r.error();
}

std::string place(Document& doc, const ToolSettings& t, const TerrainHit& at, bool invert, glm::vec3 eye) {
  glm::vec3 p = at.position;
  if (invert) return errorOf(doc.erase({p, t.radius, t.modelType}));
  if (t.scatter) {
    ScatterParams sp;
    sp.type = t.modelType;
    sp.centre = p;
    sp.radius = t.radius;
    sp.density = t.scatterDensity;
    sp.seed = uint32_t(doc.undoStack().size() * 7919u + 1u);  // each scatter its own pattern
    return errorOf(doc.scatterModels(sp));
  }
  PlaceParams pp{t.modelType, p, at.normal, glm::normalize(p - eye), uint32_t(doc.instances().nextId())};
  return errorOf(doc.place(pp));
}

}  // namespace

std::string applyTool(Document& doc, const ToolSettings& t, const TerrainHit& at, bool invert,
                      glm::vec3 eye) {
  switch (t.mode) {
    case Mode::Sculpt:
    case Mode::Paint:
      return errorOf(doc.sculpt(toolStroke(t, at, invert)));
    case Mode::Place:
      return place(doc, t, at, invert, eye);
    case Mode::Erase:
      return errorOf(doc.erase({at.position, t.radius, std::nullopt}));
  }
  return "";
}

}  // namespace oe::editor
