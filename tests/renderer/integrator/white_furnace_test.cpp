// The white furnace through the whole integrator (issue 21): a lossless sphere in a uniform
// environment of radiance 1 must render 1 wherever it is seen, whatever its material, roughness
// or index. A 4 × 4 pixel film looks at one spot of the sphere through a very long lens, at its
// centre and near its silhouette, so only the pixels checked are rendered.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "integrator/frame_renderer.h"
#include "materials/rough_conductor.h"
#include "materials/rough_dielectric.h"
#include "materials/subsurface_material.h"
#include "scene_builders.h"

using namespace orator::render;
using namespace orator::test;

namespace {

constexpr float kRadius = 10;
// |eta + i k| huge: Fresnel reflectance 1 - 4e-8 at normal incidence, a perfect mirror's.
const ComplexIor kPerfectReflector{Color::Ones(), Color::Constant(1e4f)};

struct SpotMean {
  double mean = 0;
  // Of that mean, from the spread of the pixels' means: each pixel's samples are scrambled
  // independently, so its mean is an independent estimate of nearly the same value (the spot is
  // 0.2 cm wide). The variance AOV would overstate the error of stratified samples several times.
  double standard_error = 0;
};

// The spot at `impact` sphere radii from the centre, seen along -z; the film spans 0.2 cm there.
// 6 × 6 pixels of `spp` samples.
SpotMean renderSpot(std::shared_ptr<const Material> material, float impact, std::uint32_t seed, int spp = 256,
                    bool clear_cover = false) {
  SceneDescription scene;
  scene.camera.position = {impact * kRadius, 0, 400};
  scene.camera.look_at = {impact * kRadius, 0, 0};
  scene.camera.focal_length_mm = 400 * 36 / 0.2f;
  scene.materials = {std::move(material)};
  scene.meshes = {uvSphere({0, 0, 0}, kRadius, 96, 192)};
  scene.environment = EnvironmentLight{};  // uniform radiance 1
  if (clear_cover) {
    // A diffuse albedo-1 sphere inside a shadow-free glass shell (an eye under its cornea).
    scene.materials.push_back(diffuse(1.0f));
    scene.meshes.push_back(uvSphere({0, 0, 0}, 0.8f * kRadius, 96, 192, 1));
    scene.meshes[0].casts_shadows = false;
  }
  RenderSettings settings;
  settings.width = settings.height = 6;
  settings.samples_per_pixel = spp;
  settings.seed = seed;
  // Deep enough for light trapped by total internal reflection: a sphere keeps the angle of a
  // ray inside it, so past the critical angle only roughness lets light out, after up to a
  // thousand bounces (eta 2.4, alpha 0.02-0.05, near the silhouette: 6 % lost at depth 64).
  settings.depths = {4096, 4096, 4096, 4096};
  const Film film = renderFrame(FrameScene(scene, false), settings).film;
  SpotMean spot;
  double sum_of_squares = 0;
  const int n = film.width * film.height;
  for (int i = 0; i < n; ++i) {
    REQUIRE(film.rgba[4 * size_t(i) + 3] == 1.0f);  // every pixel sees the sphere
    const double value = film.rgba[4 * size_t(i)];
    spot.mean += value;
    sum_of_squares += value * value;
  }
  spot.mean /= n;
  spot.standard_error = std::sqrt(std::max(0.0, sum_of_squares / n - spot.mean * spot.mean) / (n - 1));
  return spot;
}

// Within 1 % of 1, and the check not lost in noise: rough glass of high index is noisy (the
// compensation weights up what single scattering keeps), so a spot gets more samples until its
// standard error is below 0.3 %.
void requireFurnace(const std::shared_ptr<const Material>& material, const std::string& what, std::uint32_t seed) {
  for (float impact : {0.0f, 0.95f}) {
    int spp = 256;
    SpotMean spot = renderSpot(material, impact, seed, spp);
    while (spot.standard_error > 0.0025 && spp < 8192) {
      spp *= 4;
      spot = renderSpot(material, impact, seed, spp);
    }
    INFO(what << ", impact " << impact << " R, " << spp << " spp: " << spot.mean << " ± " << spot.standard_error);
    CHECK(spot.mean == Approx(1).margin(0.01));
    CHECK(spot.standard_error < 0.003);
  }
}

const float kRoughnesses[] = {0.001f, 0.05f, 0.2f, 0.5f, 1.0f};

}  // namespace

TEST_CASE("white furnace: a diffuse albedo-1 sphere renders 1 at its centre and near its silhouette",
          "[integrator][physics][furnace]") {
  requireFurnace(diffuse(1.0f), "diffuse", 1);
}

TEST_CASE("white furnace: a perfectly reflecting rough conductor renders 1 at every roughness",
          "[integrator][physics][furnace]") {
  for (float alpha : kRoughnesses)
    requireFurnace(std::make_shared<RoughConductor>(kPerfectReflector, GgxDistribution(alpha)),
                   "conductor alpha " + std::to_string(alpha), 2);
}

TEST_CASE("white furnace: without compensation a rough perfect reflector loses what single scattering loses",
          "[integrator][physics][furnace]") {
  // The figures: 0.95 / 0.69 / 0.31 at the centre for alpha 0.2 / 0.5 / 1.
  const std::pair<float, double> cases[] = {{0.2f, 0.95}, {0.5f, 0.69}, {1.0f, 0.31}};
  for (const auto& [alpha, expected] : cases) {
    const SpotMean spot = renderSpot(
        std::make_shared<RoughConductor>(kPerfectReflector, GgxDistribution(alpha), EnergyCompensation::kOff), 0, 3);
    INFO("alpha " << alpha << ": " << spot.mean);
    CHECK(spot.mean == Approx(expected).margin(0.01));
  }
}

TEST_CASE("white furnace: rough glass renders 1 at every roughness and index, crossed both ways",
          "[integrator][physics][furnace]") {
  for (float eta : {1.01f, 1.33f, 1.5f, 2.4f})
    for (float alpha : kRoughnesses) {
      std::ostringstream what;
      what << "dielectric eta " << eta << ", alpha " << alpha;
      requireFurnace(std::make_shared<RoughDielectric>(eta, GgxDistribution(alpha)), what.str(), 4);
    }
}

TEST_CASE("white furnace: an albedo-1 sphere under a shadow-free glass cover renders 1",
          "[integrator][physics][furnace]") {
  // Light reaches the inner sphere by shadow rays through the cover, in the cover's medium
  // (n^2 brighter), and by paths that refract out through it, weighted by MIS as if the cover were
  // not there. With n = 1.2 and the inner sphere at 0.8 of the cover's radius no ray from it meets
  // the cover beyond the critical angle (asin 0.8 = 53 < 56 degrees), where shadow rays would pass
  // but light could not; what remains is the cover's Fresnel reflection (about 1 %), which shadow
  // rays leave out. Without the radiance scaling (n^2 = 1.44 on the shadow rays' share), or with
  // both estimators counted in full, the check fails.
  for (float eta : {1.01f, 1.2f}) {
    const auto cover = std::make_shared<RoughDielectric>(eta, GgxDistribution(0.02f));
    for (float impact : {0.0f, 0.5f}) {
      const SpotMean spot = renderSpot(cover, impact, 5, 256, true);
      INFO("eta " << eta << ", impact " << impact << " R: " << spot.mean << " ± " << spot.standard_error);
      CHECK(spot.mean == Approx(1).margin(0.015));
      CHECK(spot.standard_error < 0.003);
    }
  }
}

TEST_CASE("white furnace: an albedo-1 subsurface sphere renders 1 through its coat, walk and exit lobe",
          "[integrator][physics][furnace][subsurface]") {
  // The mean free path is a tenth of the sphere's radius and a third of it, the coat smooth and
  // rough: light that enters must all come out again somewhere, and the coat's reflection plus
  // what enters must make 1. Without the exit lobe's normalisation (1 / (1 - mean coat albedo))
  // the sphere renders several per cent too dark.
  for (float radius : {1.0f, 3.0f})
    for (float roughness : {0.1f, 0.6f}) {
      SubsurfaceParameters p;
      p.albedo = Color::Ones();
      p.radius = Color::Constant(radius);
      p.roughness = roughness;
      p.roughness_2 = std::min(1.0f, 2 * roughness);
      std::ostringstream what;
      what << "subsurface radius " << radius << " cm, roughness " << roughness;
      requireFurnace(std::make_shared<SubsurfaceMaterial>(p), what.str(), 6);
    }
}
