#include "remesh/feature_detection.h"

#include "remesh/brow_detection.h"
#include "remesh/mouth_corner_detection.h"
#include "remesh/nose_tip_detection.h"
#include "remesh/profile_detection.h"
#include "remesh/pupil_detection.h"
#include "remesh/skin_reference.h"

#include <algorithm>
#include <cmath>

namespace orator::rig {
namespace {

// The radius the unrolled frame measures with: the median radius of the front of the scan.
float frontRadius(const CylindricalScan& scan) {
  std::vector<float> radii;
  for (int r = 0; r < scan.rows; ++r)
    for (int c = 0; c < scan.columns; ++c)
      if (std::fabs(scan.theta(float(c))) < 0.5f && scan.valid(r, c)) radii.push_back(scan.radiusAt(r, c));
  if (radii.empty()) throw FeatureNotFoundError("9.3", "the front of the scan (|θ| < 30°) has no range data");
  std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(radii.size() / 2), radii.end());
  return radii[radii.size() / 2];
}

class Detection {
 public:
  Detection(const CylindricalScan& scan, const std::map<std::string, Eigen::Vector3f>& overrides)
      : overrides_(overrides), frame_{&scan, frontRadius(scan)} {}

  // The overridden point if there is one, else the detector's; records it under `name`.
  template <class Detect>
  DetectedPoint find(const std::string& name, const std::string& cue, const std::string& failure, Detect detect) {
    const auto given = overrides_.find(name);
    if (given != overrides_.end()) {
      const Eigen::Vector3f& p = given->second;
      features_[name] = {p, 1, "sidecar", FeatureSource::overridden};
      return {Eigen::Vector2f(frame_.faceRadius * std::atan2(p.x(), p.z()), p.y()), p, 1};
    }
    const std::optional<DetectedPoint> found = detect();
    if (!found) throw FeatureNotFoundError(name, failure);
    features_[name] = {found->position, found->confidence, cue, FeatureSource::detected};
    return *found;
  }

  const UnrolledFrame& frame() const { return frame_; }
  FeatureSet take() { return std::move(features_); }

 private:
  const std::map<std::string, Eigen::Vector3f>& overrides_;
  UnrolledFrame frame_;
  FeatureSet features_;
};

}  // namespace

FeatureNotFoundError::FeatureNotFoundError(const std::string& feature, const std::string& reason)
    : std::runtime_error("feature point " + feature + " not found (" + reason +
                         "); give it in the scan's .features.yaml sidecar"),
      feature_(feature) {}

const std::vector<std::string>& detectedFeatureNames() {
  static const std::vector<std::string> names = {"9.3",  "3.5", "3.6", "9.15", "8.1", "8.2",
                                                 "2.10", "8.3", "8.4", "4.3",  "4.4"};
  return names;
}

FeatureSet detectFeatures(const CylindricalScan& scan, const std::map<std::string, Eigen::Vector3f>& overrides) {
  Detection d(scan, overrides);
  const UnrolledFrame& frame = d.frame();
  const DetectedPoint tip = d.find("9.3", "range: Gaussian-curvature maximum",
                                   "no point of high Gaussian curvature on the front of the range data",
                                   [&] { return detectNoseTip(frame); });

  std::optional<PupilSearch> pupils;
  const auto searchPupils = [&]() -> const PupilSearch& {
    if (!pupils) pupils = detectPupils(frame, tip.plane);
    return *pupils;
  };
  const char* pupilCue = "texture: darkest round blob above the nose";
  const char* pupilFailure = "no dark round blob in the texture 2-6 cm above the nose tip";
  const DetectedPoint left = d.find("3.5", pupilCue, pupilFailure, [&] { return searchPupils().left; });
  const DetectedPoint right = d.find("3.6", pupilCue, pupilFailure, [&] { return searchPupils().right; });
  const FaceAxes axes = FaceAxes::fromPupils(left.plane, right.plane);

  // The profile is searched once, by the first of its points that is not overridden.
  std::optional<std::optional<MidlineProfile>> profile;
  std::string profileFailure;
  const auto fromProfile = [&](const char* name, const char* cue, DetectedPoint MidlineProfile::*member) {
    return d.find(name, cue, "", [&]() -> std::optional<DetectedPoint> {
      if (!profile) profile = detectMidlineProfile(frame, tip.plane, axes, profileFailure);
      if (!*profile)
        throw FeatureNotFoundError(name, "the midline profile below the nose tip has no clear " + profileFailure);
      return **profile.*member;
    });
  };
  fromProfile("9.15", "range: midline profile, deepest point under the nose tip", &MidlineProfile::noseBase);
  const DetectedPoint upperLip =
      fromProfile("8.1", "range: midline profile, most forward point of the upper lip", &MidlineProfile::upperLip);
  const DetectedPoint lowerLip =
      fromProfile("8.2", "range: midline profile, most forward point of the lower lip", &MidlineProfile::lowerLip);
  fromProfile("2.10", "range: midline profile, most forward point of the chin", &MidlineProfile::chin);

  const ScanChannel luminance = luminanceChannel(scan), redness = rednessChannel(scan);
  const std::optional<SkinReference> skin = measureSkin(frame, luminance, redness, tip.plane);
  std::optional<std::optional<MouthCorners>> corners;
  const auto corner = [&](DetectedPoint MouthCorners::*member) {
    return [&, member]() -> std::optional<DetectedPoint> {
      if (!corners)
        corners = skin ? detectMouthCorners(frame, redness, *skin, upperLip.plane, lowerLip.plane, axes) : std::nullopt;
      if (!*corners) return std::nullopt;
      return **corners.*member;
    };
  };
  const char* cornerCue = "texture: end of the lips' colour";
  const char* cornerFailure = "no lip-coloured region between the upper and lower lip";
  d.find("8.3", cornerCue, cornerFailure, corner(&MouthCorners::left));
  d.find("8.4", cornerCue, cornerFailure, corner(&MouthCorners::right));

  const char* browCue = "texture: dark band above the pupil";
  const char* browFailure = "no dark band in the texture 0.6-4 cm above the pupil";
  d.find("4.3", browCue, browFailure,
         [&] { return skin ? detectBrow(frame, luminance, *skin, left.plane, axes) : std::nullopt; });
  d.find("4.4", browCue, browFailure,
         [&] { return skin ? detectBrow(frame, luminance, *skin, right.plane, axes) : std::nullopt; });
  return d.take();
}

}  // namespace orator::rig
