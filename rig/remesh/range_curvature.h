// §III-B, fig. 3: "the tip of the nose (MPEG-4 FP 9.3) is found as an area of particularly high
// Gaussian curvature". The curvature of the scanned surface S(θ, y) = (r sin θ, y, r cos θ),
// from the first and second fundamental forms by central differences on the range map after
// Gaussian smoothing (the scan of a polygonal face has its curvature on the vertices and
// edges; smoothing spreads it over the area the paper speaks of).
#pragma once

#include "remesh/scan_channels.h"

namespace orator::rig {

struct RangeCurvature {
  ScanChannel gaussian;  // K, cm⁻²; NaN where a neighbour is missing
  ScanChannel mean;      // H, cm⁻¹, with the outward normal: negative where the surface bulges out
};

// smoothingCm: the standard deviation of the smoothing, in centimetres on the surface
// (converted to samples at faceRadius, the radius of the face).
RangeCurvature rangeCurvature(const CylindricalScan& scan, float smoothingCm, float faceRadius);

}  // namespace orator::rig
