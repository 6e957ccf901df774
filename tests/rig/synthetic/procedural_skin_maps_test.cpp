// The SYNTHETIC skin maps (rig/synthetic/procedural_skin_maps.h): deterministic for any thread
// count, physically plausible, with the lips, forehead and cheeks where the template has them.
#include "synthetic/procedural_skin_maps.h"

#include "synthetic/skin_texel_atlas.h"

#include <catch2/catch.hpp>
#include <type_traits>

using namespace orator::rig;

namespace {

const HeadTemplate& head() {
  static const HeadTemplate h = makeHeadTemplate();
  return h;
}

// A skin vertex's UV (the first face corner that uses it).
Eigen::Vector2f uvOf(int vertex) {
  const QuadMesh& skin = head().skin;
  for (std::size_t f = 0; f < skin.faces.size(); ++f)
    for (std::size_t k = 0; k < 4; ++k)
      if (skin.faces[f][k] == vertex) return skin.uvs[std::size_t(skin.faceUvs[f][k])];
  FAIL("vertex " << vertex << " is in no face");
  return {};
}

Eigen::Vector2f featureUv(const char* name) { return uvOf(head().featurePoints.at(name)); }

// The mean of a map over the texels within `radius` texels of uv.
template <class Map>
auto meanAround(const Map& map, const Eigen::Vector2f& uv, int radius) {
  using Value = std::decay_t<decltype(map.at(0, 0))>;
  const int column = int(uv.x() * float(map.width)), row = int((1 - uv.y()) * float(map.height));
  Value sum = map.at(row, column);
  sum -= map.at(row, column);
  int count = 0;
  for (int r = row - radius; r <= row + radius; ++r)
    for (int c = column - radius; c <= column + radius; ++c) sum += map.at(r, c), ++count;
  return Value(sum / float(count));
}

float redness(const Eigen::Vector3f& c) { return c.x() / c.sum(); }

const TextureImage& albedo() {
  static const TextureImage map = skinAlbedoMap(head(), SkinMapSpec{}, 512);
  return map;
}

}  // namespace

TEST_CASE("skin maps: the same spec gives the same texels, on one thread or two", "[textures]") {
  const SkinMapSpec spec;
  const TextureImage one = skinAlbedoMap(head(), spec, 256, 1), two = skinAlbedoMap(head(), spec, 256, 2);
  CHECK(one.texels == two.texels);
  CHECK(one.texels == skinAlbedoMap(head(), spec, 256, 1).texels);
  CHECK(skinNormalMap(head(), spec, 256, 1).texels == skinNormalMap(head(), spec, 256, 2).texels);
  CHECK(skinRoughnessMap(head(), spec, 128, 1).texels == skinRoughnessMap(head(), spec, 128, 2).texels);
  SkinMapSpec other;
  other.seed = 17;
  CHECK_FALSE(skinAlbedoMap(head(), other, 256, 1).texels == one.texels);
}

TEST_CASE("skin atlas: every texel shows a point of the skin, the charts' texels the point at their UV", "[textures]") {
  const SkinTexelAtlas atlas = makeSkinTexelAtlas(head().skin, 256, 256);
  int inChart = 0;
  for (const SkinTexel& t : atlas.texels) {
    REQUIRE(t.triangle >= 0);
    inChart += t.inChart;
  }
  // The cylindrical unwrap and the crown island cover most of the map.
  CHECK(inChart > int(atlas.texels.size()) / 2);
  // The texel at the nose tip's UV lies within a texel's size of the nose tip.
  const Eigen::Vector2f uv = featureUv("9.3");
  const SkinTexel& texel = atlas.at(int((1 - uv.y()) * 256), int(uv.x() * 256));
  CHECK(texel.inChart);
  const Eigen::Vector3f point = atlas.interpolate(texel, head().skin.positions);
  CHECK((point - head().skin.positions[std::size_t(head().featurePoints.at("9.3"))]).norm() < 0.3f);
}

TEST_CASE("skin albedo: plausible reflectances, the lips redder than the cheeks and the forehead", "[textures]") {
  const TextureImage& map = albedo();
  Eigen::Vector3f lowest = Eigen::Vector3f::Constant(1), highest = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& t : map.texels) lowest = lowest.cwiseMin(t), highest = highest.cwiseMax(t);
  CHECK(lowest.minCoeff() >= 0.02f);
  CHECK(highest.maxCoeff() <= 0.9f);

  // The vermilion: halfway between the outer lip's middles (on the border) and the seam's.
  const Eigen::Vector2f upperLip = 0.5f * (featureUv("8.1") + featureUv("2.2")),
                        lowerLip = 0.5f * (featureUv("8.2") + featureUv("2.3"));
  const Eigen::Vector2f forehead = 0.5f * (featureUv("11.1") + 0.5f * (featureUv("4.1") + featureUv("4.2")));
  const Eigen::Vector3f lips = 0.5f * (meanAround(map, upperLip, 2) + meanAround(map, lowerLip, 2));
  const Eigen::Vector3f brow = meanAround(map, forehead, 4);
  const Eigen::Vector3f cheeks = 0.5f * (meanAround(map, featureUv("5.1"), 4) + meanAround(map, featureUv("5.2"), 4));
  CHECK(redness(lips) > redness(cheeks) + 0.05f);
  CHECK(redness(lips) > redness(brow) + 0.05f);
  CHECK(redness(cheeks) > redness(brow));  // the flush
  // The forehead keeps the character's colour: the variation only moves it a little.
  const Eigen::Vector3f skin = SkinMapSpec{}.skinColor;
  for (int k = 0; k < 3; ++k) CHECK(brow(k) == Approx(skin(k)).epsilon(0.08));
  // A defined border: just outside the upper lip's middle, skin again.
  const Eigen::Vector2f aboveBorder = featureUv("8.1") + 1.5f * (featureUv("8.1") - upperLip);
  CHECK(redness(meanAround(map, aboveBorder, 1)) < redness(lips) - 0.04f);
}

TEST_CASE("skin albedo: the face's own texture is its base colour", "[textures]") {
  // A texture greener on the character's left (u > ½) than on the right.
  SkinMapSpec spec;
  TextureImage face;
  face.width = face.height = 32;
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 32; ++c)
      face.texels.push_back(c >= 16 ? Eigen::Vector3f(0.3f, 0.5f, 0.3f) : Eigen::Vector3f(0.5f, 0.3f, 0.3f));
  spec.faceTexture = face;
  const TextureImage map = skinAlbedoMap(head(), spec, 256);
  const Eigen::Vector3f left = meanAround(map, featureUv("5.1"), 3), right = meanAround(map, featureUv("5.2"), 3);
  INFO("5.1 at u " << featureUv("5.1").x() << ", 5.2 at u " << featureUv("5.2").x());
  const Eigen::Vector3f& green = featureUv("5.1").x() > 0.5f ? left : right;
  const Eigen::Vector3f& red = featureUv("5.1").x() > 0.5f ? right : left;
  CHECK(green.y() > 1.3f * green.x());
  CHECK(red.x() > 1.3f * red.y());
  // The procedural detail still multiplies it: not one flat colour.
  CHECK_FALSE(map.at(128, 130) == map.at(128, 131));
}

TEST_CASE("skin roughness and specular: the oily T-zone and wet lips smoother, within range", "[textures]") {
  const ScalarTexture roughness = skinRoughnessMap(head(), SkinMapSpec{}, 512);
  const ScalarTexture specular = skinSpecularMap(head(), SkinMapSpec{}, 512);
  for (const auto* map : {&roughness, &specular})
    for (float t : map->texels) {
      REQUIRE(t >= 0);
      REQUIRE(t <= 1);
    }
  const Eigen::Vector2f forehead = 0.5f * (featureUv("11.1") + 0.5f * (featureUv("4.1") + featureUv("4.2")));
  const float lips = meanAround(roughness, 0.5f * (featureUv("8.2") + featureUv("2.3")), 2);
  const float brow = meanAround(roughness, forehead, 4), nose = meanAround(roughness, featureUv("9.3"), 2);
  const float cheek = meanAround(roughness, featureUv("5.3"), 4);
  CHECK(brow < cheek - 0.05f);
  CHECK(nose < cheek - 0.05f);
  CHECK(lips < cheek - 0.1f);
  float lowest = 1;
  for (float t : specular.texels) lowest = std::min(lowest, t);
  CHECK(lowest < 0.8f);  // the pores
}

TEST_CASE("skin normal map: unit normals, on average the surface's own", "[textures]") {
  const TextureImage map = skinNormalMap(head(), SkinMapSpec{}, 1024);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int tilted = 0;
  for (const Eigen::Vector3f& t : map.texels) {
    const Eigen::Vector3f n = 2 * t - Eigen::Vector3f::Ones();
    REQUIRE(n.norm() == Approx(1).margin(1e-4));
    mean += n.cast<double>();
    tilted += n.z() < 0.998f;  // 3.6°
  }
  mean /= double(map.texels.size());
  CHECK(mean.z() > 0.98);
  CHECK(std::abs(mean.x()) < 0.02);
  CHECK(std::abs(mean.y()) < 0.02);
  CHECK(tilted > int(map.texels.size()) / 20);  // there is relief to see
}
