#include "remesh/pupil_detection.h"

#include <cmath>
#include <vector>

namespace orator::rig {
namespace {

constexpr float kPupilRadiusCm = 0.17f, kRingInnerCm = 0.35f, kRingOuterCm = 0.6f;
constexpr float kAboveTipLowCm = 2.0f, kAboveTipHighCm = 6.0f;
constexpr float kAsideLowCm = 1.2f, kAsideHighCm = 5.5f;
constexpr float kMinimumContrast = 0.4f;

struct Offset {
  int row, column;
};

// Grid offsets within [inner, outer) cm of a sample.
std::vector<Offset> ring(const UnrolledFrame& frame, float inner, float outer) {
  std::vector<Offset> offsets;
  const int rows = int(std::ceil(outer * frame.rowsPerCm())), columns = int(std::ceil(outer * frame.columnsPerCm()));
  for (int dr = -rows; dr <= rows; ++dr)
    for (int dc = -columns; dc <= columns; ++dc) {
      const float d = std::hypot(dr / frame.rowsPerCm(), dc / frame.columnsPerCm());
      if (d >= inner && d < outer) offsets.push_back({dr, dc});
    }
  return offsets;
}

std::optional<DetectedPoint> darkestBlob(const UnrolledFrame& frame, const ScanChannel& luminance,
                                         const Eigen::Vector2f& noseTip, float side) {
  const std::vector<Offset> disc = ring(frame, 0, kPupilRadiusCm), annulus = ring(frame, kRingInnerCm, kRingOuterCm);
  const auto meanOver = [&](const std::vector<Offset>& offsets, int row, int column, float& mean) {
    float sum = 0;
    int n = 0;
    for (const Offset& o : offsets) {
      const int r = row + o.row, c = ((column + o.column) % luminance.columns + luminance.columns) % luminance.columns;
      if (r < 0 || r >= luminance.rows || !std::isfinite(luminance.at(r, c))) continue;
      sum += luminance.at(r, c), ++n;
    }
    mean = n > 0 ? sum / float(n) : 0;
    return 2 * n > int(offsets.size());  // most of the disc or ring must be seen
  };

  const Eigen::Vector2f low(noseTip.x() + side * kAsideLowCm, noseTip.y() + kAboveTipLowCm),
      high(noseTip.x() + side * kAsideHighCm, noseTip.y() + kAboveTipHighCm);
  const Eigen::Vector2f a = frame.toGrid(low), b = frame.toGrid(high);
  const int rowBegin = int(std::min(a.x(), b.x())), rowEnd = int(std::max(a.x(), b.x()));
  const int columnBegin = int(std::min(a.y(), b.y())), columnEnd = int(std::max(a.y(), b.y()));
  float bestContrast = kMinimumContrast, bestRing = 0;
  int bestRow = -1, bestColumn = -1;
  for (int r = std::max(rowBegin, 0); r <= std::min(rowEnd, luminance.rows - 1); ++r)
    for (int c = columnBegin; c <= columnEnd; ++c) {
      const int cw = (c % luminance.columns + luminance.columns) % luminance.columns;
      if (!std::isfinite(luminance.at(r, cw))) continue;
      float discMean = 0, ringMean = 0;
      if (!meanOver(disc, r, cw, discMean) || !meanOver(annulus, r, cw, ringMean) || ringMean <= 0) continue;
      const float contrast = (ringMean - discMean) / ringMean;
      if (contrast > bestContrast) bestContrast = contrast, bestRing = ringMean, bestRow = r, bestColumn = cw;
    }
  if (bestRow < 0) return std::nullopt;

  // The centre of what is darker than half-way from the blob to its ring.
  float floor = bestRing;
  for (const Offset& o : disc) {
    const int r = bestRow + o.row,
              c = ((bestColumn + o.column) % luminance.columns + luminance.columns) % luminance.columns;
    if (r >= 0 && r < luminance.rows && std::isfinite(luminance.at(r, c))) floor = std::min(floor, luminance.at(r, c));
  }
  const float threshold = 0.5f * (floor + bestRing);
  const Eigen::Vector2f peak = frame.toPlane(float(bestRow), float(bestColumn));
  Eigen::Vector2f sum = Eigen::Vector2f::Zero();
  float weight = 0;
  for (const Offset& o : ring(frame, 0, kRingInnerCm)) {
    const int r = bestRow + o.row,
              c = ((bestColumn + o.column) % luminance.columns + luminance.columns) % luminance.columns;
    if (r < 0 || r >= luminance.rows || !std::isfinite(luminance.at(r, c)) || luminance.at(r, c) >= threshold) continue;
    const float w = threshold - luminance.at(r, c);
    sum += w * (peak + Eigen::Vector2f(o.column / frame.columnsPerCm(), -o.row / frame.rowsPerCm()));
    weight += w;
  }
  DetectedPoint pupil;
  pupil.plane = weight > 0 ? Eigen::Vector2f(sum / weight) : peak;
  const std::optional<Eigen::Vector3f> point = frame.surfacePoint(pupil.plane);
  if (!point) return std::nullopt;
  pupil.position = *point;
  pupil.confidence = bestContrast;
  return pupil;
}

}  // namespace

PupilSearch detectPupils(const UnrolledFrame& frame, const Eigen::Vector2f& noseTip) {
  const ScanChannel luminance = luminanceChannel(*frame.scan);
  return {darkestBlob(frame, luminance, noseTip, +1), darkestBlob(frame, luminance, noseTip, -1)};
}

}  // namespace orator::rig
