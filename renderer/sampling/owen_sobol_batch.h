#pragma once
// Several Sobol points at once, in AVX2 lanes, with the same integer arithmetic as
// OwenSobolSampler::point, so the same bits:
//   - the camera's pairs (the filter and the lens) of a batch of eight camera samples: every
//     camera sample draws them, and most camera rays of a portrait miss the head, so their cost
//     weighs as much as the rays;
//   - the pairs one bounce draws for one sample, whose hash chains are otherwise serial.
// On a CPU without AVX2 (Embree is pinned to AVX2 unless ORATOR_EMBREE_ISA says otherwise),
// point by point.
#include "sampling/owen_sobol_sampler.h"

namespace orator::render {

// One pair of dimensions of eight consecutive samples: lane k is sample first + k.
struct SobolPairLanes {
  alignas(32) float x[8];
  alignas(32) float y[8];
};

// lanes[p] holds pair first_pair + p of samples first ... first + 7, for p < pair_count (1 or 2):
// lanes[p].x[k] == OwenSobolSampler(pixel, first + k).point(first_pair + p).x(), and so for y.
void owenSobolLanes(const OwenSobolPixel& pixel, std::uint32_t first_pair, int pair_count, std::uint32_t first,
                    SobolPairLanes* lanes);

// The sampler's next `count` pairs (at most 4), as `count` calls of next2D() would give them.
void owenSobolNextPairs(OwenSobolSampler& sampler, int count, Eigen::Vector2f* points);

}  // namespace orator::render
