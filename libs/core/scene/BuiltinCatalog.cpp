// The built-in nature kit as catalog data: the same format users extend (docs/formats/catalog.md).
#include "core/scene/Catalog.h"

namespace oe {

const char* Catalog::builtInJson() {
  return R"json({
  "version": 1,
  "types": [
    {"name": "broadleaf", "category": "tree", "source": {"procedural": "broadleaf"}, "scaleRange": [0.8, 1.2],
     "tiltDegrees": 3, "groundOffset": -0.15, "footprint": 2.5, "leafCutoff": 0.25, "impostor": true,
     "slopeMaxDegrees": 30, "spacing": 6, "density": 0.01},
    {"name": "conifer", "category": "tree", "source": {"procedural": "conifer"}, "scaleRange": [0.75, 1.25],
     "tiltDegrees": 2, "groundOffset": -0.15, "footprint": 2.0, "leafCutoff": 0.15, "impostor": true,
     "slopeMaxDegrees": 35, "spacing": 5, "density": 0.012},
    {"name": "birch", "category": "tree", "source": {"procedural": "birch"}, "scaleRange": [0.8, 1.2],
     "tiltDegrees": 5, "groundOffset": -0.1, "footprint": 1.5, "leafCutoff": 0.3, "impostor": true,
     "slopeMaxDegrees": 30, "spacing": 4, "density": 0.015},
    {"name": "bush", "category": "plant", "source": {"procedural": "bush"}, "scaleRange": [0.7, 1.3],
     "tiltDegrees": 8, "alignToNormal": true, "groundOffset": -0.1, "footprint": 0.8, "leafCutoff": 0.2,
     "slopeMaxDegrees": 40, "spacing": 2, "density": 0.04},
    {"name": "grass", "category": "plant", "source": {"procedural": "grass"}, "scaleRange": [0.7, 1.3],
     "alignToNormal": true, "footprint": 0, "slopeMaxDegrees": 40, "spacing": 0.5, "density": 1.5},
    {"name": "flowers", "category": "plant", "source": {"procedural": "flowers"}, "scaleRange": [0.8, 1.2],
     "alignToNormal": true, "footprint": 0, "slopeMaxDegrees": 30, "spacing": 0.6, "density": 0.4},
    {"name": "rock_boulder", "category": "rock", "source": {"procedural": "rock_boulder"}, "scaleRange": [0.6, 1.6],
     "tiltDegrees": 20, "alignToNormal": true, "groundOffset": -0.25, "footprint": 1.0,
     "slopeMaxDegrees": 60, "spacing": 3, "density": 0.01},
    {"name": "rock_slab", "category": "rock", "source": {"procedural": "rock_slab"}, "scaleRange": [0.7, 1.4],
     "tiltDegrees": 10, "alignToNormal": true, "groundOffset": -0.2, "footprint": 1.2,
     "slopeMaxDegrees": 60, "spacing": 3, "density": 0.01},
    {"name": "rock_spire", "category": "rock", "source": {"procedural": "rock_spire"}, "scaleRange": [0.7, 1.3],
     "tiltDegrees": 6, "groundOffset": -0.3, "footprint": 0.8, "slopeMaxDegrees": 50, "spacing": 4,
     "density": 0.005},
    {"name": "fallen_log", "category": "plant", "source": {"procedural": "fallen_log"}, "scaleRange": [0.8, 1.2],
     "alignToNormal": true, "groundOffset": -0.05, "footprint": 2.5, "slopeMaxDegrees": 20, "spacing": 6,
     "density": 0.004},
    {"name": "stag", "category": "animal", "source": {"procedural": "stag"}, "scaleRange": [0.95, 1.05],
     "facing": "away-from-viewer", "footprint": 1.0, "slopeMaxDegrees": 30, "spacing": 8, "density": 0.002},
    {"name": "broadleaf_with_undergrowth", "category": "tree",
     "source": {"composite": [
       {"source": {"procedural": "broadleaf", "seed": 3}},
       {"source": {"procedural": "bush", "seed": 5}, "offset": [1.6, 0, 0.8], "scale": 0.8},
       {"source": {"procedural": "grass", "seed": 2}, "offset": [-1.2, 0, 1.0]},
       {"source": {"procedural": "flowers", "seed": 4}, "offset": [0.4, 0, -1.5]}]},
     "scaleRange": [0.85, 1.15], "groundOffset": -0.15, "footprint": 3.0, "leafCutoff": 0.2,
     "slopeMaxDegrees": 25, "spacing": 8, "density": 0.005}
  ]
})json";
}

}  // namespace oe
