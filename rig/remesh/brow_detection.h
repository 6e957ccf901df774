// A texture cue: the brows (4.3 left, 4.4 right) as the darkness-weighted centre of the dark
// band straight above each pupil. Along the face's `up` axis from 0.6 to 4 cm above the pupil
// (below the hairline), averaged over a strip 1 cm wide, darkness is 1 − luminance / skin
// luminance; samples darker than the skin by more than a quarter count, by how much more.
#pragma once

#include "remesh/detected_point.h"
#include "remesh/scan_channels.h"
#include "remesh/skin_reference.h"

#include <optional>

namespace orator::rig {

// Confidence: the band's peak darkness, mapped from 0.25 (0) to 0.45 (1).
std::optional<DetectedPoint> detectBrow(const UnrolledFrame& frame, const ScanChannel& luminance,
                                        const SkinReference& skin, const Eigen::Vector2f& pupil, const FaceAxes& axes);

}  // namespace orator::rig
