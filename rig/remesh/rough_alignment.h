// §III-B, first step: "the generic head template is first roughly aligned with the data. This
// rough alignment includes a global rotation, translation, and anisotropic scaling, and a
// piecewise constant vertical stretch" (vertical_stretch.h), driven by the features found on
// the scan. A template point p goes to the scanner frame as
//   R · S · (p.x, stretch(p.y), p.z) + t,
// with S = diag(scale): the stretch acts on the template's own heights, so the bands are the
// template's, and the similarity places the stretched head in the scanner.
#pragma once

#include "remesh/vertical_stretch.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace orator::rig {

struct RoughAlignment {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f scale = Eigen::Vector3f::Ones();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  VerticalStretch stretch;

  Eigen::Vector3f stretched(const Eigen::Vector3f& templatePoint) const;
  Eigen::Vector3f apply(const Eigen::Vector3f& templatePoint) const;  // template → scanner frame
  // The global part undone: a scanner point in the frame of the stretched template.
  Eigen::Vector3f toTemplateFrame(const Eigen::Vector3f& scanPoint) const;
};

// A template point and where it was found in the scanner frame.
struct PointMatch {
  Eigen::Vector3f templatePoint = Eigen::Vector3f::Zero();
  Eigen::Vector3f scanPoint = Eigen::Vector3f::Zero();
  float weight = 1;
};

// The global part alone, by weighted least squares with the stretch held: alternating the
// anisotropic scale (linear, per axis, at a fixed rotation) with the rotation and translation
// (Kabsch, at a fixed scale), starting from `start`. Scales stay within [0.5, 2]; an axis along
// which the matches do not spread keeps its scale. Throws std::invalid_argument for fewer than
// three matches or weights that are all zero.
RoughAlignment fitGlobalTransform(const std::vector<PointMatch>& matches, const RoughAlignment& start);

// Where the band boundaries were found in the scanner frame. Without a crown point the band
// above the brows keeps a stretch of 1.
struct BandFeatures {
  std::optional<Eigen::Vector3f> crown;
  Eigen::Vector3f brows, eyes, noseBase, chin;
};

// The whole rough alignment: global fit and band stretch in turn until they agree (the bands
// are measured in the template frame of the current global fit). Throws std::invalid_argument
// if the found bands are not in their anatomical order.
RoughAlignment fitRoughAlignment(const std::vector<PointMatch>& matches, const FaceBands& templateBands,
                                 const BandFeatures& scanBands);

}  // namespace orator::rig
