// The subsurface material at its surface: the coat's and the entry's sampling against their
// pdfs (χ²), the coat's tabulated albedo against quadrature, and the split of light between coat
// and body. The walk through the body is tested in tests/renderer/integrator.
#include <catch2/catch.hpp>
#include <cmath>

#include "materials/chandrasekhar_h.h"
#include "materials/subsurface_material.h"
#include "renderer/materials/material_test_support.h"

using namespace orator::render;
using namespace orator::render::test;

namespace {

SubsurfaceParameters skin() {
  SubsurfaceParameters p;
  p.roughness = 0.35f;
  p.roughness_2 = 0.7f;
  p.lobe_mix = 0.3f;
  return p;
}

constexpr float kPi = 3.14159265358979323846f;

// The χ² test of the directions sample() returns for the coat (body = false) or into the body
// (body = true), the others counted as declined, against `pdf`.
Chi2Outcome chi2OfSamples(const SubsurfaceMaterial& material, const Vec3& wo, bool body, const DirectionFunction& pdf,
                          std::uint32_t seed) {
  Chi2Options options;
  options.significance = sidakSignificance(0.01, kChi2RunsInSuite);
  options.seed = seed;
  const DirectionSampler sampler = [&](float u_lobe, const Vec2& u) -> std::optional<Vec3> {
    const auto s = material.sample(wo, u_lobe, u);
    if (!s || s->subsurface != body) return std::nullopt;
    return s->wi;
  };
  return chi2SamplingTest(sampler, pdf, options);
}

}  // namespace

TEST_CASE("Subsurface coat sampling matches its pdf (chi2), body samples counted as declined",
          "[materials][subsurface][chi2]") {
  const SubsurfaceMaterial material(skin());
  for (float theta : {0.0f, 30.0f, 60.0f, 85.0f}) {
    const Vec3 wo = directionFromDegrees(theta, 20);
    const DirectionFunction pdf = [&](const Vec3& wi) { return double(material.pdf(wo, wi)); };
    const Chi2Outcome outcome = chi2OfSamples(material, wo, false, pdf, std::uint32_t(100 + theta));
    INFO("theta " << theta << ": " << outcome.summary);
    CHECK_FALSE(outcome.rejected);
  }
}

TEST_CASE("Subsurface entry directions are cosine-distributed into the surface with the body's share (chi2)",
          "[materials][subsurface][chi2]") {
  const SubsurfaceMaterial material(skin());
  for (float theta : {10.0f, 70.0f}) {
    const Vec3 wo = directionFromDegrees(theta, 0);
    const float share = 1 - material.coatAlbedo(wo);
    const DirectionFunction pdf = [&](const Vec3& wi) { return wi.z() < 0 ? double(share * -wi.z() / kPi) : 0.0; };
    const Chi2Outcome outcome = chi2OfSamples(material, wo, true, pdf, std::uint32_t(200 + theta));
    INFO("theta " << theta << ": " << outcome.summary);
    CHECK_FALSE(outcome.rejected);
  }
}

TEST_CASE("The subsurface exit lobe samples as its pdf says (chi2) and scatters all it receives",
          "[materials][subsurface][chi2]") {
  const SubsurfaceMaterial material(skin());
  const Material& exit = material.subsurface()->exitLobe();
  const auto failures = chi2MaterialFailures(exit, {Vec3::UnitZ()}, 300);
  CHECK(failures.empty());
  CHECK(integrateScattering(exit, Vec3::UnitZ(), 0, 1) == Approx(1).margin(0.003));
}

TEST_CASE("The coat's tabulated albedo agrees with quadrature of its BRDF", "[materials][subsurface]") {
  const SubsurfaceMaterial material(skin());
  for (float theta : {0.0f, 45.0f, 75.0f, 88.0f}) {
    const Vec3 wo = directionFromDegrees(theta, 0);
    INFO("theta " << theta);
    const double quadrature = integrateScattering(material, wo, 0, 1);
    CHECK(material.coatAlbedo(wo) == Approx(quadrature).epsilon(0.01));
    // A dielectric of index 1.4 reflects 2.8 % along the normal, more towards grazing.
    CHECK(quadrature > 0.02);
  }
}

TEST_CASE("Light from any view splits between coat and body without loss or gain", "[materials][subsurface]") {
  const SubsurfaceMaterial material(skin());
  for (float theta : {0.0f, 50.0f, 80.0f}) {
    const Vec3 wo = directionFromDegrees(theta, 30);
    const ScatteringEstimate estimate = estimateScattering(material, wo, 400000, 9);
    INFO("theta " << theta << ": " << estimate.total().transpose());
    // What the coat loses between microfacets (no sample) is within the margin: under 0.5 %.
    CHECK(estimate.total()[0] == Approx(1).margin(0.006));
    CHECK(estimate.total()[0] <= 1.002);
  }
}

TEST_CASE("The body's medium follows from albedo and mean free path", "[materials][subsurface]") {
  SubsurfaceParameters p = skin();
  p.albedo = Color(0.6f, 0.35f, 0.25f);
  p.radius = Color(0.1f, 0.05f, 0.02f);
  const SubsurfaceMaterial material(p);
  const SubsurfaceMedium medium = material.subsurface()->mediumFor(p.albedo);
  for (int c = 0; c < 3; ++c) {
    CHECK(medium.extinction[c] == Approx(1 / p.radius[c]));
    CHECK(ChandrasekharH(medium.single_scattering_albedo[c]).sphericalAlbedo() == Approx(p.albedo[c]).margin(1e-4));
  }
  CHECK(medium.single_scattering_albedo[0] > medium.single_scattering_albedo[1]);
}

TEST_CASE("Subsurface parameters out of range are refused, naming the parameter", "[materials][subsurface]") {
  SubsurfaceParameters p = skin();
  p.radius = Color(0.1f, 0.0f, 0.1f);
  CHECK_THROWS_WITH(SubsurfaceMaterial(p), Catch::Contains("radius"));
  p = skin();
  p.albedo = Color(1.2f, 0.5f, 0.5f);
  CHECK_THROWS_WITH(SubsurfaceMaterial(p), Catch::Contains("albedo"));
  p = skin();
  p.ior = 1.0f;
  CHECK_THROWS_WITH(SubsurfaceMaterial(p), Catch::Contains("ior"));
  p = skin();
  p.lobe_mix = -0.1f;
  CHECK_THROWS_WITH(SubsurfaceMaterial(p), Catch::Contains("lobe_mix"));
}
