#include "remesh/brow_detection.h"

#include <algorithm>
#include <cmath>

namespace orator::rig {
namespace {

constexpr float kFromCm = 0.6f, kToCm = 4.0f, kStepCm = 0.02f, kHalfStripCm = 0.5f;
constexpr float kDarkness = 0.25f;

}  // namespace

std::optional<DetectedPoint> detectBrow(const UnrolledFrame& frame, const ScanChannel& luminance,
                                        const SkinReference& skin, const Eigen::Vector2f& pupil, const FaceAxes& axes) {
  double sum = 0, weight = 0;
  float peak = 0;
  for (float s = kFromCm; s <= kToCm; s += kStepCm) {
    float total = 0;
    int n = 0;
    for (float u = -kHalfStripCm; u <= kHalfStripCm; u += kStepCm * 2) {
      const Eigen::Vector2f grid = frame.toGrid(pupil + s * axes.up + u * axes.across);
      const std::optional<float> l = luminance.sample(grid.x(), grid.y());
      if (l) total += *l, ++n;
    }
    if (n == 0) continue;
    const float darkness = 1 - total / float(n) / skin.luminance;
    peak = std::max(peak, darkness);
    if (darkness > kDarkness) sum += double(darkness - kDarkness) * s, weight += darkness - kDarkness;
  }
  if (weight <= 0) return std::nullopt;
  DetectedPoint brow;
  brow.plane = pupil + float(sum / weight) * axes.up;
  const std::optional<Eigen::Vector3f> point = frame.surfacePoint(brow.plane);
  if (!point) return std::nullopt;
  brow.position = *point;
  brow.confidence = std::clamp((peak - kDarkness) / 0.2f, 0.f, 1.f);
  return brow;
}

}  // namespace orator::rig
