// A normal map bends the shading normal in the frame of the surface's uvs (issue 16): a flat
// skin-like square under a sun 45 degrees from the vertical, its normal map tilting every normal
// 30 degrees towards the sun or away from it. Light leaves a subsurface body through its exit
// lobe, Lambertian about the bent normal, so the square is cos 15° / cos 75° = 3.7 times as bright
// tilted towards the sun as away. Flipping the layout's u (a mirrored texture) must flip the
// tilt's effect, since the tangent follows +u.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "integrator/frame_renderer.h"
#include "materials/subsurface_material.h"
#include "scene_builders.h"

using namespace orator::render;
namespace fs = std::filesystem;

namespace {

// A constant normal map tilted by `degrees` about the bitangent (towards +u for positive).
fs::path tiltedNormalMap(float degrees) {
  const fs::path folder = fs::temp_directory_path() / "orator_normal_map_test";
  fs::create_directories(folder);
  const float a = degrees * float(M_PI) / 180;
  const float texel[3] = {0.5f + 0.5f * std::sin(a), 0.5f, 0.5f + 0.5f * std::cos(a)};
  OIIO::ImageBuf image(OIIO::ImageSpec(8, 8, 3, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(image, texel);
  const fs::path file = folder / ("tilt" + std::to_string(int(degrees)) + ".exr");
  REQUIRE(image.write(file.string()));
  return file;
}

// The mean of a small film looking straight down at the square's centre.
double renderSquare(float tilt_degrees, bool mirrored_u) {
  SceneDescription scene;
  scene.camera = orator::test::cameraLookingDown(500);
  SubsurfaceParameters p;
  p.albedo = Color::Constant(0.8f);
  p.radius = Color::Constant(0.01f);
  p.specular = 0;
  p.normal_texture = std::make_shared<ImageTexture>(tiltedNormalMap(tilt_degrees));
  scene.materials = {std::make_shared<SubsurfaceMaterial>(p)};
  TriangleMesh square = orator::test::floorQuad(10);
  // u along +x (or -x), v along -z: corners (-10, -10), (10, -10), (10, 10), (-10, 10) in x, z.
  const float u0 = mirrored_u ? 1.0f : 0.0f, u1 = 1 - u0;
  square.uvs = {{u0, 1}, {u1, 1}, {u1, 0}, {u0, 0}};
  scene.meshes = {square};
  DistantLight sun;
  sun.direction = Vec3(1, 1, 0).normalized();
  sun.irradiance_w_per_m2 = 3;
  scene.distant_lights = {sun};
  RenderSettings settings;
  settings.width = settings.height = 8;
  settings.samples_per_pixel = 64;
  settings.depths = {8, 4, 4, 4};
  const Film film = renderFrame(FrameScene(scene, false), settings).film;
  double sum = 0;
  for (int i = 0; i < film.width * film.height; ++i) sum += film.rgba[4 * size_t(i)];
  return sum / (film.width * film.height);
}

}  // namespace

TEST_CASE("a normal map tilts the shading normal along +u, and a mirrored layout mirrors it",
          "[integrator][texture]") {
  const double towards = renderSquare(30, false), away = renderSquare(-30, false);
  INFO("towards the sun " << towards << ", away " << away);
  CHECK(towards / away == Approx(std::cos(15 * M_PI / 180) / std::cos(75 * M_PI / 180)).epsilon(0.08));
  const double mirrored = renderSquare(30, true);
  CHECK(mirrored == Approx(away).epsilon(0.05));
}
