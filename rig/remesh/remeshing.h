// The Remeshing Tool of §III-B: the generic head template fitted to a cylindrical scan, so that
// every scanned face has the template's topology (for Face Space, §IV-A).
//   1. features on the scan (feature_detection.h), or from the sidecar (feature_overrides.h);
//   2. rough alignment (rough_alignment.h): rotation, translation, anisotropic scale and the
//      four-band vertical stretch from the features, then refined on the range data (the
//      template's visible vertices matched to the scan along the scanner's rays, weighted so the
//      features still dominate);
//   3. RBF interpolation (rbf_network.h) of the features' remaining offsets over the skin:
//      exponential kernels at anchors on strongly curved parts of the scan, smooth wide ones
//      elsewhere, and zero-offset anchors on the head away from the face so that the field stays
//      local to the features;
//   4. cylindrical projection (cylindrical_projection.h) onto the scan, except in the cavities
//      (nostril_cavity, mouth_cavity, eye_socket) and at vertices the scanner cannot see.
// docs/remeshing.md.
#pragma once

#include "remesh/feature_detection.h"
#include "remesh/rough_alignment.h"
#include "scan/cylindrical_scan.h"
#include "template/head_template.h"

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace orator::rig {

struct RemeshDiagnostics {
  int projectedVertices = 0;  // took the scan's radius
  int cavityVertices = 0;     // in a cavity or hidden from the scanner: left to the template
  int missingVertices = 0;    // projectable, but the scan had no sample there
  int rbfAnchors = 0, exponentialAnchors = 0;
  double rmsFeatureResidualMm = 0;  // features after the rough alignment, before the RBF step
};

struct RemeshResult {
  std::vector<Eigen::Vector3f> skin;  // the template's topology, scanner frame
  // Scanner frame → template frame: the rough alignment's rotation and translation undone (the
  // person keeps their own size and shape), p ↦ rotation · p + translation.
  Eigen::Matrix3f toTemplateRotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f toTemplateTranslation = Eigen::Vector3f::Zero();
  FeatureSet features;  // those used, detected or overridden, scanner frame
  RoughAlignment alignment;
  RemeshDiagnostics diagnostics;

  std::vector<Eigen::Vector3f> skinInTemplateFrame() const;
  // The fitted MPEG-4 points in the scanner frame: the skin's feature vertices, and the pupils
  // 3.5 / 3.6 as found (they are on the eyeballs, not on the skin).
  std::map<std::string, Eigen::Vector3f> featurePoints(const HeadTemplate& head) const;
};

// `overrides`: feature points in the scanner frame (feature_overrides.h), used instead of
// detection; any template feature point may be given, not only the detected ones. Throws
// FeatureNotFoundError when a feature cannot be found and is not overridden, and
// std::invalid_argument when the features found are not in a face's order.
RemeshResult remeshScan(const CylindricalScan& scan, const HeadTemplate& head,
                        const std::map<std::string, Eigen::Vector3f>& overrides = {});

}  // namespace orator::rig
