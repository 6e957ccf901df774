// Stanford PLY meshes (ASCII, binary little- and big-endian), the other common export of
// structured-light and photogrammetry scanners: vertex x, y, z (and red, green, blue if
// present, as 0–255 integers or 0–1 floats, taken as sRGB-encoded) and faces as vertex-index
// lists, fan-triangulated. Other elements and properties are skipped.
#pragma once

#include "scan/mesh_scanning.h"

#include <filesystem>

namespace orator::rig {

// Throws ScanFileError (scan_exr_io.h) naming the file, and the header line or element index.
ScannedTriangles readPlyMesh(const std::filesystem::path& path);

}  // namespace orator::rig
