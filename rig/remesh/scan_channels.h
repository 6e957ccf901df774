// The images the feature detectors look at, on a cylindrical scan's own (row, column) grid:
// range, luminance and redness, NaN where the scanner saw nothing, and the Gaussian smoothing
// they need (normalised over the samples that exist, wrapping around the turn in θ).
#pragma once

#include "scan/cylindrical_scan.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace orator::rig {

struct ScanChannel {
  int rows = 0, columns = 0;
  std::vector<float> values;  // row-major, NaN where missing

  float at(int row, int column) const { return values[std::size_t(row) * std::size_t(columns) + std::size_t(column)]; }
  float& at(int row, int column) { return values[std::size_t(row) * std::size_t(columns) + std::size_t(column)]; }
  // Bilinear at a fractional (row, column), wrapping in columns; nullopt next to a missing sample
  // or outside the rows.
  std::optional<float> sample(float row, float column) const;
};

ScanChannel rangeChannel(const CylindricalScan& scan);
// Rec.709 luminance of the reflectance.
ScanChannel luminanceChannel(const CylindricalScan& scan);
// R / G: about 1.4–1.8 on skin, half as much again on lips; independent of the skin's lightness.
ScanChannel rednessChannel(const CylindricalScan& scan);

// Gaussian smoothing with standard deviations in samples. Missing samples stay missing and do
// not contribute.
ScanChannel smoothed(const ScanChannel& channel, float sigmaRows, float sigmaColumns);

// Centimetres on the unrolled scan around a face: a = r0 θ across (towards +X), and y. The
// detectors measure their windows and sizes in these units, r0 being the radius of the face.
struct UnrolledFrame {
  const CylindricalScan* scan = nullptr;
  float faceRadius = 9;  // r0, cm

  Eigen::Vector2f toPlane(float row, float column) const;
  Eigen::Vector2f toGrid(const Eigen::Vector2f& plane) const;  // (row, column), column wrapped
  float columnsPerCm() const;
  float rowsPerCm() const;
  // The scanned point at a plane position, from the raw range; nullopt where there is no data.
  std::optional<Eigen::Vector3f> surfacePoint(const Eigen::Vector2f& plane) const;
};

}  // namespace orator::rig
