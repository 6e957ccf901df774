// What the feature detectors hand each other: a point found on the unrolled scan
// (scan_channels.h), and the face's own axes there, so that a detector can look "below the
// nose" or "above the pupil" whatever the person's roll in the scanner.
#pragma once

#include <Eigen/Core>

namespace orator::rig {

struct DetectedPoint {
  Eigen::Vector2f plane = Eigen::Vector2f::Zero();     // (a, y) cm on the unrolled scan
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // the scanned point there, scanner frame
  float confidence = 0;                                // 0 … 1
};

// Unit vectors on the unrolled scan: `across` from the right pupil to the left (+X), `up`
// perpendicular to it, towards the crown.
struct FaceAxes {
  Eigen::Vector2f across = Eigen::Vector2f::UnitX();
  Eigen::Vector2f up = Eigen::Vector2f::UnitY();

  static FaceAxes fromPupils(const Eigen::Vector2f& left, const Eigen::Vector2f& right) {
    FaceAxes axes;
    axes.across = (left - right).normalized();
    axes.up = {-axes.across.y(), axes.across.x()};
    return axes;
  }
};

}  // namespace orator::rig
