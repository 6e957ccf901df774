// The scan grid's conventions (rig/scan/cylindrical_scan.h) and its bilinear lookups.
#include "scan/cylindrical_scan.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace orator::rig;

namespace {

// A scan of the cylinder r = 10 + y / 10 + sin θ, with one hole.
CylindricalScan analyticScan() {
  CylindricalScan scan;
  scan.columns = 64;
  scan.rows = 32;
  scan.yTop = 10;
  scan.yBottom = -6;
  for (int r = 0; r < scan.rows; ++r)
    for (int c = 0; c < scan.columns; ++c) {
      scan.radius.push_back(10 + scan.y(float(r)) / 10 + std::sin(scan.theta(float(c))));
      scan.color.emplace_back(float(c), float(r), 0);
    }
  scan.radius[5 * 64 + 7] = std::numeric_limits<float>::quiet_NaN();
  return scan;
}

}  // namespace

TEST_CASE("row 0 is the top, column 0 starts at θ = −π, and the index maps invert") {
  const CylindricalScan scan = analyticScan();
  CHECK(scan.y(-0.5f) == Approx(scan.yTop));
  CHECK(scan.y(float(scan.rows) - 0.5f) == Approx(scan.yBottom));
  CHECK(scan.theta(-0.5f) == Approx(-3.14159265f));
  CHECK(scan.columnOf(0.f) == Approx(31.5f));  // θ = 0, straight ahead, between columns 31 and 32
  for (float c : {0.f, 3.25f, 63.f}) CHECK(scan.columnOf(scan.theta(c)) == Approx(c).margin(1e-4));
  for (float r : {0.f, 7.5f, 31.f}) CHECK(scan.rowOf(scan.y(r)) == Approx(r).margin(1e-4));
}

TEST_CASE("pointAt puts a sample at r (sin θ, ·, cos θ)") {
  const CylindricalScan scan = analyticScan();
  const Eigen::Vector3f p = scan.pointAt(10, 16);  // θ = −π/2 + π/64: the −X side
  CHECK(std::atan2(p.x(), p.z()) == Approx(scan.theta(16)));
  CHECK(std::hypot(p.x(), p.z()) == Approx(scan.radiusAt(10, 16)));
  CHECK(p.y() == Approx(scan.y(10)));
  CHECK_FALSE(scan.pointAt(5, 7).allFinite());
  CHECK_FALSE(scan.valid(5, 7));
  CHECK_FALSE(scan.valid(-1, 0));
}

TEST_CASE("bilinear lookups are exact on samples, interpolate between them and wrap at θ = ±π") {
  const CylindricalScan scan = analyticScan();
  CHECK(*scan.interpolatedRadius(scan.theta(20), scan.y(12)) == Approx(scan.radiusAt(12, 20)));
  const float between = *scan.interpolatedRadius(scan.theta(20.5f), scan.y(12));
  CHECK(between == Approx((scan.radiusAt(12, 20) + scan.radiusAt(12, 21)) / 2));
  // Across the seam: halfway between the last and the first column.
  const float seam = *scan.interpolatedRadius(3.14159265f, scan.y(3));
  CHECK(seam == Approx((scan.radiusAt(3, 63) + scan.radiusAt(3, 0)) / 2).epsilon(1e-4));
  CHECK(scan.interpolatedColor(scan.theta(20.25f), scan.y(12.5f))->isApprox(Eigen::Vector3f(20.25f, 12.5f, 0), 1e-5f));
}

TEST_CASE("a lookup touching a hole or outside the rows has no value") {
  const CylindricalScan scan = analyticScan();
  CHECK_FALSE(scan.interpolatedRadius(scan.theta(7.5f), scan.y(5)));
  CHECK_FALSE(scan.interpolatedColor(scan.theta(6.5f), scan.y(4.5f)));
  CHECK(scan.interpolatedRadius(scan.theta(9), scan.y(5)));
  CHECK_FALSE(scan.interpolatedRadius(0, scan.yTop));  // above the first row's centre
  CHECK_FALSE(scan.interpolatedRadius(0, scan.yBottom - 1));
}
