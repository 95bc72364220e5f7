#pragma once
// The colours of a clear daylight sky for a sun elevation: what the sun's light keeps after its
// path through the air, the zenith, the horizon away from the sun and the glow about the sun at
// the horizon. A low sun's light crosses many airmasses, so blue scatters out of it first: the
// sunlight, and the horizon towards it, turn orange, and the sky above dims to a deeper blue.
#include <glm/vec3.hpp>

namespace oe::render {

struct DaylightSky {
  glm::vec3 sun;      // the sun's light (linear; about 2 at noon, so that lit ground is near 1)
  glm::vec3 zenith;   // the sky straight up
  glm::vec3 horizon;  // the sky at the horizon away from the sun
  glm::vec3 glow;     // added at the horizon towards the sun (warm when it is low)
  glm::vec3 ground;   // the light the ground bounces up, for ambient light from below
};

// elevationDegrees: the sun's height above the horizon (clamped to -5..90: below -5 it is as at -5;
// not finite: as at 90).
DaylightSky daylightSky(float elevationDegrees);

// The relative optical airmass of a path to the sun at this elevation (Kasten and Young's fit:
// 1 straight up, about 38 at the horizon).
float airmass(float elevationDegrees);

}  // namespace oe::render
