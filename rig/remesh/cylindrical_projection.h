// §III-B, end of the second step: "This step also projects the interpolated points onto the
// extracted 3D surface ... via a cylindrical mapping by imposing the range data available from
// the cylindrical scan. This mapping is not carried out for a small subset of points which lie
// in a cavity (like the nostrils)". A projected vertex keeps its angle θ and height y in the
// scanner frame and takes the scan's radius r(θ, y). The others keep the deformed template's
// position, moved along their normal by the harmonic continuation (offset_extension.h) of
// their neighbours' corrections along theirs, so there is no step at a cavity's edge. Along the
// normal rather than the ray: on the unscanned top of the head a horizontal step would slide
// the crown sideways.
#pragma once

#include "scan/cylindrical_scan.h"
#include "template/head_template.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace orator::rig {

// The point of the scanned surface on the scanner's ray through q: same θ and y, the scan's
// radius. nullopt where the scan has no sample, or where the scanned radius differs from q's by
// more than maxRadialStep (cm): then the scan is not seeing the part of the face q is on.
std::optional<Eigen::Vector3f> pointOnScannerRay(const CylindricalScan& scan, const Eigen::Vector3f& q,
                                                 float maxRadialStep);

// The scanned surface's outward unit normal at (θ, y), from the raw range by central
// differences over one sample; nullopt next to a missing sample.
std::optional<Eigen::Vector3f> scanNormalAt(const CylindricalScan& scan, float theta, float y);

struct CylindricalProjection {
  std::vector<Eigen::Vector3f> positions;  // scanner frame
  std::vector<char> projected;             // per vertex: took the scan's radius
};

// `deformed`: the interpolated skin in the scanner frame, in `topology`'s connectivity.
// `projectable`: per vertex, false for cavities and points the scanner cannot see. A
// projectable vertex is still left to the deformed template when pointOnScannerRay finds
// nothing for it. Vertices that coincide in `weldPositions` (the template's rest positions)
// move together.
CylindricalProjection projectOntoScan(const CylindricalScan& scan, const QuadMesh& topology,
                                      const std::vector<Eigen::Vector3f>& weldPositions,
                                      const std::vector<Eigen::Vector3f>& deformed,
                                      const std::vector<char>& projectable, float maxRadialStep);

}  // namespace orator::rig
