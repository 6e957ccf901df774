// A simulated cylindrical scanner: the range map and texture that a Cyberware-style head
// scanner would record of a triangle mesh. It is how the synthetic population gets its scans
// (scan_synthesis.h), and how a scan delivered as a mesh (OBJ, PLY) is brought to the same
// cylindrical form before remeshing, so the Remeshing Tool has one input.
//
// Each sample (θ, y) casts the scanner's ray from outside towards the axis and records the
// first surface it meets: the largest radius at which the horizontal half-line from the axis
// at height y, direction (sin θ, 0, cos θ), crosses the mesh. Samples the ray meets at a
// grazing angle (a surface nearly parallel to the ray, such as the top of the head seen from
// the side) are left empty, as a real triangulation scanner leaves them.
#pragma once

#include "scan/cylindrical_scan.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace orator::rig {

struct ScannerSettings {
  int columns = 512;     // ~1.2 mm at a 10 cm radius
  int rows = 512;        // ~0.7 mm over the default height
  float yTop = 15;       // cm, scanner frame
  float yBottom = -21;   // cm
  // Samples whose surface normal is more than this angle from the ray are left empty.
  float maxGrazingAngleDegrees = 80;
  float rangeNoise = 0;  // cm, standard deviation of Gaussian noise added to each range sample
  std::uint64_t noiseSeed = 1;
};

struct ScannedTriangles {
  std::vector<Eigen::Vector3f> positions;        // scanner frame, cm
  std::vector<std::array<int, 3>> triangles;     // indices into positions
  std::vector<std::array<Eigen::Vector3f, 3>> cornerColors;  // one colour per triangle corner
};

CylindricalScan scanTriangles(const ScannedTriangles& mesh, const ScannerSettings& settings);

}  // namespace orator::rig
