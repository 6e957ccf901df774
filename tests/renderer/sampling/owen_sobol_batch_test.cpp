// The camera's batched Sobol pairs (owen_sobol_batch.h) are the sampler's, bit for bit.
#include "sampling/owen_sobol_batch.h"

#include <catch2/catch.hpp>

using namespace orator::render;

TEST_CASE("Owen-scrambled Sobol batch: every lane equals OwenSobolSampler::point", "[sampling]") {
  int compared = 0;
  for (std::uint32_t pixel : {0u, 1u, 917u, 230399u, 0xfffffffeu})
    for (std::uint32_t seed : {0u, 7u, 0x9e3779b9u}) {
      const OwenSobolPixel seeds(seed, 3, pixel);
      for (std::uint32_t pair : {0u, 1u, 2u, 8u, 9u, 40u})
        for (std::uint32_t first : {0u, 8u, 56u, 1000u, 0xfffffff0u})
          for (int count : {1, 3, 8}) {
            Eigen::Vector2f points[8];
            owenSobolPoints(seeds, pair, first, count, points);
            for (int k = 0; k < count; ++k, ++compared) {
              const Eigen::Vector2f expected = OwenSobolSampler(seeds, first + std::uint32_t(k)).point(pair);
              INFO("pixel " << pixel << " seed " << seed << " pair " << pair << " sample " << first + k);
              REQUIRE(points[k].x() == expected.x());
              REQUIRE(points[k].y() == expected.y());
            }
          }
    }
  CHECK(compared == 5 * 3 * 6 * 5 * 12);
}

TEST_CASE("Owen-scrambled Sobol batch: a sampler that skips the batch's pairs goes on with the next", "[sampling]") {
  const OwenSobolPixel seeds(1, 2, 3);
  OwenSobolSampler whole(seeds, 5), skipped(seeds, 5);
  whole.next2D();
  whole.next2D();
  skipped.skipPairs(2);
  CHECK(skipped.next2D() == whole.next2D());
  CHECK(skipped.next1D() == whole.next1D());
}
