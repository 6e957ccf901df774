#include "sampling/owen_sobol_sampler.h"

#include <catch2/catch.hpp>
#include <set>
#include <vector>

using namespace orator::render;

TEST_CASE("Owen-scrambled Sobol: each 2D pair of the first 2^k samples is a (0,k,2)-net", "[sampling]") {
  // Every elementary interval of area 2^-k holds exactly one point, for every shape of interval.
  constexpr int k = 8, n = 1 << k;
  for (std::uint32_t pixel : {0u, 17u, 123456u}) {
    const OwenSobolPixel pixel_seeds(3, 1, pixel);
    for (std::uint32_t pair : {0u, 1u, 5u, 11u}) {  // 11: past the precomputed pairs
      for (int x_bits = 0; x_bits <= k; ++x_bits) {
        const int y_bits = k - x_bits;
        std::set<std::pair<int, int>> cells;
        for (int i = 0; i < n; ++i) {
          const Eigen::Vector2f p = OwenSobolSampler(pixel_seeds, std::uint32_t(i)).point(pair);
          REQUIRE(p.x() >= 0.0f);
          REQUIRE(p.x() < 1.0f);
          cells.insert({int(p.x() * float(1 << x_bits)), int(p.y() * float(1 << y_bits))});
        }
        INFO("pixel " << pixel << ", pair " << pair << ", intervals " << (1 << x_bits) << "x" << (1 << y_bits));
        CHECK(cells.size() == size_t(n));
      }
    }
  }
}

TEST_CASE("Owen-scrambled Sobol: pixels, frames and seeds get different scrambles", "[sampling]") {
  const OwenSobolPixel base(3, 1, 10), other_pixel(3, 1, 11), other_frame(3, 2, 10), other_seed(4, 1, 10),
      same(3, 1, 10);
  const Eigen::Vector2f a = OwenSobolSampler(base, 0).point(0);
  CHECK(a != OwenSobolSampler(other_pixel, 0).point(0));
  CHECK(a != OwenSobolSampler(other_frame, 0).point(0));
  CHECK(a != OwenSobolSampler(other_seed, 0).point(0));
  CHECK(a == OwenSobolSampler(same, 0).point(0));
}

TEST_CASE("Owen-scrambled Sobol: different dimension pairs are decorrelated", "[sampling]") {
  // The sample mean of x(pair 0) · x(pair 1) is 1/4 for independent uniforms.
  double sum = 0;
  constexpr int n = 4096;
  const OwenSobolPixel pixel_seeds(9, 1, 42);
  for (int i = 0; i < n; ++i) {
    const OwenSobolSampler s(pixel_seeds, std::uint32_t(i));
    sum += double(s.point(0).x()) * double(s.point(1).x());
  }
  CHECK(sum / n == Approx(0.25).margin(0.01));
}

TEST_CASE("Owen-scrambled Sobol: the fast bit operations match their definitions", "[sampling]") {
  std::vector<std::uint32_t> values = {0u, 1u, 0x80000000u, 0x12345678u, 0xdeadbeefu, 0xffffffffu};
  for (int bit = 0; bit < 32; ++bit) values.push_back(1u << bit);
  for (std::uint32_t i = 0; i < 20000; ++i) values.push_back(hash32(i));
  for (std::uint32_t x : values) {
    std::uint32_t reversed = 0, sobol = 0;
    for (int i = 0; i < 32; ++i) reversed |= ((x >> i) & 1u) << (31 - i);
    std::uint32_t index = x;
    for (std::uint32_t v = 1u << 31; index; index >>= 1, v ^= v >> 1)
      if (index & 1u) sobol ^= v;
    REQUIRE(reverseBits(x) == reversed);
    REQUIRE(sobolSecondDimension(x) == sobol);
  }
}

TEST_CASE("Owen-scrambled Sobol: a 1D draw is the first coordinate of its pair", "[sampling]") {
  const OwenSobolPixel pixel_seeds(1, 2, 3);
  OwenSobolSampler a(pixel_seeds, 4), b(pixel_seeds, 4);
  CHECK(a.next1D() == b.next2D().x());
  CHECK(a.next2D() == b.next2D());
}

TEST_CASE("Owen-scrambled Sobol: points equal Burley's construction, reversals and all", "[sampling]") {
  // The sampler skips bit reversals that cancel; this is the construction written out in full.
  const OwenSobolPixel pixel_seeds(5, 2, 77);
  for (std::uint32_t index : {0u, 1u, 7u, 1000u, 123456u}) {
    const OwenSobolSampler sampler(pixel_seeds, index);
    for (std::uint32_t pair : {0u, 3u, 10u}) {  // 10: hashed on demand, not precomputed
      const std::uint32_t seed = hash32(hash32(hash32(hash32(5) ^ 2) ^ 77) ^ hash32(pair * 0x9e3779b9U + 1U));
      const std::uint32_t shuffled = nestedUniformScramble(index, seed);
      const std::uint32_t x = nestedUniformScramble(reverseBits(shuffled), seed + 0x9e3779b9U);
      const std::uint32_t y = nestedUniformScramble(sobolSecondDimension(shuffled), seed + 0x7f4a7c15U);
      const Eigen::Vector2f p = sampler.point(pair);
      CHECK(p.x() == float(x >> 8) / 16777216.0f);
      CHECK(p.y() == float(y >> 8) / 16777216.0f);
    }
  }
}
