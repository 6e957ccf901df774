#include "remesh/scan_channels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orator::rig {
namespace {

constexpr float kPi = 3.14159265358979323846f;
const float kMissing = std::numeric_limits<float>::quiet_NaN();

ScanChannel perSample(const CylindricalScan& scan, float (*value)(const Eigen::Vector3f&)) {
  ScanChannel c{scan.rows, scan.columns, std::vector<float>(scan.radius.size(), kMissing)};
  for (std::size_t s = 0; s < scan.radius.size(); ++s)
    if (std::isfinite(scan.radius[s])) c.values[s] = value(scan.color[s]);
  return c;
}

// One pass of a 1-D Gaussian along rows (alongColumns = false) or columns (wrapping).
ScanChannel blur(const ScanChannel& in, float sigma, bool alongColumns) {
  if (sigma <= 0) return in;
  const int radius = int(std::ceil(3 * sigma));
  std::vector<float> kernel(std::size_t(2 * radius + 1));
  for (int k = -radius; k <= radius; ++k) kernel[std::size_t(k + radius)] = std::exp(-0.5f * k * k / (sigma * sigma));
  ScanChannel out = in;
  for (int r = 0; r < in.rows; ++r)
    for (int c = 0; c < in.columns; ++c) {
      if (!std::isfinite(in.at(r, c))) continue;
      float sum = 0, weight = 0;
      for (int k = -radius; k <= radius; ++k) {
        int rr = r, cc = c;
        if (alongColumns) {
          cc = ((c + k) % in.columns + in.columns) % in.columns;
        } else {
          rr = r + k;
          if (rr < 0 || rr >= in.rows) continue;
        }
        const float v = in.at(rr, cc);
        if (!std::isfinite(v)) continue;
        sum += kernel[std::size_t(k + radius)] * v;
        weight += kernel[std::size_t(k + radius)];
      }
      out.at(r, c) = sum / weight;
    }
  return out;
}

}  // namespace

std::optional<float> ScanChannel::sample(float row, float column) const {
  if (!(row >= 0 && row <= float(rows - 1)) || columns <= 0) return std::nullopt;
  const int r0 = std::min(int(row), std::max(rows - 2, 0)), r1 = std::min(r0 + 1, rows - 1);
  const int c0 = int(std::floor(column));
  const float fr = row - float(r0), fc = column - float(c0);
  const auto wrap = [&](int c) { return ((c % columns) + columns) % columns; };
  const float v00 = at(r0, wrap(c0)), v01 = at(r0, wrap(c0 + 1)), v10 = at(r1, wrap(c0)), v11 = at(r1, wrap(c0 + 1));
  const float v = (1 - fr) * ((1 - fc) * v00 + fc * v01) + fr * ((1 - fc) * v10 + fc * v11);
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

ScanChannel rangeChannel(const CylindricalScan& scan) { return {scan.rows, scan.columns, scan.radius}; }

ScanChannel luminanceChannel(const CylindricalScan& scan) {
  return perSample(scan, [](const Eigen::Vector3f& c) { return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z(); });
}

ScanChannel rednessChannel(const CylindricalScan& scan) {
  return perSample(scan, [](const Eigen::Vector3f& c) { return c.x() / std::max(c.y(), 1e-3f); });
}

ScanChannel smoothed(const ScanChannel& channel, float sigmaRows, float sigmaColumns) {
  return blur(blur(channel, sigmaColumns, true), sigmaRows, false);
}

Eigen::Vector2f UnrolledFrame::toPlane(float row, float column) const {
  return {faceRadius * scan->theta(column), scan->y(row)};
}

Eigen::Vector2f UnrolledFrame::toGrid(const Eigen::Vector2f& plane) const {
  float column = scan->columnOf(plane.x() / faceRadius);
  column = std::fmod(std::fmod(column, float(scan->columns)) + float(scan->columns), float(scan->columns));
  return {scan->rowOf(plane.y()), column};
}

float UnrolledFrame::columnsPerCm() const { return float(scan->columns) / (2 * kPi * faceRadius); }
float UnrolledFrame::rowsPerCm() const { return float(scan->rows) / (scan->yTop - scan->yBottom); }

std::optional<Eigen::Vector3f> UnrolledFrame::surfacePoint(const Eigen::Vector2f& plane) const {
  const float theta = plane.x() / faceRadius;
  const std::optional<float> r = scan->interpolatedRadius(theta, plane.y());
  if (!r) return std::nullopt;
  return Eigen::Vector3f(*r * std::sin(theta), plane.y(), *r * std::cos(theta));
}

}  // namespace orator::rig
