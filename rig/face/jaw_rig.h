// §IV-B: the lower jaw of one face. "The upper interior and teeth are fixed rigidly to the
// model. The lower interior with its gum, teeth, and tongue follows the jaw motion", which
// the two hinges of jaw_hinges.h model; Fig. 6: the angles are "determined on the basis of
// the prescribed motion for the area surrounding MPEG-4 point 2.10". The skin follows the
// jaw by the weights of jaw_weights.h. docs/face-space.md, "Jaw".
#pragma once

#include "face/jaw_hinges.h"
#include "face/jaw_solver.h"
#include "template/head_template.h"

#include <vector>

namespace orator::rig {

class JawRig {
 public:
  // The area that drives the jaw: the skin vertices within this distance of 2.10 (cm).
  static constexpr float kChinAreaRadius = 1.5f;

  // `neutralSkin`: the face's skin positions in the template's topology, mouth closed (the
  // template's own, a population face or a designed one). Throws std::invalid_argument if
  // its vertex count is not the template's.
  JawRig(const HeadTemplate& head, const Shape& neutralSkin, const JawLimits& limits = {});

  const JawHinges& hinges() const { return hinges_; }
  const JawLimits& limits() const { return limits_; }
  const std::vector<float>& skinWeights() const { return weights_; }
  const std::vector<int>& chinArea() const { return chinArea_; }
  Eigen::Vector3f chinAreaCentroid(const Shape& skin) const;

  // The pose whose chin area moves closest to the neutral centroid plus `displacement` (cm).
  JawSolution solve(const Eigen::Vector3f& displacement) const;

  // The rigid motion of the lower jaw (lower gum, teeth and tongue), for instancing.
  Eigen::Isometry3f lowerJawTransform(const JawPose& pose) const;
  // `skin` (the neutral skin or one already deformed from it) with each vertex turned by
  // its weight's share of both hinge angles; weight-0 vertices are left bit for bit.
  // Throws std::invalid_argument if the vertex count is not the rig's face's.
  Shape deformSkin(const Shape& skin, const JawPose& pose) const;
  // The parts with the lower gum, lower teeth and tongue moved by lowerJawTransform; the
  // upper gum and teeth and the eyes are returned unchanged.
  HeadParts moveParts(const HeadParts& parts, const JawPose& pose) const;

 private:
  JawHinges hinges_;
  JawLimits limits_;
  std::vector<int> chinArea_;
  Eigen::Vector3d neutralChin_;
  std::vector<float> weights_;
};

}  // namespace orator::rig
