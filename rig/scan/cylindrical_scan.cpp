#include "scan/cylindrical_scan.h"

#include <array>
#include <cmath>
#include <limits>

namespace orator::rig {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// The four samples around (θ, y) and their bilinear weights; θ wraps around the turn.
struct BilinearCell {
  std::array<std::size_t, 4> samples;
  std::array<float, 4> weights;
};

std::optional<BilinearCell> cellAt(const CylindricalScan& scan, float angle, float height) {
  const float column = scan.columnOf(angle), row = scan.rowOf(height);
  if (scan.columns <= 0 || !(row >= 0 && row <= float(scan.rows - 1))) return std::nullopt;
  const int r0 = std::max(0, std::min(int(row), scan.rows - 2)), r1 = std::min(r0 + 1, scan.rows - 1);
  const int c0 = int(std::floor(column));
  const float fr = row - float(r0), fc = column - float(c0);
  const auto wrap = [&](int c) { return ((c % scan.columns) + scan.columns) % scan.columns; };
  const auto index = [&](int r, int c) { return std::size_t(r) * std::size_t(scan.columns) + std::size_t(wrap(c)); };
  BilinearCell cell{{index(r0, c0), index(r0, c0 + 1), index(r1, c0), index(r1, c0 + 1)},
                    {(1 - fr) * (1 - fc), (1 - fr) * fc, fr * (1 - fc), fr * fc}};
  for (std::size_t s : cell.samples)
    if (!std::isfinite(scan.radius[s])) return std::nullopt;
  return cell;
}

}  // namespace

float CylindricalScan::theta(float column) const { return -kPi + 2 * kPi * (column + 0.5f) / float(columns); }
float CylindricalScan::y(float row) const { return yTop - (yTop - yBottom) * (row + 0.5f) / float(rows); }
float CylindricalScan::columnOf(float angle) const { return (angle + kPi) * float(columns) / (2 * kPi) - 0.5f; }
float CylindricalScan::rowOf(float height) const { return (yTop - height) * float(rows) / (yTop - yBottom) - 0.5f; }

bool CylindricalScan::valid(int row, int column) const {
  return row >= 0 && row < rows && column >= 0 && column < columns && std::isfinite(radiusAt(row, column));
}

Eigen::Vector3f CylindricalScan::pointAt(int row, int column) const {
  if (!valid(row, column)) return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  const float r = radiusAt(row, column), t = theta(float(column));
  return {r * std::sin(t), y(float(row)), r * std::cos(t)};
}

std::optional<float> CylindricalScan::interpolatedRadius(float angle, float height) const {
  const std::optional<BilinearCell> cell = cellAt(*this, angle, height);
  if (!cell) return std::nullopt;
  float r = 0;
  for (int k = 0; k < 4; ++k) r += cell->weights[k] * radius[cell->samples[k]];
  return r;
}

std::optional<Eigen::Vector3f> CylindricalScan::interpolatedColor(float angle, float height) const {
  const std::optional<BilinearCell> cell = cellAt(*this, angle, height);
  if (!cell) return std::nullopt;
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  for (int k = 0; k < 4; ++k) c += cell->weights[k] * color[cell->samples[k]];
  return c;
}

}  // namespace orator::rig
