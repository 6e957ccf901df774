#include "sampling/sin_cos.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "sampling/concentric_disk.h"

using namespace orator::render;

TEST_CASE("sin and cos polynomials: within float precision of libm over a full turn", "[sampling]") {
  // The Cephes fits are good to about 1 ulp on [-π/4, π/4]; a few ulps of 1 bound the error.
  constexpr int n = 1 << 16;
  for (int i = 0; i < n; ++i) {
    const float u = float(i) / float(n);
    const SinCos r = sinCos2Pi(u);
    const double angle = 2.0 * 3.14159265358979323846 * double(u);
    REQUIRE(double(r.sin) == Approx(std::sin(angle)).margin(4e-7));
    REQUIRE(double(r.cos) == Approx(std::cos(angle)).margin(4e-7));
  }
}

TEST_CASE("concentric disk: Shirley and Chiu's map, onto the unit disk", "[sampling]") {
  // Their map written out with libm: radius the major coordinate, angle π/4 · minor / major
  // from its axis.
  for (float x : {0.0f, 0.1f, 0.3f, 0.5f, 0.62f, 0.9f, 0.999f})
    for (float y : {0.0f, 0.05f, 0.25f, 0.5f, 0.7f, 0.95f}) {
      const Eigen::Vector2f d = concentricSampleDisk({x, y});
      const double a = 2.0 * x - 1, b = 2.0 * y - 1;
      double r = 0, theta = 0;
      if (std::abs(a) > std::abs(b)) {
        r = a;
        theta = 3.14159265358979323846 / 4 * (b / a);
      } else if (b != 0) {
        r = b;
        theta = 3.14159265358979323846 / 2 - 3.14159265358979323846 / 4 * (a / b);
      }
      CHECK(double(d.x()) == Approx(r * std::cos(theta)).margin(1e-6));
      CHECK(double(d.y()) == Approx(r * std::sin(theta)).margin(1e-6));
      CHECK(d.squaredNorm() <= 1.0f + 1e-6f);
    }
}
