#include "face/jaw_hinges.h"

namespace orator::rig {
namespace {

// The temporomandibular joint relative to the ear canal, in units of the ear's length (top
// 10.1 to lobe 10.5, about 6 cm): the condyle sits about 1.3 cm in front of the canal and
// half a centimetre below it.
constexpr double kCondyleForward = 0.22, kCondyleDown = 0.08;

Eigen::Vector3d point(const std::map<std::string, int>& featurePoints, const Shape& skin, const std::string& name) {
  return skin[size_t(featurePoints.at(name))].cast<double>();
}

Eigen::Isometry3d turnAbout(const Eigen::Vector3d& pivot, double angle) {
  return Eigen::Translation3d(pivot) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) *
         Eigen::Translation3d(-pivot);
}

}  // namespace

Eigen::Isometry3d JawHinges::transform(const JawPose& pose) const {
  return turnAbout(ramus, pose.ramusHinge) * turnAbout(ear, pose.earHinge);
}

JawHinges placeJawHinges(const std::map<std::string, int>& featurePoints, const Shape& skin) {
  auto at = [&](const char* name) { return point(featurePoints, skin, name); };
  // The ear canal opens between the ear's front attachments: upper (10.9 / 10.10) and lobe
  // (10.7 / 10.8); averaging both sides puts the axis point on the midline.
  const Eigen::Vector3d earCanal = 0.25 * (at("10.7") + at("10.8") + at("10.9") + at("10.10"));
  const double earLength = 0.5 * ((at("10.1") - at("10.5")).norm() + (at("10.2") - at("10.6")).norm());
  JawHinges hinges;
  hinges.ear = earCanal + earLength * Eigen::Vector3d(0, -kCondyleDown, kCondyleForward);
  const Eigen::Vector3d jawAngle = 0.5 * (at("2.13") + at("2.14"));
  hinges.ramus = 0.5 * (hinges.ear + jawAngle);
  return hinges;
}

}  // namespace orator::rig
