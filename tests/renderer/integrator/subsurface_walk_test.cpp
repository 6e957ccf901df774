// The random walk against the exact solution (issue 16): a semi-infinite slab with isotropic
// scattering and an index-matched boundary reflects, of light arriving along the normal,
// 1 - sqrt(1 - omega) H(1), and of diffuse light 1 - 2 sqrt(1 - omega) ∫ H mu dmu, with
// Chandrasekhar's H computed numerically (materials/chandrasekhar_h.h, itself checked against
// his table). The three channels carry single-scattering albedos 0.5, 0.9 and 0.99 with
// different mean free paths (a slab's reflectance does not depend on the scale), so the test
// also checks that the channel-mixing of the walk leaves each channel unbiased.
#include <catch2/catch.hpp>
#include <cmath>

#include "integrator/frame_renderer.h"
#include "integrator/subsurface_walk.h"
#include "materials/chandrasekhar_h.h"
#include "materials/subsurface_material.h"
#include "sampling/concentric_disk.h"
#include "sampling/hash_random.h"
#include "scene_builders.h"

using namespace orator::render;

namespace {

// A box 4000 cm wide and 2000 cm deep, its top face at y = 0, outward normals: to a walk with
// mean free paths of 1-2 cm it is a half space.
TriangleMesh slab() {
  TriangleMesh mesh;
  const float w = 2000, d = 2000;
  for (int k = 0; k < 8; ++k) mesh.positions.emplace_back(k & 1 ? w : -w, k & 2 ? 0.0f : -d, k & 4 ? w : -w);
  // Each face counter-clockwise seen from outside.
  mesh.indices = {2, 6, 7, 2, 7, 3,  0, 1, 5, 0, 5, 4,  0, 4, 6, 0, 6, 2,
                  1, 3, 7, 1, 7, 5,  0, 2, 3, 0, 3, 1,  4, 5, 7, 4, 7, 6};
  return mesh;
}

struct Reflectance {
  Color mean = Color::Zero(), standard_error = Color::Zero();
};

Reflectance walkReflectance(bool diffuse_light, int walks) {
  EmbreeScene bvh(false);
  const unsigned boundary = bvh.addMesh(slab(), 1);
  bvh.commit();
  SubsurfaceMedium medium;
  medium.extinction = Color(1.0f, 0.5f, 2.0f);
  medium.single_scattering_albedo = Color(0.5f, 0.9f, 0.99f);
  Eigen::Array3d sum = Eigen::Array3d::Zero(), sum_of_squares = Eigen::Array3d::Zero();
  RayCounts rays;
  for (int k = 0; k < walks; ++k) {
    Vec3 direction(0, -1, 0);
    if (diffuse_light) {
      const PixelSampleRandom random(7, std::uint32_t(k), 0, 0);
      const Vec2 d = concentricSampleDisk(Vec2(random.uniform(0), random.uniform(1)));
      direction = Vec3(d.x(), -std::sqrt(std::max(0.0f, 1 - d.squaredNorm())), d.y());
    }
    const auto exit = walkSubsurface(bvh, boundary, Vec3(0, 0, 0), Vec3(0, -1, 0), direction, 0, medium,
                                     WalkRandoms{1, std::uint32_t(k), 0}, rays);
    if (!exit) continue;
    // Only exits through the top face count; none should reach another.
    REQUIRE(std::abs(exit->ray.origin.y() + exit->hit.t * exit->ray.direction.y()) < 1.0f);
    const Eigen::Array3d w = exit->weight.cast<double>().array();
    sum += w;
    sum_of_squares += w * w;
  }
  Reflectance r;
  const Eigen::Array3d mean = sum / walks;
  r.mean = mean.cast<float>().matrix();
  r.standard_error = ((sum_of_squares / walks - mean * mean) / walks).sqrt().cast<float>().matrix();
  return r;
}

void checkAgainstExact(const Reflectance& r, bool diffuse_light) {
  const double omegas[3] = {0.5, 0.9, 0.99};
  for (int c = 0; c < 3; ++c) {
    const ChandrasekharH h(omegas[c]);
    const double exact = diffuse_light ? h.sphericalAlbedo() : h.planarAlbedo(1.0);
    INFO("omega " << omegas[c] << ": walk " << r.mean[c] << " ± " << r.standard_error[c] << ", exact " << exact);
    // Within 1 %, and the estimate itself good to a third of that.
    CHECK(r.standard_error[c] < 0.0033 * exact);
    CHECK(std::abs(r.mean[c] - exact) < 0.01 * exact);
  }
}

}  // namespace

TEST_CASE("The random walk reflects diffuse light as Chandrasekhar's H-function says", "[integrator][subsurface]") {
  const bool diffuse_light = true;
  checkAgainstExact(walkReflectance(diffuse_light, 400000), diffuse_light);
}

TEST_CASE("The random walk reflects light along the normal as Chandrasekhar's H-function says",
          "[integrator][subsurface]") {
  const bool diffuse_light = false;
  checkAgainstExact(walkReflectance(diffuse_light, 400000), diffuse_light);
}

TEST_CASE("A thick, flat subsurface slab in a uniform environment renders its albedo", "[integrator][subsurface]") {
  // The whole path: camera, coat (off), entry, walk, exit lobe, and the environment found by the
  // exit lobe's samples. Flat and thick, so the albedo mapping is exact.
  SceneDescription scene;
  scene.camera = orator::test::cameraLookingDown(500);
  SubsurfaceParameters p;
  p.albedo = Color(0.62f, 0.42f, 0.33f);
  p.specular = 0;
  scene.materials = {std::make_shared<SubsurfaceMaterial>(p)};
  scene.meshes = {slab()};
  scene.environment = EnvironmentLight{};
  RenderSettings settings;
  settings.width = settings.height = 8;
  settings.samples_per_pixel = 1024;
  settings.depths = {64, 64, 64, 64};
  const Film film = renderFrame(FrameScene(scene, false), settings).film;
  Color mean = Color::Zero();
  for (int i = 0; i < film.width * film.height; ++i)
    for (int c = 0; c < 3; ++c) mean[c] += film.rgba[4 * size_t(i) + size_t(c)] / float(film.width * film.height);
  INFO("rendered " << mean.transpose() << ", albedo " << p.albedo.transpose());
  for (int c = 0; c < 3; ++c) CHECK(mean[c] == Approx(p.albedo[c]).epsilon(0.015));
}
