// §III-B: the nose tip (9.3) as the point of highest Gaussian curvature on the front of the
// range data (range_curvature.h). Among the points that bulge outwards (K > 0, H < 0), near the
// front of the face (within 1 cm of the most forward radius, within ±35° of the front), the
// maximum of K, refined to the curvature-weighted centre of its peak.
#pragma once

#include "remesh/detected_point.h"
#include "remesh/scan_channels.h"

#include <optional>

namespace orator::rig {

// nullopt when nothing on the front of the scan is curved like a nose tip (K < 0.3 cm⁻², a
// sphere of 1.8 cm radius). Confidence: 1 − K of the strongest rival peak (more than 1.5 cm
// away) / K of the tip.
std::optional<DetectedPoint> detectNoseTip(const UnrolledFrame& frame);

}  // namespace orator::rig
