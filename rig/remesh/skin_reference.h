// The person's own skin in the scan's texture: the median luminance and redness on the cheeks
// beside the nose (2–4.5 cm to either side of the nose tip, ±1.5 cm in height). The texture
// cues are measured against it, so they work for light and dark skin alike.
#pragma once

#include "remesh/scan_channels.h"

#include <optional>

namespace orator::rig {

struct SkinReference {
  float luminance = 0;
  float redness = 0;  // R / G
};

std::optional<SkinReference> measureSkin(const UnrolledFrame& frame, const ScanChannel& luminance,
                                         const ScanChannel& redness, const Eigen::Vector2f& noseTip);

}  // namespace orator::rig
