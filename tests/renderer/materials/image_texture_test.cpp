// Image textures through OpenImageIO's TextureSystem: orientation (v up), wrapping, one-channel
// maps, and clear errors for files that are missing or are not images.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "materials/image_texture.h"
#include "materials/subsurface_material.h"

using namespace orator::render;
namespace fs = std::filesystem;

namespace {

// A 4 × 2 texture: the bottom row red, the top row blue, written tiled and MIP-mapped.
fs::path twoRowTexture(const fs::path& folder) {
  fs::create_directories(folder);
  OIIO::ImageBuf image(OIIO::ImageSpec(4, 2, 3, OIIO::TypeDesc::FLOAT));
  for (int x = 0; x < 4; ++x) {
    const float top[3] = {0.1f, 0.2f, 0.9f}, bottom[3] = {0.8f, 0.3f, 0.2f};
    image.setpixel(x, 0, top);     // row 0 is the image's top
    image.setpixel(x, 1, bottom);
  }
  const fs::path file = folder / "rows.exr";
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = 64;
  REQUIRE(OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, image, file.string(), config));
  return file;
}

}  // namespace

TEST_CASE("an image texture reads v upwards, as OBJ and USD do", "[materials][texture]") {
  const ImageTexture texture(twoRowTexture(fs::temp_directory_path() / "orator_texture_test"));
  const Color bottom = texture.lookup(Vec2(0.375f, 0.25f));
  const Color top = texture.lookup(Vec2(0.375f, 0.75f));
  CHECK(bottom.x() == Approx(0.8f).margin(0.01));
  CHECK(bottom.z() == Approx(0.2f).margin(0.01));
  CHECK(top.z() == Approx(0.9f).margin(0.01));
  // Periodic in u: one texture width further reads the same.
  CHECK((texture.lookup(Vec2(1.375f, 0.25f)) - bottom).norm() < 1e-4f);
}

TEST_CASE("a subsurface material's albedo texture sets its medium where light enters", "[materials][texture]") {
  SubsurfaceParameters p;
  p.albedo_texture = std::make_shared<ImageTexture>(twoRowTexture(fs::temp_directory_path() / "orator_texture_test"));
  const SubsurfaceMaterial material(p);
  const SubsurfaceMedium bottom = material.mediumFor(material.albedoAt(Vec2(0.5f, 0.25f)));
  const SubsurfaceMedium top = material.mediumFor(material.albedoAt(Vec2(0.5f, 0.75f)));
  // Red albedo 0.8 below, 0.1 above: the red channel scatters far more below.
  CHECK(bottom.single_scattering_albedo.x() > 0.98f);
  CHECK(top.single_scattering_albedo.x() < 0.5f);
  CHECK(material.albedoAt(Vec2(0.5f, 0.75f)).z() == Approx(0.9f).margin(0.01));
}

TEST_CASE("a missing or unreadable texture is an error naming the file", "[materials][texture]") {
  const fs::path folder = fs::temp_directory_path() / "orator_texture_test";
  fs::create_directories(folder);
  CHECK_THROWS_WITH(ImageTexture(folder / "no_such.exr"), Catch::Contains("no_such.exr") && Catch::Contains("not found"));
  const fs::path junk = folder / "junk.exr";
  std::ofstream(junk) << "not an image";
  CHECK_THROWS_WITH(ImageTexture(junk), Catch::Contains("junk.exr"));
}
