// The batched Sobol points (owen_sobol_batch.h) are the sampler's, bit for bit.
#include "sampling/owen_sobol_batch.h"

#include <catch2/catch.hpp>

using namespace orator::render;

TEST_CASE("Owen-scrambled Sobol batch: every lane equals OwenSobolSampler::point", "[sampling]") {
  int compared = 0;
  for (std::uint32_t pixel : {0u, 1u, 917u, 230399u, 0xfffffffeu})
    for (std::uint32_t seed : {0u, 7u, 0x9e3779b9u}) {
      const OwenSobolPixel seeds(seed, 3, pixel);
      for (std::uint32_t first_pair : {0u, 1u, 2u, 8u, 9u, 40u})
        for (std::uint32_t first : {0u, 8u, 56u, 1000u, 0xfffffff0u})
          for (int pair_count : {1, 2}) {
            SobolPairLanes lanes[2];
            owenSobolLanes(seeds, first_pair, pair_count, first, lanes);
            for (int p = 0; p < pair_count; ++p)
              for (int k = 0; k < 8; ++k, ++compared) {
                const Eigen::Vector2f expected =
                    OwenSobolSampler(seeds, first + std::uint32_t(k)).point(first_pair + std::uint32_t(p));
                INFO("pixel " << pixel << " seed " << seed << " pair " << first_pair + p << " sample " << first + k);
                REQUIRE(lanes[p].x[k] == expected.x());
                REQUIRE(lanes[p].y[k] == expected.y());
              }
          }
    }
  CHECK(compared == 5 * 3 * 6 * 5 * 3 * 8);
}

TEST_CASE("Owen-scrambled Sobol batch: a sampler's next pairs at once are its next2D draws", "[sampling]") {
  int compared = 0;
  for (std::uint32_t pixel : {0u, 4242u, 0xfffffffeu})
    for (std::uint32_t sample : {0u, 1u, 63u, 0x80000001u})
      for (std::uint32_t skipped : {0u, 1u, 3u, 8u, 20u})  // across the precomputed pair seeds
        for (int count : {1, 3, 4}) {
          const OwenSobolPixel seeds(11, 2, pixel);
          OwenSobolSampler batched(seeds, sample), one_by_one(seeds, sample);
          batched.skipPairs(skipped);
          one_by_one.skipPairs(skipped);
          Eigen::Vector2f points[4];
          owenSobolNextPairs(batched, count, points);
          for (int p = 0; p < count; ++p, ++compared) {
            INFO("pixel " << pixel << " sample " << sample << " pair " << skipped + p);
            REQUIRE(points[p] == one_by_one.next2D());
          }
          // Both go on from the same place.
          CHECK(batched.next2D() == one_by_one.next2D());
        }
  CHECK(compared == 3 * 4 * 5 * 8);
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
