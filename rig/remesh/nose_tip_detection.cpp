#include "remesh/nose_tip_detection.h"

#include "remesh/range_curvature.h"

#include <cmath>

namespace orator::rig {
namespace {

constexpr float kSmoothingCm = 0.2f;
constexpr float kFrontHalfAngle = 0.6f;  // radians
constexpr float kDepthWindowCm = 1.0f;
constexpr float kMinimumCurvature = 0.3f;  // cm⁻²
constexpr float kRivalDistanceCm = 1.5f;
constexpr float kPeakRadiusCm = 0.4f;

}  // namespace

std::optional<DetectedPoint> detectNoseTip(const UnrolledFrame& frame) {
  const CylindricalScan& scan = *frame.scan;
  const RangeCurvature curvature = rangeCurvature(scan, kSmoothingCm, frame.faceRadius);
  const auto inFront = [&](int column) { return std::fabs(scan.theta(float(column))) < kFrontHalfAngle; };

  float frontRadius = 0;
  for (int r = 0; r < scan.rows; ++r)
    for (int c = 0; c < scan.columns; ++c)
      if (inFront(c) && std::isfinite(curvature.gaussian.at(r, c)))
        frontRadius = std::max(frontRadius, scan.radiusAt(r, c));
  const auto candidate = [&](int r, int c) {
    const float k = curvature.gaussian.at(r, c), h = curvature.mean.at(r, c);
    return inFront(c) && std::isfinite(k) && k > 0 && h < 0 && scan.radiusAt(r, c) > frontRadius - kDepthWindowCm;
  };

  int bestRow = -1, bestColumn = -1;
  float best = kMinimumCurvature;
  for (int r = 0; r < scan.rows; ++r)
    for (int c = 0; c < scan.columns; ++c)
      if (candidate(r, c) && curvature.gaussian.at(r, c) > best)
        best = curvature.gaussian.at(r, c), bestRow = r, bestColumn = c;
  if (bestRow < 0) return std::nullopt;

  const Eigen::Vector2f peak = frame.toPlane(float(bestRow), float(bestColumn));
  float rival = 0;
  Eigen::Vector2f sum = Eigen::Vector2f::Zero();
  float weight = 0;
  for (int r = 0; r < scan.rows; ++r)
    for (int c = 0; c < scan.columns; ++c) {
      if (!candidate(r, c)) continue;
      const float k = curvature.gaussian.at(r, c);
      const Eigen::Vector2f p = frame.toPlane(float(r), float(c));
      const float distance = (p - peak).norm();
      if (distance > kRivalDistanceCm) rival = std::max(rival, k);
      if (distance < kPeakRadiusCm && k > 0.5f * best) {
        sum += (k - 0.5f * best) * p;
        weight += k - 0.5f * best;
      }
    }
  DetectedPoint tip;
  tip.plane = weight > 0 ? Eigen::Vector2f(sum / weight) : peak;
  const std::optional<Eigen::Vector3f> point = frame.surfacePoint(tip.plane);
  if (!point) return std::nullopt;
  tip.position = *point;
  tip.confidence = 1 - rival / best;
  return tip;
}

}  // namespace orator::rig
