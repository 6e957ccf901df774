// Where the cylindrical projection is not applied (cavities, samples the scanner missed), a
// vertex keeps the deformed template's position plus a smooth continuation of its projected
// neighbours' corrections, so that there is no step at the edge of a cavity (§III-B: those
// points are "determined fully by the deformed head template").
#pragma once

#include "template/head_template.h"

#include <Eigen/Core>
#include <vector>

namespace orator::rig {

// Vertices at one position form one group (the two chains of the closed lip seam, the corners
// of the openings), compared exactly: the seam's chains are copies of one vertex. group[v] is in
// 0 … groupCount − 1.
struct CoincidentGroups {
  std::vector<int> group;
  int groupCount = 0;
};
CoincidentGroups coincidentGroups(const std::vector<Eigen::Vector3f>& positions);

// The discrete harmonic extension (uniform weights on the skin's edges) of the offsets of the
// fixed vertices to the free ones. A group is one node and gets one offset (the mean of its
// fixed members'), so a closed seam stays closed. A free region that touches no fixed vertex
// gets a zero offset.
std::vector<Eigen::Vector3f> extendOffsetsHarmonically(const QuadMesh& topology, const CoincidentGroups& groups,
                                                       const std::vector<Eigen::Vector3f>& offsets,
                                                       const std::vector<char>& fixed);

}  // namespace orator::rig
