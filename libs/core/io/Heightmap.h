#pragma once
// Heightmap import (8- or 16-bit grayscale PNG, Unity-style RAW16) and export (16-bit PNG of the top
// surface plus an 8-bit material map). Bad files give a message, never a partial world.
#include <memory>
#include <string>

#include "core/scene/Scene.h"
#include "core/voxel/generators/HeightmapGenerator.h"

namespace oe {

Result<HeightField> readHeightmapPng(const std::string& path);
// Little-endian 16-bit samples, width x height, no header (Unity's "RAW 16-bit, Windows" order).
Result<HeightField> readHeightmapRaw16(const std::string& path, int width, int height);

// A world whose surface follows the field: heightVoxels for the brightest value, cellVoxels
// between neighbouring pixels (both > 0 and finite).
Result<Scene> worldFromHeightmap(const HeightField& field, float heightVoxels, float cellVoxels);

// Writes the top surface of every column as a 16-bit grayscale PNG (0 = the world's floor,
// 65535 = its ceiling) and, if splatPath is not empty, the material id of the top voxel as an
// 8-bit grayscale PNG of the same size.
Status exportHeightmap(const World& world, const std::string& path, const std::string& splatPath);

}  // namespace oe
