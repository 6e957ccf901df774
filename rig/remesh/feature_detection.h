// §III-B: "Both shape and texture cues are used to locate the features." The features the
// rough alignment and the RBF network are driven by, found automatically on a cylindrical scan,
// each by one cue:
//   9.3   nose tip        shape: Gaussian-curvature maximum (nose_tip_detection.h)
//   3.5   left pupil      texture: darkest round blob (pupil_detection.h)
//   3.6   right pupil
//   9.15  nose base       shape: midline profile, deepest point under the tip (profile_detection.h)
//   8.1   upper lip       shape: midline profile, most forward
//   8.2   lower lip       shape: midline profile, most forward
//   2.10  chin            shape: midline profile, most forward past the labiomental fold
//   8.3   left mouth corner   texture: end of the lips' colour (mouth_corner_detection.h)
//   8.4   right mouth corner
//   4.3   left brow       texture: dark band above the pupil (brow_detection.h)
//   4.4   right brow
// Each detector looks relative to the ones before it (the pupils above the nose tip, the
// profile along the face's axis through the pupils, ...). A point given in `overrides` (the
// sidecar, feature_overrides.h) is not searched for: the given position is used, and the
// detectors after it start from it.
#pragma once

#include "scan/cylindrical_scan.h"

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace orator::rig {

enum class FeatureSource { detected, overridden };

struct FeaturePoint {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // scanner frame, cm
  float confidence = 0;                                // 0 … 1; 1 for an override
  std::string cue;                                     // how it was found
  FeatureSource source = FeatureSource::detected;
};

using FeatureSet = std::map<std::string, FeaturePoint>;  // by MPEG-4 name

// A feature the detectors could not find; what() names it and the cue that failed, and says
// that the sidecar can give it.
class FeatureNotFoundError : public std::runtime_error {
 public:
  FeatureNotFoundError(const std::string& feature, const std::string& reason);
  const std::string& feature() const { return feature_; }

 private:
  std::string feature_;
};

// The names above, in detection order.
const std::vector<std::string>& detectedFeatureNames();

// Throws FeatureNotFoundError.
FeatureSet detectFeatures(const CylindricalScan& scan, const std::map<std::string, Eigen::Vector3f>& overrides = {});

}  // namespace orator::rig
