// The character's texture files (pipeline/character_textures.h): tiled, MIP-mapped EXR in the
// cache folder, named by their inputs, reused when present; a folder that cannot be made is an
// error naming it.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include <fstream>

#include "pipeline/character_textures.h"
#include "support/temp_folder.h"

using namespace orator::pipeline;
using orator::test::TempFolder;

namespace {

const CharacterTextureSizes kSmall{128, 64, 64, 64};

Character defaultCharacter() {
  Character character;
  character.skin = headTemplate().skin.positions;
  return character;
}

struct TextureInfo {
  int width = 0, channels = 0, tile_width = 0, levels = 0;
  OIIO::TypeDesc format;
};

TextureInfo readInfo(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  REQUIRE(in);
  TextureInfo info;
  const OIIO::ImageSpec spec = in->spec();
  info.width = spec.width;
  info.channels = spec.nchannels;
  info.tile_width = spec.tile_width;
  info.format = spec.format;
  while (in->seek_subimage(0, info.levels)) ++info.levels;
  return info;
}

}  // namespace

TEST_CASE("character textures: seven tiled, MIP-mapped half-float EXRs in the folder", "[textures]") {
  TempFolder folder;
  const CharacterTextureFiles files = characterTextures(defaultCharacter(), folder / "cache", kSmall);
  for (const auto& [path, size, channels] : {std::tuple{files.skin_albedo, 128, 3},
                                             {files.skin_normal, 128, 3},
                                             {files.skin_roughness, 64, 1},
                                             {files.skin_specular, 64, 1},
                                             {files.iris, 64, 3},
                                             {files.sclera, 64, 3}}) {
    INFO(path);
    CHECK(path.parent_path() == folder / "cache");
    const TextureInfo info = readInfo(path);
    CHECK(info.width == size);
    CHECK(info.channels == channels);
    CHECK(info.tile_width == 64);
    CHECK(info.levels > 1);
    CHECK(info.format == OIIO::TypeDesc::HALF);
  }
  CHECK(files.skin_albedo.filename().string().rfind("skin_albedo_", 0) == 0);
  // No temporaries are left behind.
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder / "cache")) ++entries;
  CHECK(entries == 7);
}

TEST_CASE("character textures: files are reused for the same inputs, new ones made for others", "[textures]") {
  TempFolder folder;
  const CharacterTextureFiles first = characterTextures(defaultCharacter(), folder.path(), kSmall);
  const auto written = std::filesystem::last_write_time(first.skin_albedo);
  const CharacterTextureFiles again = characterTextures(defaultCharacter(), folder.path(), kSmall);
  CHECK(again.skin_albedo == first.skin_albedo);
  CHECK(std::filesystem::last_write_time(again.skin_albedo) == written);

  Character darker = defaultCharacter();
  darker.spec.skin_color = {0.30f, 0.18f, 0.12f};
  darker.spec.iris_color = {0.30f, 0.16f, 0.07f};
  const CharacterTextureFiles other = characterTextures(darker, folder.path(), kSmall);
  CHECK(other.skin_albedo != first.skin_albedo);
  CHECK(other.iris != first.iris);
  CHECK(other.skin_normal == first.skin_normal);  // the relief is not the colour's
  CHECK(other.sclera == first.sclera);
  CHECK(other.teeth == first.teeth);

  // A face's own texture is an input too, and drives the albedo.
  Character scanned = defaultCharacter();
  orator::rig::TextureImage face;
  face.width = face.height = 8;
  face.texels.assign(64, Eigen::Vector3f(0.2f, 0.4f, 0.2f));
  scanned.faceTexture = face;
  const CharacterTextureFiles textured = characterTextures(scanned, folder.path(), kSmall);
  CHECK(textured.skin_albedo != first.skin_albedo);
  auto in = OIIO::ImageInput::open(textured.skin_albedo.string());
  REQUIRE(in);
  std::vector<float> pixels(128 * 128 * 3);
  REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, pixels.data()));
  double red = 0, green = 0;
  for (std::size_t i = 0; i < pixels.size(); i += 3) red += pixels[i], green += pixels[i + 1];
  CHECK(green > 1.5 * red);
}

TEST_CASE("character textures: a folder that cannot be made is an error naming it", "[textures]") {
  TempFolder folder;
  const std::filesystem::path file = folder.write("not_a_folder", "x");
  const std::filesystem::path inside = file / "textures";
  try {
    characterTextures(defaultCharacter(), inside, kSmall);
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(e.what(), Catch::Contains(inside.string()));
  }
  CHECK(characterTextureFolder().filename() == "textures");
}
