// Shape cues along the face's midline: the profile r(s) from the nose tip down, along the face's
// `up` axis (detected_point.h). Its alternating extrema are the nose base (subnasale 9.15, the
// deepest point under the tip), the upper lip (8.1, most forward), the mouth (the gap the
// scanner cannot see into, or the deepest point between the lips), the lower lip (8.2, most
// forward) and, past the labiomental fold, the chin (2.10, most forward). Each is searched in a
// window after the one before, sized for adult faces. The mouth only places the lower lip's
// window: where the scanner sees between the lips varies too much to anchor the seam.
#pragma once

#include "remesh/detected_point.h"
#include "remesh/scan_channels.h"

#include <optional>
#include <string>

namespace orator::rig {

struct MidlineProfile {
  DetectedPoint noseBase, upperLip, lowerLip, chin;
};

// Throws nothing; on failure returns nullopt and says which point in `failure`. Confidence:
// the extremum's depth relative to its neighbours, over 2 mm, capped at 1.
std::optional<MidlineProfile> detectMidlineProfile(const UnrolledFrame& frame, const Eigen::Vector2f& noseTip,
                                                   const FaceAxes& axes, std::string& failure);

}  // namespace orator::rig
