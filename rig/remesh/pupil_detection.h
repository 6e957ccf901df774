// §III-B: "the pupils (MPEG-4 FP 3.5, 3.6) are located by resorting to the texture". A pupil is
// the darkest round blob above the nose: in a window 2–6 cm above the nose tip and 1.2–5.5 cm
// to each side, the sample whose disc (0.17 cm, a pupil's radius) is darkest relative to the
// ring around it (0.35–0.6 cm, the iris), refined to the darkness-weighted centre of the disc.
// Contrast rather than absolute darkness, so that dark skin and dark brows do not pass for
// pupils.
#pragma once

#include "remesh/detected_point.h"
#include "remesh/scan_channels.h"

#include <optional>

namespace orator::rig {

// The person's left is +X (larger θ). Either pupil may be missing; confidence is the disc's contrast to its ring,
// (ring − disc) / ring; below 0.4 the pupil is reported missing.
struct PupilSearch {
  std::optional<DetectedPoint> left, right;
};

PupilSearch detectPupils(const UnrolledFrame& frame, const Eigen::Vector2f& noseTip);

}  // namespace orator::rig
