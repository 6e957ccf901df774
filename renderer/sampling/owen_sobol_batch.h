#pragma once
// One dimension pair of several samples of a pixel at once: the camera's pairs (the filter and
// the lens) of a batch of camera samples. Every camera sample draws them, and most camera rays
// of a portrait miss the head, so their cost weighs as much as the rays. Eight samples go
// through AVX2 lanes: the same integer arithmetic as OwenSobolSampler::point, so the same bits.
#include "sampling/owen_sobol_sampler.h"

namespace orator::render {

// points[k] = OwenSobolSampler(pixel, first + k).point(pair), for k < count (at most 8). On a
// CPU without AVX2 (Embree is pinned to AVX2 unless ORATOR_EMBREE_ISA says otherwise), sample
// by sample.
void owenSobolPoints(const OwenSobolPixel& pixel, std::uint32_t pair, std::uint32_t first, int count,
                     Eigen::Vector2f* points);

}  // namespace orator::render
