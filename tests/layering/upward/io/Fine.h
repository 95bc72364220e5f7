#pragma once
// A file of a high layer that includes a lower one, as allowed.
#include "core/voxel/Upward.h"
