#pragma once
// What the material tests share: test directions, the χ² adapters for a material seen from a
// fixed wo, and Monte Carlo and quadrature estimates of how much light a material scatters.
#include "materials/material.h"
#include "renderer/materials/chi2_test_support.h"

#include <cstdint>
#include <string>
#include <vector>

namespace orator::render::test {

// The unit direction at polar angle theta from +z and azimuth phi from +x, in degrees.
Vec3 directionFromDegrees(float theta_degrees, float phi_degrees);

// The χ² test of material.sample(wo, ...) against material.pdf(wo, ...).
Chi2Outcome chi2MaterialTest(const Material& material, const Vec3& wo, const Chi2Options& options);

// The χ² runs in this suite form one family: a correct implementation fails any of them with
// probability 1 %, each run being tested at sidakSignificance(0.01, kChi2RunsInSuite). Update the
// count when adding runs (GGX 16, diffuse 4, rough conductor 20, rough dielectric 32, subsurface 7).
constexpr int kChi2RunsInSuite = 79;

// Runs a χ² test for each wo at the suite's per-run significance and returns one line per
// rejected wo (empty when all pass).
std::vector<std::string> chi2MaterialFailures(const Material& material, const std::vector<Vec3>& wos,
                                              std::uint32_t seed, bool shape_only = false);

// Directional albedo ∫ f(wo, wi) |cos wi| dwi estimated from sample() weights, split by lobe.
// The transmitted part is multiplied by MaterialSample::eta^2, undoing the radiance scaling, so
// that reflected + transmitted <= 1 is energy conservation.
struct ScatteringEstimate {
  Color reflected = Color::Zero();
  Color transmitted = Color::Zero();
  Color standard_error = Color::Zero();  // of reflected + transmitted
  Color total() const { return reflected + transmitted; }
};
ScatteringEstimate estimateScattering(const Material& material, const Vec3& wo, int sample_count, std::uint32_t seed);

// The same integral of one colour channel by quadrature of evaluate(), with the transmitted part
// multiplied by eta_crossed^2 (pass eta = 1 for a material without transmission).
double integrateScattering(const Material& material, const Vec3& wo, int channel, float eta);

// For sample_count random (wo, u), |cos wo| >= min_abs_cos_wo: every sample must have a unit wi,
// a weight equal to f |cos wi| / pdf and a pdf equal to pdf(wo, wi). Reports the worst relative
// mismatches.
struct SampleConsistency {
  int samples = 0;
  int invalid = 0;  // not unit length, not finite, or pdf <= 0
  double worst_weight_error = 0;
  double worst_pdf_error = 0;
  std::string worst_case;  // wo and wi of the worst weight mismatch
};
SampleConsistency checkSampleConsistency(const Material& material, bool both_sides, int sample_count,
                                         std::uint32_t seed, float min_abs_cos_wo = 0);

// A direction uniformly distributed on the sphere (both_sides) or the upper hemisphere.
Vec3 uniformDirection(UniformRandom& random, bool both_sides);

}  // namespace orator::render::test
