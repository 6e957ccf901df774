#include "face/jaw_rig.h"

#include "face/jaw_weights.h"

#include <stdexcept>
#include <string>

namespace orator::rig {

JawRig::JawRig(const HeadTemplate& head, const Shape& neutralSkin, const JawLimits& limits) : limits_(limits) {
  if (neutralSkin.size() != head.skin.positions.size())
    throw std::invalid_argument("JawRig: the skin has " + std::to_string(neutralSkin.size()) +
                                " vertices, the template " + std::to_string(head.skin.positions.size()));
  hinges_ = placeJawHinges(head.featurePoints, neutralSkin);
  const Eigen::Vector3f chin = neutralSkin[size_t(head.featurePoints.at("2.10"))];
  for (size_t v = 0; v < neutralSkin.size(); ++v)
    if ((neutralSkin[v] - chin).norm() <= kChinAreaRadius) chinArea_.push_back(int(v));
  neutralChin_ = chinAreaCentroid(neutralSkin).cast<double>();
  weights_ = jawSkinWeights(head, neutralSkin, hinges_, chinArea_);
}

Eigen::Vector3f JawRig::chinAreaCentroid(const Shape& skin) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int v : chinArea_) sum += skin[size_t(v)].cast<double>();
  return (sum / double(chinArea_.size())).cast<float>();
}

JawSolution JawRig::solve(const Eigen::Vector3f& displacement) const {
  return solveJawPose(hinges_, limits_, neutralChin_, neutralChin_ + displacement.cast<double>());
}

Eigen::Isometry3f JawRig::lowerJawTransform(const JawPose& pose) const { return hinges_.transform(pose).cast<float>(); }

Shape JawRig::deformSkin(const Shape& skin, const JawPose& pose) const {
  if (skin.size() != weights_.size())
    throw std::invalid_argument("JawRig::deformSkin: the skin has " + std::to_string(skin.size()) +
                                " vertices, the rig's face " + std::to_string(weights_.size()));
  Shape deformed = skin;
  for (size_t v = 0; v < skin.size(); ++v) {
    const double w = weights_[v];
    if (w == 0) continue;
    const JawPose share{w * pose.earHinge, w * pose.ramusHinge};
    deformed[v] = (hinges_.transform(share) * skin[v].cast<double>()).cast<float>();
  }
  return deformed;
}

HeadParts JawRig::moveParts(const HeadParts& parts, const JawPose& pose) const {
  HeadParts moved = parts;
  const Eigen::Isometry3d jaw = hinges_.transform(pose);
  for (PartMesh* part : {&moved.lowerGum, &moved.lowerTeeth, &moved.tongue})
    for (Eigen::Vector3f& p : part->positions) p = (jaw * p.cast<double>()).cast<float>();
  return moved;
}

}  // namespace orator::rig
