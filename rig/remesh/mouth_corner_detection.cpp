#include "remesh/mouth_corner_detection.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace orator::rig {
namespace {

constexpr float kLipRedness = 1.25f;
constexpr float kHalfWidthCm = 4.5f;

}  // namespace

std::optional<MouthCorners> detectMouthCorners(const UnrolledFrame& frame, const ScanChannel& redness,
                                               const SkinReference& skin, const Eigen::Vector2f& upperLip,
                                               const Eigen::Vector2f& lowerLip, const FaceAxes& axes) {
  const float threshold = kLipRedness * skin.redness;
  const int rows = redness.rows, columns = redness.columns;
  const auto isLip = [&](int r, int c) { return std::isfinite(redness.at(r, c)) && redness.at(r, c) >= threshold; };
  const Eigen::Vector2f centre = 0.5f * (upperLip + lowerLip);
  const float halfHeight = 0.5f * (upperLip - lowerLip).norm() + 0.6f;

  // Flood fill from the lip samples on the midline, within a box around the mouth.
  std::vector<char> lip(redness.values.size(), 0);
  std::vector<std::pair<int, int>> stack;
  const int seedsBegin = int(std::floor(frame.toGrid(upperLip).x())),
            seedsEnd = int(std::ceil(frame.toGrid(lowerLip).x()));
  const int seedColumn = int(std::lround(frame.toGrid(centre).y())) % columns;
  for (int r = std::max(seedsBegin, 0); r <= std::min(seedsEnd, rows - 1); ++r)
    if (isLip(r, seedColumn)) stack.push_back({r, seedColumn});
  double redSum = 0;
  int count = 0;
  while (!stack.empty()) {
    const auto [r, c] = stack.back();
    stack.pop_back();
    const std::size_t index = std::size_t(r) * std::size_t(columns) + std::size_t(c);
    if (lip[index]) continue;
    const Eigen::Vector2f d = frame.toPlane(float(r), float(c)) - centre;
    if (std::fabs(d.dot(axes.across)) > kHalfWidthCm || std::fabs(d.dot(axes.up)) > halfHeight) continue;
    lip[index] = 1;
    redSum += redness.at(r, c);
    ++count;
    for (const auto& [dr, dc] : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int rr = r + dr, cc = (c + dc + columns) % columns;
      if (rr >= 0 && rr < rows && !lip[std::size_t(rr) * std::size_t(columns) + std::size_t(cc)] && isLip(rr, cc))
        stack.push_back({rr, cc});
    }
  }
  if (count < 20) return std::nullopt;

  // The extreme lip samples along `across`, one per end; the corner's height is the mean of the
  // lip samples within half a sample of the extreme.
  float lo = 0, hi = 0;
  for (std::size_t i = 0; i < lip.size(); ++i)
    if (lip[i]) {
      const float u =
          (frame.toPlane(float(i / std::size_t(columns)), float(i % std::size_t(columns))) - centre).dot(axes.across);
      lo = std::min(lo, u), hi = std::max(hi, u);
    }
  const float slack = 0.5f / frame.columnsPerCm();
  const auto cornerAt = [&](float extreme) -> std::optional<DetectedPoint> {
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    int n = 0;
    for (std::size_t i = 0; i < lip.size(); ++i) {
      if (!lip[i]) continue;
      const Eigen::Vector2f p = frame.toPlane(float(i / std::size_t(columns)), float(i % std::size_t(columns)));
      if (std::fabs((p - centre).dot(axes.across) - extreme) <= slack) sum += p, ++n;
    }
    DetectedPoint corner;
    corner.plane = sum / float(n);
    const std::optional<Eigen::Vector3f> point = frame.surfacePoint(corner.plane);
    if (!point) return std::nullopt;
    corner.position = *point;
    corner.confidence = std::clamp((float(redSum / count) / skin.redness - kLipRedness) / 0.2f, 0.f, 1.f);
    return corner;
  };
  const std::optional<DetectedPoint> left = cornerAt(hi), right = cornerAt(lo);
  if (!left || !right) return std::nullopt;
  return MouthCorners{*left, *right};
}

}  // namespace orator::rig
