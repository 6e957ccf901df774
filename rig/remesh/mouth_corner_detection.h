// A texture cue: the mouth corners (8.3 left, 8.4 right) are the ends of the lips' colour. The
// lips are the samples redder than the skin by more than a quarter (R / G ≥ 1.25 × the skin's;
// lips are about 1.5 ×), connected to the midline between the upper and lower lip; each corner
// is the lip sample furthest along the face's `across` axis, at the mean height of the lip
// samples in its column.
#pragma once

#include "remesh/detected_point.h"
#include "remesh/scan_channels.h"
#include "remesh/skin_reference.h"

#include <optional>

namespace orator::rig {

struct MouthCorners {
  DetectedPoint left, right;
};

// `upperLip`, `lowerLip`: the midline points (profile_detection.h). Confidence: the lips'
// redness over the skin's, mapped from 1.25 (0) to 1.45 (1).
std::optional<MouthCorners> detectMouthCorners(const UnrolledFrame& frame, const ScanChannel& redness,
                                               const SkinReference& skin, const Eigen::Vector2f& upperLip,
                                               const Eigen::Vector2f& lowerLip, const FaceAxes& axes);

}  // namespace orator::rig
