// §III-B: what a cylindrical range scanner (a Cyberware-style head scanner) delivers: a range
// map r(θ, y), the distance of the surface from the scanner's vertical axis, sampled on a
// regular grid of angle and height, plus a colour texture on the same grid (the scanner
// photographs as it turns, so texture and range are aligned sample for sample).
//
// Scanner frame: centimetres, right-handed, Y up along the rotation axis (x = z = 0). θ is
// atan2(x, z), so θ = 0 looks down +Z, where a scanned person normally faces, and θ = +π/2 is
// +X. Column c samples θ = −π + 2π (c + ½) / columns; row r samples y = yTop − (yTop − yBottom)
// (r + ½) / rows, so row 0 is the top, as in an image. A sample is the point
// (r sin θ, y, r cos θ).
//
// The scanner's frame is not the template's: a real person stands somewhere near the axis,
// turned a little, at their own size. The Remeshing Tool's rough alignment finds that
// transformation.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace orator::rig {

struct CylindricalScan {
  int columns = 0;  // samples in θ over the full turn
  int rows = 0;     // samples in y
  float yTop = 0;     // cm, the height of the top edge of row 0
  float yBottom = 0;  // cm, the height of the bottom edge of the last row; yBottom < yTop
  // rows × columns, row-major. NaN where the scanner saw nothing (hair, the top of the head,
  // deep cavities, occlusion).
  std::vector<float> radius;
  // rows × columns linear Rec.709 RGB reflectance, 0 … 1; black where radius is NaN.
  std::vector<Eigen::Vector3f> color;

  float theta(float column) const;  // the angle of a (fractional) column centre
  float y(float row) const;         // the height of a (fractional) row centre
  float columnOf(float theta) const;
  float rowOf(float y) const;
  bool valid(int row, int column) const;
  float radiusAt(int row, int column) const { return radius[std::size_t(row) * columns + column]; }
  Eigen::Vector3f pointAt(int row, int column) const;  // NaN if the sample is not valid
  // Bilinear, wrapping in θ; nullopt if any of the four samples is not valid or y is outside
  // the rows' centres.
  std::optional<float> interpolatedRadius(float theta, float y) const;
  std::optional<Eigen::Vector3f> interpolatedColor(float theta, float y) const;
};

}  // namespace orator::rig
