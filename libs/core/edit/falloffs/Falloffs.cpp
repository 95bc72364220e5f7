#include "core/edit/falloffs/Falloffs.h"

#include <cmath>

namespace oe {
float CosineFalloff::weight(float t) const { return 0.5f * (1.0f + std::cos(3.14159265f * t)); }
}  // namespace oe
