#include "sampling/owen_sobol_batch.h"

#include <immintrin.h>

#include <cassert>

namespace orator::render {
namespace {

using Sampler = OwenSobolSampler;

__attribute__((target("avx2"))) __m256i reverseBits8(__m256i x) {
  // Bytes in reverse order within each lane, then each byte's bits by a nibble table.
  const __m256i byte_swap = _mm256_setr_epi8(3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12, 3, 2, 1, 0, 7, 6, 5,
                                             4, 11, 10, 9, 8, 15, 14, 13, 12);
  const __m256i nibble_reversed =
      _mm256_setr_epi8(0x0, 0x8, 0x4, 0xC, 0x2, 0xA, 0x6, 0xE, 0x1, 0x9, 0x5, 0xD, 0x3, 0xB, 0x7, 0xF, 0x0, 0x8, 0x4,
                       0xC, 0x2, 0xA, 0x6, 0xE, 0x1, 0x9, 0x5, 0xD, 0x3, 0xB, 0x7, 0xF);
  const __m256i low_nibbles = _mm256_set1_epi8(0x0f);
  x = _mm256_shuffle_epi8(x, byte_swap);
  const __m256i low = _mm256_shuffle_epi8(nibble_reversed, _mm256_and_si256(x, low_nibbles));
  const __m256i high = _mm256_shuffle_epi8(nibble_reversed, _mm256_and_si256(_mm256_srli_epi16(x, 4), low_nibbles));
  // Each nibble result is below 16, so the 16-bit shift moves no bit into the next byte.
  return _mm256_or_si256(_mm256_slli_epi16(low, 4), high);
}

// laineKarrasPermutation, a seed per lane.
__attribute__((target("avx2"))) __m256i laineKarras8(__m256i x, __m256i seed) {
  x = _mm256_add_epi32(x, seed);
  for (const std::uint32_t c : {0x6c50b47cU, 0xb82f1e52U, 0xc7afe638U, 0x8d22f6e6U})
    x = _mm256_xor_si256(x, _mm256_mullo_epi32(x, _mm256_set1_epi32(int(c))));
  return x;
}

__attribute__((target("avx2"))) __m256i broadcast8(std::uint32_t x) { return _mm256_set1_epi32(int(x)); }

// sobolSecondDimensionReversed, lane by lane.
__attribute__((target("avx2"))) __m256i secondDimensionReversed8(__m256i index) {
  index = _mm256_xor_si256(index, _mm256_and_si256(_mm256_srli_epi32(index, 1), broadcast8(0x55555555U)));
  index = _mm256_xor_si256(index, _mm256_and_si256(_mm256_srli_epi32(index, 2), broadcast8(0x33333333U)));
  index = _mm256_xor_si256(index, _mm256_and_si256(_mm256_srli_epi32(index, 4), broadcast8(0x0f0f0f0fU)));
  index = _mm256_xor_si256(index, _mm256_and_si256(_mm256_srli_epi32(index, 8), broadcast8(0x00ff00ffU)));
  return _mm256_xor_si256(index, _mm256_and_si256(_mm256_srli_epi32(index, 16), broadcast8(0x0000ffffU)));
}

// unitFloatOfReversed: the top 24 bits of the reversal, exactly, as a float in [0, 1).
__attribute__((target("avx2"))) __m256 unitFloatOfReversed8(__m256i bits) {
  return _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(reverseBits8(bits), 8)),
                       _mm256_set1_ps(1.0f / 16777216.0f));
}

// One pair of eight samples whose reversed indices are given. The two pairs of a camera batch
// are independent chains that the core overlaps once both are in flight in one function.
__attribute__((target("avx2"))) void pairLanes(__m256i reversed_index, std::uint32_t seed, SobolPairLanes& lanes) {
  const __m256i shuffled = reverseBits8(laineKarras8(reversed_index, broadcast8(seed)));
  _mm256_store_ps(lanes.x, unitFloatOfReversed8(laineKarras8(shuffled, broadcast8(seed + Sampler::kXSeedOffset))));
  _mm256_store_ps(lanes.y, unitFloatOfReversed8(laineKarras8(secondDimensionReversed8(shuffled),
                                                             broadcast8(seed + Sampler::kYSeedOffset))));
}

__attribute__((target("avx2"))) void lanes8(const OwenSobolPixel& pixel, std::uint32_t first_pair, int pair_count,
                                            std::uint32_t first, SobolPairLanes* lanes) {
  // The index's reversal is shared by every pair.
  const __m256i reversed_index =
      reverseBits8(_mm256_add_epi32(broadcast8(first), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)));
  for (int p = 0; p < pair_count; ++p)
    pairLanes(reversed_index, pixel.pairSeed(first_pair + std::uint32_t(p)), lanes[p]);
}

// Up to four pairs of one sample: the shuffles in lanes 0-3, then the x scrambles in lanes 0-3
// and the y scrambles in lanes 4-7 of one register.
__attribute__((target("avx2"))) void samplePairs8(const OwenSobolPixel& pixel, std::uint32_t reversed_index,
                                                  std::uint32_t first_pair, int count, Eigen::Vector2f* points) {
  // Lanes past `count` are computed and not used. The seeds go straight into the register: a
  // vector load of scalars just stored would wait for the stores (no store forwarding).
  const __m128i seed4 =
      first_pair + 4 <= OwenSobolPixel::kPrecomputedPairs
          ? _mm_loadu_si128(reinterpret_cast<const __m128i*>(pixel.precomputedPairSeeds() + first_pair))
          : _mm_setr_epi32(int(pixel.pairSeed(first_pair)), int(pixel.pairSeed(first_pair + 1)),
                           int(pixel.pairSeed(first_pair + 2)), int(pixel.pairSeed(first_pair + 3)));
  const __m256i seed8 = _mm256_setr_m128i(seed4, seed4);
  const __m256i shuffled = reverseBits8(laineKarras8(broadcast8(reversed_index), seed8));
  const __m256i scramble_input = _mm256_blend_epi32(shuffled, secondDimensionReversed8(shuffled), 0xf0);
  const __m256i offsets = _mm256_setr_epi32(
      int(Sampler::kXSeedOffset), int(Sampler::kXSeedOffset), int(Sampler::kXSeedOffset), int(Sampler::kXSeedOffset),
      int(Sampler::kYSeedOffset), int(Sampler::kYSeedOffset), int(Sampler::kYSeedOffset), int(Sampler::kYSeedOffset));
  alignas(32) float values[8];
  _mm256_store_ps(values, unitFloatOfReversed8(laineKarras8(scramble_input, _mm256_add_epi32(seed8, offsets))));
  for (int p = 0; p < count; ++p) points[p] = {values[p], values[4 + p]};
}

bool hasAvx2() {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
}

}  // namespace

void owenSobolLanes(const OwenSobolPixel& pixel, std::uint32_t first_pair, int pair_count, std::uint32_t first,
                    SobolPairLanes* lanes) {
  assert(pair_count >= 1 && pair_count <= 2);
  if (hasAvx2()) return lanes8(pixel, first_pair, pair_count, first, lanes);
  for (int p = 0; p < pair_count; ++p)
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2f point = Sampler(pixel, first + std::uint32_t(k)).point(first_pair + std::uint32_t(p));
      lanes[p].x[k] = point.x();
      lanes[p].y[k] = point.y();
    }
}

void owenSobolNextPairs(OwenSobolSampler& sampler, int count, Eigen::Vector2f* points) {
  assert(count >= 0 && count <= 4);
  if (hasAvx2()) {
    samplePairs8(*sampler.pixel_, sampler.reversed_index_, sampler.pair_, count, points);
    sampler.pair_ += std::uint32_t(count);
    return;
  }
  for (int p = 0; p < count; ++p) points[p] = sampler.next2D();
}

}  // namespace orator::render
