// The rough alignment refined on the range data (§III-B step 1 takes its features "largely
// automatically"; the range data then settle what a dozen frontal points cannot: the depth and
// width of the head, its height above the brows). Each round matches the template's usable
// vertices, as the current alignment places them, to the scan along the scanner's rays, each
// to the scan's tangent plane where its ray meets it (point to plane, so that sloping parts
// such as the top of the skull and the underside of the jaw tell heights, not only radii),
// and refits with the feature matches, the ray matches together weighing `surfaceShare` times
// as much as the features.
#pragma once

#include "remesh/rough_alignment.h"
#include "scan/cylindrical_scan.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace orator::rig {

struct FaceBandMatch {
  FaceBands templateBands;
  BandFeatures scanBands;
};

// With `bands`, the whole rough alignment (global part and band stretch) is refitted each
// round; without, the global part alone, and the stretch of `start` is kept.
RoughAlignment refineOnRange(const CylindricalScan& scan, const std::vector<Eigen::Vector3f>& templatePoints,
                             const std::vector<char>& usable, const std::vector<PointMatch>& features,
                             const RoughAlignment& start, const std::optional<FaceBandMatch>& bands,
                             float surfaceShare);

}  // namespace orator::rig
