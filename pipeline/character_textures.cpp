#include "pipeline/character_textures.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "io/atomic_output_path.h"
#include "pipeline/rig_model_cache.h"
#include "synthetic/procedural_eye_maps.h"
#include "synthetic/procedural_teeth_map.h"

namespace orator::pipeline {
namespace {

// Bump when a generator's output changes, so that no cached file of the old code is reused.
constexpr char kGeneratorVersion[] = "orator-procedural-textures-1";

// FNV-1a 64, as the rig model's fingerprint (rig/visemes/rig_model_io.h).
class Fingerprint {
 public:
  Fingerprint& bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 0x100000001B3ull;
    return *this;
  }
  template <class T>
  Fingerprint& add(const T& value) {
    return bytes(&value, sizeof value);
  }
  Fingerprint& add(const Eigen::Vector3f& v) { return add(v.x()).add(v.y()).add(v.z()); }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

Fingerprint fingerprintOf(const char* map, int size) {
  Fingerprint f;
  f.bytes(kGeneratorVersion, sizeof kGeneratorVersion).bytes(map, std::strlen(map)).add(size);
  return f;
}

// The skin maps are functions of the template's surface and UVs too.
Fingerprint& addTemplate(Fingerprint& f, const rig::HeadTemplate& head) {
  for (const Eigen::Vector3f& p : head.skin.positions) f.add(p);
  for (const Eigen::Vector2f& t : head.skin.uvs) f.add(t.x()).add(t.y());
  return f;
}

Fingerprint& addColors(Fingerprint& f, const rig::SkinMapSpec& spec) {
  f.add(spec.skinColor).add(spec.beardShadow).add(spec.faceTexture.has_value());
  if (spec.faceTexture) {
    f.add(spec.faceTexture->width).add(spec.faceTexture->height);
    for (const Eigen::Vector3f& t : spec.faceTexture->texels) f.add(t);
  }
  return f;
}

// Tiled, MIP-mapped, half-float EXR through make_texture, to a temporary name and renamed.
void writeTiledTexture(const std::filesystem::path& path, int width, int height, int channels,
                       const std::vector<float>& pixels) {
  const OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
  const OIIO::ImageBuf image(spec, const_cast<float*>(pixels.data()));
  OIIO::ImageSpec config;
  config.format = OIIO::TypeDesc::HALF;
  config.tile_width = config.tile_height = 64;
  config.attribute("compression", "zip");
  config.attribute("wrapmodes", "clamp,clamp");
  config.attribute("maketx:fileformatname", "openexr");
  config.attribute("maketx:filtername", "box");
  AtomicOutputPath output(path);
  if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, image, output.temporary().string(), config))
    throw std::runtime_error(path.string() + ": cannot write the texture: " + OIIO::geterror());
  output.commit();
}

std::vector<float> flatten(const rig::TextureImage& image) {
  std::vector<float> pixels;
  pixels.reserve(3 * image.texels.size());
  for (const Eigen::Vector3f& t : image.texels) pixels.insert(pixels.end(), {t.x(), t.y(), t.z()});
  return pixels;
}

// The file of one map: reused if there, else made and written.
template <class Make>
std::filesystem::path cachedMap(const std::filesystem::path& folder, const char* map, const Fingerprint& key,
                                const Make& make) {
  const std::filesystem::path path = folder / (std::string(map) + "_" + key.hex() + ".exr");
  if (std::filesystem::is_regular_file(path)) return path;
  const auto image = make();
  if constexpr (std::is_same_v<std::decay_t<decltype(image)>, rig::ScalarTexture>)
    writeTiledTexture(path, image.width, image.height, 1, image.texels);
  else
    writeTiledTexture(path, image.width, image.height, 3, flatten(image));
  return path;
}

void ensureFolder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    throw std::runtime_error("cannot make the texture cache folder '" + folder.string() +
                             "': " + (error ? error.message() : "it is not a folder"));
}

}  // namespace

std::filesystem::path characterTextureFolder() { return rigModelCacheFolder() / "textures"; }

rig::SkinMapSpec skinMapSpecOf(const Character& character) {
  rig::SkinMapSpec spec;
  spec.skinColor = character.spec.skin_color;
  spec.faceTexture = character.faceTexture;
  if (character.spec.face && character.spec.face->sex) spec.beardShadow = 0.6f * *character.spec.face->sex;
  return spec;
}

CharacterTextureFiles characterTextures(const Character& character, const std::filesystem::path& folder,
                                        const CharacterTextureSizes& sizes, int threads) {
  ensureFolder(folder);
  const rig::HeadTemplate& head = headTemplate();
  const rig::SkinMapSpec skin = skinMapSpecOf(character);
  const Eigen::Vector3f iris = character.spec.iris_color;

  CharacterTextureFiles files;
  // Only the albedo depends on the character's colours; the relief maps are shared.
  auto skinKey = [&](const char* map, int size) {
    Fingerprint key = fingerprintOf(map, size);
    return addTemplate(key, head).add(skin.seed);
  };
  Fingerprint key = skinKey("skin_albedo", sizes.skin);
  files.skin_albedo = cachedMap(folder, "skin_albedo", addColors(key, skin),
                                [&] { return rig::skinAlbedoMap(head, skin, sizes.skin, threads); });
  files.skin_roughness = cachedMap(folder, "skin_roughness", skinKey("skin_roughness", sizes.skin_scalar),
                                   [&] { return rig::skinRoughnessMap(head, skin, sizes.skin_scalar, threads); });
  files.skin_specular = cachedMap(folder, "skin_specular", skinKey("skin_specular", sizes.skin_scalar),
                                  [&] { return rig::skinSpecularMap(head, skin, sizes.skin_scalar, threads); });
  files.skin_normal = cachedMap(folder, "skin_normal", skinKey("skin_normal", sizes.skin),
                                [&] { return rig::skinNormalMap(head, skin, sizes.skin, threads); });
  key = fingerprintOf("iris", sizes.eye);
  files.iris = cachedMap(folder, "iris", key.add(iris), [&] { return rig::irisMap(iris, sizes.eye); });
  key = fingerprintOf("sclera", sizes.eye);
  files.sclera = cachedMap(folder, "sclera", key, [&] { return rig::scleraMap(sizes.eye); });
  key = fingerprintOf("teeth", sizes.teeth);
  files.teeth = cachedMap(folder, "teeth", key, [&] { return rig::teethMap(sizes.teeth, sizes.teeth / 4); });
  return files;
}

}  // namespace orator::pipeline
