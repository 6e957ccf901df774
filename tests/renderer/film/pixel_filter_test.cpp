// The pixel filter's importance sampling: its distribution, and its eight-lane form.
#include "film/pixel_filter.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace orator::render;

namespace {

// Uniform values across [0, 1), with the ends and the table's cell edges among them.
std::vector<float> uniformValues() {
  std::vector<float> u = {0.0f, 1.0f / 256, 0.5f, 255.0f / 256, std::nextafter(1.0f, 0.0f)};
  for (int i = 0; i < 1000; ++i) u.push_back((float(i) + 0.37f) / 1000.0f);
  while (u.size() % 8 != 0) u.push_back(0.25f);
  return u;
}

}  // namespace

TEST_CASE("pixel filter: eight offsets at once are sampleOffset's, bit for bit", "[film]") {
  for (PixelFilterType type : {PixelFilterType::Gaussian, PixelFilterType::Box}) {
    const PixelFilter filter(type);
    const std::vector<float> u = uniformValues();
    for (size_t first = 0; first < u.size(); first += 8) {
      float offsets[8];
      filter.sampleOffsets8(&u[first], offsets);
      for (size_t k = 0; k < 8; ++k) {
        INFO("u = " << u[first + k]);
        REQUIRE(offsets[k] == filter.sampleOffset(Eigen::Vector2f(u[first + k], 0.5f)).x());
      }
    }
  }
}

TEST_CASE("pixel filter: offsets stay within the radius and follow the filter's shape", "[film]") {
  const PixelFilter gaussian(PixelFilterType::Gaussian), box(PixelFilterType::Box);
  double sum_of_squares = 0;
  int n = 0;
  for (float u : uniformValues()) {
    const float g = gaussian.sampleOffset(Eigen::Vector2f(u, u)).x();
    const float b = box.sampleOffset(Eigen::Vector2f(u, u)).x();
    REQUIRE(std::abs(g) <= gaussian.radius());
    REQUIRE(std::abs(b) <= box.radius());
    sum_of_squares += double(g) * g;
    ++n;
  }
  // A Gaussian of σ 0.5 px truncated at 3σ: the standard deviation is just under 0.5.
  CHECK(std::sqrt(sum_of_squares / n) == Approx(0.493).margin(0.01));
  // The inverse CDF is monotonic: larger u, offset further right.
  CHECK(gaussian.sampleOffset({0.2f, 0.2f}).x() < gaussian.sampleOffset({0.8f, 0.8f}).x());
}
