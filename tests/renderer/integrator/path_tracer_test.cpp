#include <catch2/catch.hpp>
#include <cmath>

#include "integrator/frame_renderer.h"
#include "materials/rough_conductor.h"
#include "materials/rough_dielectric.h"
#include "materials/subsurface_material.h"
#include "scene_builders.h"

using namespace orator::render;
using namespace orator::test;

namespace {

struct FilmMean {
  Color mean = Color::Zero();
  Color standard_error = Color::Zero();  // of that mean, from the variance AOV
};

FilmMean meanOf(const Film& film) {
  FilmMean result;
  Color variance = Color::Zero();
  const size_t n = size_t(film.width) * film.height;
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      result.mean[c] += film.rgba[4 * i + size_t(c)];
      variance[c] += film.variance[3 * i + size_t(c)];
    }
  result.mean /= float(n);
  // Pixels are independent: the variance of the mean of n pixel means.
  result.standard_error = (variance / float(n * n)).cwiseSqrt();
  return result;
}

// Two estimates of the same image agree within 4 combined standard errors per channel.
void requireSameMean(const FilmMean& a, const FilmMean& b) {
  for (int c = 0; c < 3; ++c) {
    const float sigma = std::sqrt(a.standard_error[c] * a.standard_error[c] + b.standard_error[c] * b.standard_error[c]);
    INFO("channel " << c << ": " << a.mean[c] << " vs " << b.mean[c] << ", sigma " << sigma);
    CHECK(std::abs(a.mean[c] - b.mean[c]) < 4.0f * sigma);
    CHECK(sigma < 0.02f * a.mean[c]);  // and the check is not lost in noise
  }
}

RenderSettings settings(int size, int spp) {
  RenderSettings s;
  s.width = size;
  s.height = size;
  s.samples_per_pixel = spp;
  s.seed = 11;
  return s;
}

}  // namespace

TEST_CASE("path tracer: white furnace - an albedo-1 diffuse sphere in a uniform environment renders 1", "[integrator][physics]") {
  SceneDescription scene;
  scene.camera.position = {0, 0, 40};
  scene.camera.look_at = {0, 0, 0};
  scene.camera.focal_length_mm = 80;  // the sphere fills the frame
  scene.materials = {diffuse(1.0f)};
  scene.meshes = {uvSphere({0, 0, 0}, 10)};
  scene.environment = EnvironmentLight{};  // uniform radiance 1
  const FrameScene prepared(scene, false);
  const Film film = renderFrame(prepared, settings(24, 64)).film;
  const FilmMean m = meanOf(film);
  for (int c = 0; c < 3; ++c) CHECK(m.mean[c] == Approx(1.0f).epsilon(0.01));
  // Every pixel, not just the mean: the sphere must be indistinguishable from the sky.
  for (size_t i = 0; i < film.rgba.size(); i += 4) REQUIRE(film.rgba[i] == Approx(1.0f).epsilon(0.05));
  CHECK(film.rgba[4 * (12 * 24 + 12) + 3] == 1.0f);  // the centre pixel sees the sphere
}

TEST_CASE("path tracer: a diffuse plane under a rect light matches the closed-form irradiance", "[integrator][physics]") {
  // A 40 × 20 cm light 50 cm above the floor, facing down, 30 W. The camera looks straight
  // down through a narrow lens at the floor point under the light's centre.
  const float w = 40, h = 20, d = 50, power = 30, albedo = 0.5f;
  SceneDescription scene;
  scene.camera.position = {0, 30, 0};
  scene.camera.look_at = {0, 0, 0};
  scene.camera.up = {0, 0, -1};
  scene.camera.focal_length_mm = 2000;  // a few millimetres of floor in view
  scene.materials = {diffuse(albedo)};
  scene.meshes = {floorQuad(500)};
  RectLight light;
  light.center = {0, d, 0};
  light.half_u = {w / 2, 0, 0};
  light.half_v = {0, 0, h / 2};  // half_u × half_v = -Y: it faces the floor
  light.power_w = power;
  scene.rect_lights = {light};
  const FrameScene prepared(scene, false);
  const FilmMean m = meanOf(renderFrame(prepared, settings(16, 1024)).film);

  // Irradiance under the centre: four corner configurations of the parallel-rectangle form
  // factor, F = 1/2π [A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))], A = a/d, B = b/d.
  const double a = w / 2.0 / d, b = h / 2.0 / d;
  const double corner = (a / std::sqrt(1 + a * a) * std::atan(b / std::sqrt(1 + a * a)) +
                         b / std::sqrt(1 + b * b) * std::atan(a / std::sqrt(1 + b * b))) /
                        (2.0 * M_PI);
  const double radiance = power / (M_PI * (w * h / 1e4));  // W/m²/sr, area in m²
  const double irradiance = M_PI * radiance * 4.0 * corner;
  const double expected = albedo / M_PI * irradiance;
  INFO("expected " << expected << ", rendered " << m.mean.x() << " ± " << m.standard_error.x());
  CHECK(m.mean.x() == Approx(expected).epsilon(0.01));
  CHECK(m.standard_error.x() < 0.003 * expected);  // the 1 % check is not lost in noise
}

namespace {

// Diffuse, glossy metal and rough glass under a rect light, a sphere light and an environment:
// every estimator of the integrator has work to do.
SceneDescription mixedScene() {
  SceneDescription scene;
  scene.camera.position = {0, 25, 70};
  scene.camera.look_at = {0, 8, 0};
  scene.materials = {diffuse(0.6f),
                     std::make_shared<RoughConductor>(*measuredConductorIor("gold"), GgxDistribution(0.15f)),
                     std::make_shared<RoughDielectric>(1.5f, GgxDistribution(0.2f))};
  scene.meshes = {floorQuad(200, 0, 0), uvSphere({-12, 8, 0}, 8, 24, 48, 1), uvSphere({12, 8, 0}, 8, 24, 48, 2)};
  RectLight key;
  key.center = {30, 60, 30};
  key.half_u = {10, 0, 0};
  key.half_v = {0, -6, 6};
  key.power_w = 40;
  SphereLight fill;
  fill.center = {-40, 30, 20};
  fill.radius_cm = 4;
  fill.power_w = 10;
  scene.rect_lights = {key};
  scene.sphere_lights = {fill};
  EnvironmentLight sky;
  sky.uniform_radiance = {0.2f, 0.25f, 0.3f};
  scene.environment = sky;
  return scene;
}

}  // namespace

TEST_CASE("path tracer: MIS on and off converge to the same mean", "[integrator][physics]") {
  SceneDescription scene = mixedScene();
  const FrameScene prepared(scene, false);
  RenderSettings s = settings(32, 256);
  s.width = 48;
  const FilmMean with_mis = meanOf(renderFrame(prepared, s).film);
  s.multiple_importance_sampling = false;
  s.seed = 12;
  requireSameMean(with_mis, meanOf(renderFrame(prepared, s).film));
}

TEST_CASE("path tracer: one thread and two threads give bit-identical frames", "[integrator][determinism]") {
  SceneDescription scene = mixedScene();
  // The gold sphere becomes skin: its random walks must not depend on the thread either.
  SubsurfaceParameters skin;
  skin.radius = Color(1.0f, 0.5f, 0.3f);
  scene.materials.push_back(std::make_shared<SubsurfaceMaterial>(skin));
  scene.meshes[1].material = int(scene.materials.size()) - 1;
  scene.camera.f_stop = 2.8f;  // depth of field
  scene.camera.focus_distance_cm = 60;
  scene.meshes[1].positions_close = scene.meshes[1].positions;  // motion blur
  for (Vec3& p : scene.meshes[1].positions_close) p.x() += 3;
  const FrameScene prepared(scene, true);
  RenderSettings s = settings(40, 8);
  s.shutter_open = -0.25f;
  s.shutter_close = 0.25f;
  s.threads = 1;
  const Film one = renderFrame(prepared, s).film;
  s.threads = 2;
  const Film two = renderFrame(prepared, s).film;
  CHECK(one.rgba == two.rgba);
  CHECK(one.variance == two.variance);
  CHECK(one.depth == two.depth);
  CHECK(one.normal == two.normal);
  CHECK(one.object_id == two.object_id);
  s.seed = 12;
  CHECK(renderFrame(prepared, s).film.rgba != one.rgba);  // and the seed does change the noise
}

TEST_CASE("path tracer: the AOVs describe the first surface", "[integrator][aov]") {
  SceneDescription scene;
  scene.camera = cameraLookingDown();
  scene.materials = {diffuse(0.25f), diffuse(0.75f)};
  scene.meshes = {floorQuad(100, 0, 0), floorQuad(5, 10, 1)};  // a small raised card in the middle
  scene.background = {0.1f, 0.2f, 0.3f};
  const FrameScene prepared(scene, false);
  const Film film = renderFrame(prepared, settings(33, 4)).film;
  const size_t centre = film.index(16, 16), edge = film.index(0, 16);
  CHECK(film.albedo[3 * centre] == Approx(0.75f));
  CHECK(film.albedo[3 * edge] == Approx(0.25f));
  CHECK(film.object_id[centre] == 1.0f);
  CHECK(film.material_id[edge] == 0.0f);
  CHECK(film.depth[centre] == Approx(40.0f).epsilon(1e-4));
  CHECK(film.normal[3 * centre + 1] == Approx(1.0f));
  CHECK(film.position[3 * centre + 1] == Approx(10.0f).epsilon(1e-4));
  CHECK(film.sample_count[centre] == 4.0f);
  // Nothing lights the scene and the background lights nothing.
  CHECK(film.rgba[4 * centre] == 0.0f);
}

TEST_CASE("path tracer: escaped camera rays see the background with zero alpha", "[integrator][aov]") {
  SceneDescription scene;
  scene.camera.position = {0, 50, 0};
  scene.camera.look_at = {0, 100, 0};
  scene.camera.up = {0, 0, -1};
  scene.materials = {diffuse(0.5f)};
  scene.meshes = {floorQuad(100)};
  scene.background = {0.1f, 0.2f, 0.3f};
  const Film film = renderFrame(FrameScene(scene, false), settings(8, 2)).film;
  const float* p = film.pixelRgba(3, 3);
  CHECK(p[0] == Approx(0.1f));
  CHECK(p[2] == Approx(0.3f));
  CHECK(p[3] == 0.0f);
  CHECK(std::isinf(film.pixelDepth(3, 3)));
  CHECK(film.object_id[film.index(3, 3)] == -1.0f);
}

TEST_CASE("path tracer: adaptive sampling stops converged pixels early and keeps the mean", "[integrator][adaptive]") {
  SceneDescription scene = mixedScene();
  const FrameScene prepared(scene, false);
  RenderSettings s = settings(32, 512);
  const Film full = renderFrame(prepared, s).film;
  s.adaptive_threshold = 0.02f;
  s.adaptive_min_samples = 32;
  const Film adaptive = renderFrame(prepared, s).film;
  double samples = 0;
  float fewest = 1e9f;
  for (float n : adaptive.sample_count) samples += n, fewest = std::min(fewest, n);
  CHECK(fewest >= 32.0f);
  CHECK(samples < 0.8 * 512.0 * 32 * 32);  // it did stop somewhere
  const FilmMean a = meanOf(adaptive), f = meanOf(full);
  for (int c = 0; c < 3; ++c) CHECK(a.mean[c] == Approx(f.mean[c]).epsilon(0.02));
}

TEST_CASE("path tracer: the firefly clamp only removes energy", "[integrator]") {
  SceneDescription scene = mixedScene();
  const FrameScene prepared(scene, false);
  RenderSettings s = settings(24, 64);
  const FilmMean unclamped = meanOf(renderFrame(prepared, s).film);
  s.clamp_indirect = 0.05f;
  const FilmMean clamped = meanOf(renderFrame(prepared, s).film);
  CHECK(clamped.mean.sum() < unclamped.mean.sum());
}

TEST_CASE("path tracer: with a tight depth limit MIS on and off still agree", "[integrator][physics]") {
  // The last vertex's light-sampled share is MIS-weighted; its BSDF share must still be found.
  SceneDescription scene = mixedScene();
  const FrameScene prepared(scene, false);
  RenderSettings s = settings(32, 256);
  s.depths.total = 2;
  const FilmMean with_mis = meanOf(renderFrame(prepared, s).film);
  s.multiple_importance_sampling = false;
  s.seed = 12;
  requireSameMean(with_mis, meanOf(renderFrame(prepared, s).film));
}

TEST_CASE("path tracer: a light seen directly covers its pixels (alpha)", "[integrator][aov]") {
  SceneDescription scene;
  scene.camera.position = {0, 0, 0};
  scene.camera.look_at = {0, 100, 0};
  scene.camera.up = {0, 0, -1};
  scene.materials = {diffuse(0.5f)};
  RectLight panel;
  panel.center = {0, 50, 0};
  panel.half_u = {100, 0, 0};
  panel.half_v = {0, 0, 100};  // half_u × half_v = -Y: facing the camera below
  scene.rect_lights = {panel};
  const Film film = renderFrame(FrameScene(scene, false), settings(8, 2)).film;
  CHECK(film.rgba[4 * film.index(4, 4) + 3] == 1.0f);
  CHECK(film.rgba[4 * film.index(4, 4)] > 0.0f);
}
