#pragma once
// Padded, shuffled, Owen-scrambled Sobol samples after Burley 2020, "Practical Hash-based Owen
// Scrambling" (JCGT 9(4)). Each pair of dimensions is the first two Sobol dimensions, a (0,2)
// sequence, with its own hash-based nested uniform scramble and its own shuffle of the sample
// order; padding pairs this way needs no direction-number tables and keeps each pair
// stratified. A 1D draw is the first coordinate of a pair of its own.
//
// Every value is a pure function of (seed, frame, pixel, sample index, dimension): no state is
// shared between pixels or threads, so images do not depend on the thread count.
//
//   const OwenSobolPixel pixel(seed, frame, pixel_index);
//   OwenSobolSampler sampler(pixel, sample_index);
//   const Eigen::Vector2f u = sampler.next2D();
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "sampling/hash_random.h"

namespace orator::render {

namespace sobol_tables {

// Look-up tables, so that bit reversal costs a few look-ups instead of a loop over 32 bits (the
// shuffled index has all 32 bits set at random): 12 bits at a time (8 KiB; every sample point
// reverses three times).
struct Tables {
  std::array<std::uint8_t, 256> reversed_byte{};
  std::array<std::uint16_t, 4096> reversed_12_bits{};
  constexpr Tables() {
    for (unsigned b = 0; b < 256; ++b) {
      unsigned r = 0;
      for (int i = 0; i < 8; ++i) r |= ((b >> i) & 1U) << (7 - i);
      reversed_byte[b] = std::uint8_t(r);
    }
    for (unsigned b = 0; b < 4096; ++b) {
      unsigned r = 0;
      for (int i = 0; i < 12; ++i) r |= ((b >> i) & 1U) << (11 - i);
      reversed_12_bits[b] = std::uint16_t(r);
    }
  }
};

// Built at compile time: no initialisation guard on the hot path.
inline constexpr Tables kTables{};

}  // namespace sobol_tables

inline std::uint32_t reverseBits(std::uint32_t x) {
  const auto& r12 = sobol_tables::kTables.reversed_12_bits;
  return (std::uint32_t(r12[x & 0xfffU]) << 20) | (std::uint32_t(r12[(x >> 12) & 0xfffU]) << 8) |
         std::uint32_t(sobol_tables::kTables.reversed_byte[x >> 24]);
}

// The second Sobol dimension, bit-reversed: reverseBits(sobolSecondDimension(index)), which is
// what the scramble needs. The generator matrix's column b (v_0 = 2^31, v_{b+1} = v_b ^ (v_b >> 1))
// has bit 31 - k set where the binomial C(b, k) is odd, that is (Lucas) where k's bits are a
// subset of b's. So bit k of the reversed value is the XOR of the index's bits b ⊇ k: a superset
// transform over the five bits of the position, one shift-and-XOR per position bit. No table,
// and the same few operations work in SIMD lanes (owen_sobol_batch.cpp).
inline std::uint32_t sobolSecondDimensionReversed(std::uint32_t index) {
  index ^= (index >> 1) & 0x55555555U;
  index ^= (index >> 2) & 0x33333333U;
  index ^= (index >> 4) & 0x0f0f0f0fU;
  index ^= (index >> 8) & 0x00ff00ffU;
  index ^= (index >> 16) & 0x0000ffffU;
  return index;
}

// The second Sobol dimension (the first is the bit-reversed index).
inline std::uint32_t sobolSecondDimension(std::uint32_t index) {
  return reverseBits(sobolSecondDimensionReversed(index));
}

// Burley 2020, listing 2: a hash that permutes bit-reversed integers the way Owen scrambling
// permutes the binary digits of [0, 1) (after Laine and Karras 2011).
inline std::uint32_t laineKarrasPermutation(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cU;
  x ^= x * 0xb82f1e52U;
  x ^= x * 0xc7afe638U;
  x ^= x * 0x8d22f6e6U;
  return x;
}

inline std::uint32_t nestedUniformScramble(std::uint32_t x, std::uint32_t seed) {
  return reverseBits(laineKarrasPermutation(reverseBits(x), seed));
}

// What a pixel's samples share: the scramble and shuffle seeds of its dimension pairs, which
// depend on (seed, frame, pixel, pair) only. A renderer makes one per pixel and a sampler per
// sample from it.
class OwenSobolPixel {
 public:
  // Pairs whose seeds are computed up front: as many as a camera sample (filter, lens, time)
  // and its two stratified bounces (three pairs each) draw; later ones are hashed on demand.
  static constexpr std::uint32_t kPrecomputedPairs = 9;

  OwenSobolPixel(std::uint32_t seed, std::uint32_t frame, std::uint32_t pixel)
      : key_(hash32(hash32(hash32(seed) ^ frame) ^ pixel)) {
    for (std::uint32_t pair = 0; pair < kPrecomputedPairs; ++pair) pair_seeds_[pair] = pairSeedOf(key_, pair);
  }

  std::uint32_t key() const { return key_; }
  std::uint32_t pairSeed(std::uint32_t pair) const {
    return pair < kPrecomputedPairs ? pair_seeds_[pair] : pairSeedOf(key_, pair);
  }
  // The precomputed seeds in pair order, for SIMD loads of several.
  const std::uint32_t* precomputedPairSeeds() const { return pair_seeds_.data(); }

 private:
  static std::uint32_t pairSeedOf(std::uint32_t pixel_key, std::uint32_t pair) {
    return hash32(pixel_key ^ hash32(pair * 0x9e3779b9U + 1U));
  }

  std::uint32_t key_;
  std::array<std::uint32_t, kPrecomputedPairs> pair_seeds_;
};

// One sample of a pixel: its dimension pairs in order. It refers to its OwenSobolPixel, which
// must outlive it (a temporary pixel is refused), and is cheap to copy.
class OwenSobolSampler {
 public:
  // The shuffle and the two scrambles of a pair need distinct seeds; the Laine-Karras hash
  // mixes any difference, so offsets by large odd constants do (Burley 2020 §5 hashes instead,
  // which costs two more hashes a point).
  static constexpr std::uint32_t kXSeedOffset = 0x9e3779b9U, kYSeedOffset = 0x7f4a7c15U;

  OwenSobolSampler(const OwenSobolPixel& pixel, std::uint32_t sample_index)
      : pixel_(&pixel), index_(sample_index), reversed_index_(reverseBits(sample_index)) {}
  OwenSobolSampler(const OwenSobolPixel&& pixel, std::uint32_t sample_index) = delete;

  // The next pair of dimensions, in [0, 1)².
  Eigen::Vector2f next2D() { return point(pair_++); }
  // One value; it uses up a pair of its own so that 1D and 2D draws stay stratified.
  float next1D() { return first(pair_++); }

  // Moves past pairs drawn for this sample elsewhere (owen_sobol_batch.h draws the camera's
  // pairs of a batch of samples at once).
  void skipPairs(std::uint32_t count) { pair_ += count; }

  // A key unique to this (seed, frame, pixel, sample), to seed independent randoms from.
  std::uint32_t key() const { return hash32(pixel_->key() ^ hash32(index_ + 0x632be5abU)); }

  // The pair `pair` of this sample, without advancing: for callers that number dimensions.
  // Algebraically Burley's shuffled, scrambled (0,2) point; the bit reversals that cancel are
  // left out: nestedUniformScramble(reverseBits(s)) is reverseBits(LK(s)), and the scramble of
  // the second dimension starts from its reversed form.
  Eigen::Vector2f point(std::uint32_t pair) const {
    const std::uint32_t seed = pixel_->pairSeed(pair);
    const std::uint32_t shuffled = shuffledIndex(seed);
    const std::uint32_t x = laineKarrasPermutation(shuffled, seed + kXSeedOffset);
    const std::uint32_t y = laineKarrasPermutation(sobolSecondDimensionReversed(shuffled), seed + kYSeedOffset);
    return {unitFloatOfReversed(x), unitFloatOfReversed(y)};
  }

 private:
  // nestedUniformScramble(index_, seed), with the index's reversal done once per sample.
  std::uint32_t shuffledIndex(std::uint32_t seed) const {
    return reverseBits(laineKarrasPermutation(reversed_index_, seed));
  }
  float first(std::uint32_t pair) const {
    const std::uint32_t seed = pixel_->pairSeed(pair);
    const std::uint32_t shuffled = shuffledIndex(seed);
    return unitFloatOfReversed(laineKarrasPermutation(shuffled, seed + kXSeedOffset));
  }
  // The top 24 bits of reverseBits(bits), as a float in [0, 1): exactly representable and
  // strictly below 1. They are the low 24 bits of `bits` reversed: two 12-bit look-ups.
  static float unitFloatOfReversed(std::uint32_t bits) {
    const auto& r12 = sobol_tables::kTables.reversed_12_bits;
    const std::uint32_t top24 = (std::uint32_t(r12[bits & 0xfffU]) << 12) | std::uint32_t(r12[(bits >> 12) & 0xfffU]);
    return float(std::int32_t(top24)) * (1.0f / 16777216.0f);
  }

  // Draws several pairs in SIMD lanes from this sampler's state (owen_sobol_batch.h).
  friend void owenSobolNextPairs(OwenSobolSampler& sampler, int count, Eigen::Vector2f* points);

  const OwenSobolPixel* pixel_ = nullptr;
  std::uint32_t index_ = 0;
  std::uint32_t reversed_index_ = 0;
  std::uint32_t pair_ = 0;
};

}  // namespace orator::render
