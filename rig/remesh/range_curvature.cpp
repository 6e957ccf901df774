#include "remesh/range_curvature.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace orator::rig {

RangeCurvature rangeCurvature(const CylindricalScan& scan, float smoothingCm, float faceRadius) {
  const UnrolledFrame frame{&scan, faceRadius};
  const ScanChannel range =
      smoothed(rangeChannel(scan), smoothingCm * frame.rowsPerCm(), smoothingCm * frame.columnsPerCm());
  const float missing = std::numeric_limits<float>::quiet_NaN();
  RangeCurvature k{{scan.rows, scan.columns, std::vector<float>(range.values.size(), missing)},
                   {scan.rows, scan.columns, std::vector<float>(range.values.size(), missing)}};
  const auto point = [&](int row, int column) -> Eigen::Vector3d {
    const int c = (column + scan.columns) % scan.columns;
    const double r = range.at(row, c), t = scan.theta(float(column));
    return {r * std::sin(t), scan.y(float(row)), r * std::cos(t)};
  };
  for (int row = 1; row + 1 < scan.rows; ++row)
    for (int column = 0; column < scan.columns; ++column) {
      const Eigen::Vector3d p = point(row, column), pu0 = point(row, column - 1), pu1 = point(row, column + 1),
                            pv0 = point(row - 1, column), pv1 = point(row + 1, column);
      const Eigen::Vector3d q00 = point(row - 1, column - 1), q01 = point(row - 1, column + 1),
                            q10 = point(row + 1, column - 1), q11 = point(row + 1, column + 1);
      if (!(p.allFinite() && pu0.allFinite() && pu1.allFinite() && pv0.allFinite() && pv1.allFinite() &&
            q00.allFinite() && q01.allFinite() && q10.allFinite() && q11.allFinite()))
        continue;
      const Eigen::Vector3d su = 0.5 * (pu1 - pu0), sv = 0.5 * (pv1 - pv0);
      const Eigen::Vector3d suu = pu1 - 2 * p + pu0, svv = pv1 - 2 * p + pv0, suv = 0.25 * (q11 - q10 - q01 + q00);
      Eigen::Vector3d n = su.cross(sv);
      const double area = n.norm();
      if (area < 1e-12) continue;
      n /= area;
      if (n.dot(Eigen::Vector3d(p.x(), 0, p.z())) < 0) n = -n;  // outward, away from the axis
      const double E = su.dot(su), F = su.dot(sv), G = sv.dot(sv);
      const double L = suu.dot(n), M = suv.dot(n), N = svv.dot(n);
      const double det = E * G - F * F;
      k.gaussian.at(row, column) = float((L * N - M * M) / det);
      k.mean.at(row, column) = float((E * N - 2 * F * M + G * L) / (2 * det));
    }
  return k;
}

}  // namespace orator::rig
