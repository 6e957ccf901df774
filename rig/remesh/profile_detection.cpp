#include "remesh/profile_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace orator::rig {
namespace {

constexpr float kStepCm = 0.02f;
constexpr float kLengthCm = 8.0f;

struct Profile {
  std::vector<float> radius;  // NaN where missing
  int index(float s) const { return std::clamp(int(std::lround(s / kStepCm)), 0, int(radius.size()) - 1); }
};

// The extremum of the profile over [from, to] cm: the largest radius (forward) or the smallest.
std::optional<int> extremum(const Profile& p, float from, float to, bool forward) {
  std::optional<int> best;
  for (int i = p.index(from); i <= p.index(to); ++i) {
    const float r = p.radius[size_t(i)];
    if (!std::isfinite(r)) continue;
    if (!best || (forward ? r > p.radius[size_t(*best)] : r < p.radius[size_t(*best)])) best = i;
  }
  return best;
}

float depthConfidence(float centre, float neighbourA, float neighbourB, bool forward) {
  const float depth = forward ? centre - std::max(neighbourA, neighbourB) : std::min(neighbourA, neighbourB) - centre;
  return std::isfinite(depth) ? std::clamp(depth / 0.2f, 0.f, 1.f) : 0.f;
}

}  // namespace

std::optional<MidlineProfile> detectMidlineProfile(const UnrolledFrame& frame, const Eigen::Vector2f& noseTip,
                                                   const FaceAxes& axes, std::string& failure) {
  const auto planeAt = [&](float s) -> Eigen::Vector2f { return noseTip - s * axes.up; };
  Profile profile;
  for (float s = 0; s <= kLengthCm; s += kStepCm) {
    const Eigen::Vector2f q = planeAt(s);
    const std::optional<float> r = frame.scan->interpolatedRadius(q.x() / frame.faceRadius, q.y());
    profile.radius.push_back(r ? *r : std::numeric_limits<float>::quiet_NaN());
  }
  const float tipRadius = profile.radius.front();
  const auto fail = [&](const char* what) {
    failure = what;
    return std::optional<MidlineProfile>();
  };
  const auto s = [&](int i) { return float(i) * kStepCm; };
  const auto r = [&](int i) { return profile.radius[size_t(i)]; };

  const std::optional<int> noseBase = extremum(profile, 0.3f, 2.2f, false);
  if (!noseBase) return fail("nose base (9.15)");
  const std::optional<int> upperLip = extremum(profile, s(*noseBase) + 0.2f, s(*noseBase) + 2.2f, true);
  if (!upperLip) return fail("upper lip (8.1)");
  const int mouthBegin = profile.index(s(*upperLip) + 0.1f), mouthEnd = profile.index(s(*upperLip) + 2.0f);
  int gapBegin = -1, gapEnd = -1;
  for (int i = mouthBegin; i <= mouthEnd; ++i)
    if (!std::isfinite(r(i))) {
      if (gapBegin < 0) gapBegin = i;
      gapEnd = i;
    } else if (gapBegin >= 0) {
      break;
    }
  // Where the lips meet: the edges of the gap, or the deepest point.
  int beforeMouth = std::max(gapBegin - 1, 0), afterMouth = std::min(gapEnd + 1, int(profile.radius.size()) - 1);
  if (gapBegin < 0) {
    const std::optional<int> deepest = extremum(profile, s(mouthBegin), s(mouthEnd), false);
    if (!deepest) return fail("mouth");
    beforeMouth = afterMouth = *deepest;
  }
  const std::optional<int> lowerLip = extremum(profile, s(afterMouth) + 0.1f, s(afterMouth) + 1.8f, true);
  if (!lowerLip) return fail("lower lip (8.2)");
  const std::optional<int> fold = extremum(profile, s(*lowerLip) + 0.2f, s(*lowerLip) + 2.5f, false);
  if (!fold) return fail("chin (2.10)");
  const std::optional<int> chin = extremum(profile, s(*fold) + 0.2f, s(*fold) + 3.0f, true);
  if (!chin) return fail("chin (2.10)");

  const auto point = [&](int i, float confidence) {
    DetectedPoint p;
    p.plane = planeAt(s(i));
    const std::optional<Eigen::Vector3f> q = frame.surfacePoint(p.plane);
    p.position = q ? *q : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
    p.confidence = confidence;
    return p;
  };
  MidlineProfile m;
  m.noseBase = point(*noseBase, depthConfidence(r(*noseBase), tipRadius, r(*upperLip), false));
  m.upperLip = point(*upperLip, depthConfidence(r(*upperLip), r(*noseBase), r(beforeMouth), true));
  m.lowerLip = point(*lowerLip, depthConfidence(r(*lowerLip), r(afterMouth), r(*fold), true));
  m.chin = point(*chin, depthConfidence(r(*chin), r(*fold), r(profile.index(s(*chin) + 1.5f)), true));
  for (const DetectedPoint* p : {&m.noseBase, &m.upperLip, &m.lowerLip, &m.chin})
    if (!p->position.allFinite()) return fail("surface at its extrema");
  return m;
}

}  // namespace orator::rig
