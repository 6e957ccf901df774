#include "synthetic/procedural_skin_maps.h"

#include "synthetic/skin_texel_atlas.h"
#include "synthetic/solid_noise.h"
#include "template/skin_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace orator::rig {
namespace {

constexpr int kRegionCount = int(SkinRegion::neck) + 1;
constexpr int kBorderRing = 4;  // the mouth loop of the vermilion border (feature_points.cpp)

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.f, 1.f);
  return t * t * (3 - 2 * t);
}

// Where a texel lies on the face, each 0…1, per skin vertex (interpolated per texel).
struct VertexMasks {
  std::vector<float> vermilion;   // ½ on the border loop, 1 inside it: the red of the lips
  std::vector<float> tzone;       // forehead and nose, the oily skin
  std::vector<float> flush;       // the malar cheeks
  std::vector<float> underEye;    // below the lower lids
  std::vector<float> beard;       // the shaven beard's area
  std::vector<float> largePores;  // nose and cheeks
  std::vector<float> poreless;    // lips, lids, the cavities
};

// Region labels change from one face to the next; real skin's zones fade over centimetres.
// Each pass averages a vertex with its quads' other corners.
void smoothOverSkin(const QuadMesh& skin, std::vector<float>& mask, int passes) {
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<float> sum(mask.size(), 0.f);
    std::vector<int> count(mask.size(), 0);
    for (const auto& face : skin.faces)
      for (int v : face)
        for (int u : face) sum[std::size_t(v)] += mask[std::size_t(u)], ++count[std::size_t(v)];
    for (std::size_t v = 0; v < mask.size(); ++v) mask[v] = sum[v] / float(count[v]);
  }
}

float gaussian(float distance, float sigma) { return std::exp(-0.5f * distance * distance / (sigma * sigma)); }

VertexMasks vertexMasks(const HeadTemplate& head) {
  const QuadMesh& skin = head.skin;
  const std::size_t n = skin.positions.size();
  std::vector<std::array<float, kRegionCount>> weight(n, std::array<float, kRegionCount>{});
  std::vector<int> faceCount(n, 0);
  for (std::size_t f = 0; f < skin.faces.size(); ++f)
    for (int v : skin.faces[f]) {
      weight[std::size_t(v)][std::size_t(head.faceRegions[f])] += 1;
      ++faceCount[std::size_t(v)];
    }
  for (std::size_t v = 0; v < n; ++v)
    for (float& w : weight[v]) w /= float(std::max(1, faceCount[v]));
  auto w = [&](std::size_t v, SkinRegion r) { return weight[v][std::size_t(r)]; };

  const SkinGrid grid = makeSkinGrid();  // the template's own vertex order: the mouth's loops
  auto point = [&](const char* name) { return skin.positions[std::size_t(head.featurePoints.at(name))]; };
  const std::array<Eigen::Vector3f, 2> flushCentre = {0.5f * (point("5.1") + point("5.3")),
                                                      0.5f * (point("5.2") + point("5.4"))};
  const Eigen::Vector3f below(0, 0.45f, 0);
  const std::array<Eigen::Vector3f, 2> underEyeCentre = {point("3.9") - below, point("3.10") - below};
  const float subnasaleY = point("9.15").y();

  VertexMasks m;
  for (auto* mask : {&m.vermilion, &m.tzone, &m.flush, &m.underEye, &m.beard, &m.largePores, &m.poreless})
    mask->resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Vector3f& p = skin.positions[v];
    const SkinSample& s = grid.samples[v];
    const bool mouth = s.feature == SkinFeature::mouth;
    m.vermilion[v] = mouth && s.ring > kBorderRing ? 1.f : mouth && s.ring == kBorderRing ? 0.5f : 0.f;
    m.tzone[v] = std::min(1.f, w(v, SkinRegion::forehead) + w(v, SkinRegion::nose) + w(v, SkinRegion::nostril_cavity) +
                                   0.5f * w(v, SkinRegion::brows));
    m.flush[v] = std::max(gaussian((p - flushCentre[0]).norm(), 1.5f), gaussian((p - flushCentre[1]).norm(), 1.5f));
    m.underEye[v] = (1 - w(v, SkinRegion::eyelid_upper)) * std::max(gaussian((p - underEyeCentre[0]).norm(), 0.6f),
                                                                    gaussian((p - underEyeCentre[1]).norm(), 0.6f));
    // Below the nose on the front of the face, and the chin, jaw and upper neck all round.
    const float belowNose = 1 - smoothstep(subnasaleY - 0.4f, subnasaleY + 0.3f, p.y());
    const float front = w(v, SkinRegion::cheeks) + w(v, SkinRegion::lips_upper) + w(v, SkinRegion::lips_lower);
    m.beard[v] = (1 - m.vermilion[v]) * std::min(1.f, w(v, SkinRegion::chin) + w(v, SkinRegion::jaw) +
                                                          0.5f * w(v, SkinRegion::neck) + front * belowNose);
    m.largePores[v] = std::min(1.f, w(v, SkinRegion::nose) + 0.7f * m.flush[v] + 0.3f * w(v, SkinRegion::cheeks));
    m.poreless[v] =
        std::min(1.f, 2 * m.vermilion[v] + w(v, SkinRegion::mouth_cavity) + w(v, SkinRegion::nostril_cavity) +
                          0.7f * (w(v, SkinRegion::eyelid_upper) + w(v, SkinRegion::eyelid_lower)) +
                          0.5f * w(v, SkinRegion::ears));
  }
  for (auto* mask : {&m.tzone, &m.beard, &m.largePores}) smoothOverSkin(skin, *mask, 4);
  return m;
}

// The masks and the frame at one texel.
struct SkinPoint {
  Eigen::Vector3f position;
  Eigen::Vector2f uv;
  const SkinTriangleFrame* frame = nullptr;
  float vermilion = 0, tzone = 0, flush = 0, underEye = 0, beard = 0, largePores = 0, poreless = 0;
};

class SkinField {
 public:
  SkinField(const HeadTemplate& head, const SkinMapSpec& spec)
      : head_(head), spec_(spec), masks_(vertexMasks(head)), noise_(spec.seed) {}

  SkinPoint at(const SkinTexelAtlas& atlas, int row, int column) const {
    const SkinTexel& texel = atlas.at(row, column);
    SkinPoint s;
    s.position = atlas.interpolate(texel, head_.skin.positions);
    s.uv = {(float(column) + 0.5f) / float(atlas.width), 1 - (float(row) + 0.5f) / float(atlas.height)};
    s.frame = &atlas.triangles[std::size_t(texel.triangle)];
    s.vermilion = smoothstep(0.3f, 0.7f, atlas.interpolate(texel, masks_.vermilion));
    s.tzone = atlas.interpolate(texel, masks_.tzone);
    s.flush = atlas.interpolate(texel, masks_.flush);
    s.underEye = atlas.interpolate(texel, masks_.underEye);
    s.beard = atlas.interpolate(texel, masks_.beard);
    s.largePores = atlas.interpolate(texel, masks_.largePores);
    s.poreless = std::max(s.vermilion, atlas.interpolate(texel, masks_.poreless));
    return s;
  }

  // How deep a pore is at p: 0 outside pores, up to 1 at the bottom of the deepest.
  float pore(const Eigen::Vector3f& p, const SkinPoint& s) const {
    if (s.poreless >= 1) return 0.f;
    auto layer = [&](float spacing, float radius, const Eigen::Vector3f& shift) {
      const SolidNoise::Cell cell = noise_.cellular(p / spacing + shift, radius / spacing);
      return smoothstep(radius, 0.3f * radius, cell.distance * spacing) * (0.4f + 0.6f * cell.random);
    };
    const float fine = layer(0.11f, 0.028f, Eigen::Vector3f::Zero());
    const float large = layer(0.085f, 0.042f, Eigen::Vector3f(0.37f, 0.71f, 0.13f));
    return (1 - s.poreless) * std::max((1 - 0.5f * s.largePores) * fine, s.largePores * large);
  }

  // Skin relief in cm: pores up to 120 µm deep, crossed fine wrinkles 50 µm, the lips' vertical
  // furrows 80 µm, a micro-relief of 20 µm. Deeper than most real pores, since the map resolves
  // them over only a few texels, which flattens their slopes.
  float height(const Eigen::Vector3f& p, const SkinPoint& s) const {
    auto furrows = [&](const Eigen::Vector3f& q) {
      const float r = 1 - std::abs(noise_.value(q));
      return r * r * r * r;
    };
    const float c = 0.5f, d = 0.866f;  // a second family at 60°
    const float skinLines =
        0.5f *
        (furrows(Eigen::Vector3f(2.f * p.x(), 11.f * p.y(), 2.f * p.z())) +
         furrows(Eigen::Vector3f(11.f * (c * p.x() + d * p.y()), 2.f * (d * p.x() - c * p.y()), 11.f * p.z() + 40.f)));
    const float lipLines = furrows(Eigen::Vector3f(14.f * p.x(), 1.5f * p.y(), 14.f * p.z() + 80.f));
    return -0.012f * pore(p, s) - 0.005f * (1 - s.vermilion) * (1 - s.poreless) * skinLines -
           0.008f * s.vermilion * lipLines + 0.002f * noise_.fractal(25.f * p + Eigen::Vector3f(9, 9, 9), 2);
  }

  // The mean pore depth over a texel, from 2 × 2 samples across it.
  float texelPore(const SkinPoint& s, int width, int height) const {
    float sum = 0;
    for (float a : {-0.25f, 0.25f})
      for (float b : {-0.25f, 0.25f})
        sum += pore(s.position + a * s.frame->cmPerU / float(width) * s.frame->tangent +
                        b * s.frame->cmPerV / float(height) * s.frame->bitangent,
                    s);
    return 0.25f * sum;
  }

  Eigen::Vector3f baseColor(const SkinPoint& s) const {
    if (spec_.faceTexture) return spec_.faceTexture->sample(s.uv);
    auto tint = [](const Eigen::Vector3f& by, float amount) -> Eigen::Vector3f {
      return Eigen::Vector3f::Ones() + amount * (by - Eigen::Vector3f::Ones());
    };
    Eigen::Vector3f c = spec_.skinColor;
    // The vermilion: blood close under a thin, unpigmented epidermis.
    c = c.cwiseProduct(tint(Eigen::Vector3f(0.80f, 0.42f, 0.48f), s.vermilion));
    c = c.cwiseProduct(tint(Eigen::Vector3f(1.05f, 0.93f, 0.95f), s.flush * (1 - s.vermilion)));
    c = c.cwiseProduct(tint(Eigen::Vector3f(0.94f, 0.92f, 0.97f), s.underEye));
    c = c.cwiseProduct(tint(Eigen::Vector3f(0.86f, 0.88f, 0.95f), spec_.beardShadow * s.beard));
    return c;
  }

  Eigen::Vector3f albedo(const SkinPoint& s, float pore) const {
    const float blotch = noise_.fractal(0.6f * s.position, 4);
    const float redness = noise_.fractal(1.1f * s.position + Eigen::Vector3f(51, 13, 7), 3);
    const Eigen::Vector3f variation =
        (1 + 0.07f * blotch) * Eigen::Vector3f(1 + 0.05f * redness, 1 - 0.015f * redness, 1 - 0.02f * redness);
    const Eigen::Vector3f c = baseColor(s).cwiseProduct(variation) * (1 - 0.15f * pore);
    return c.cwiseMax(0.02f).cwiseMin(0.9f);
  }

  float roughness(const SkinPoint& s, float pore) const {
    const float r = 0.5f - 0.12f * s.tzone * (1 - s.vermilion) - 0.2f * s.vermilion + 0.15f * pore +
                    0.03f * noise_.fractal(2.f * s.position + Eigen::Vector3f(3, 61, 29), 2);
    return std::clamp(r, 0.2f, 0.8f);
  }

  float specular(const SkinPoint& s, float pore) const {
    return std::clamp(1 - 0.6f * pore + 0.04f * noise_.fractal(3.f * s.position + Eigen::Vector3f(71, 5, 3), 2), 0.f,
                      1.f);
  }

  // −∇h in the texel's tangent frame, by central differences one texel across.
  Eigen::Vector3f normal(const SkinPoint& s, int width, int height) const {
    const float du = s.frame->cmPerU / float(width), dv = s.frame->cmPerV / float(height);
    if (du <= 0 || dv <= 0) return Eigen::Vector3f::UnitZ();
    const Eigen::Vector3f& p = s.position;
    const float ht =
        (this->height(p + du * s.frame->tangent, s) - this->height(p - du * s.frame->tangent, s)) / (2 * du);
    const float hb =
        (this->height(p + dv * s.frame->bitangent, s) - this->height(p - dv * s.frame->bitangent, s)) / (2 * dv);
    return Eigen::Vector3f(-ht, -hb, 1).normalized();
  }

 private:
  const HeadTemplate& head_;
  const SkinMapSpec& spec_;
  VertexMasks masks_;
  SolidNoise noise_;
};

// Calls texel(row, column) for every texel, rows spread over `threads`; each texel is written by
// one call that depends on nothing else, so the result does not depend on the thread count.
void forEachTexel(int width, int height, int threads, const std::function<void(int, int)>& texel) {
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
      for (int r = rows.begin(); r < rows.end(); ++r)
        for (int c = 0; c < width; ++c) texel(r, c);
    });
  });
}

TextureImage rgbMap(int size, int threads, const std::function<Eigen::Vector3f(int, int)>& texel) {
  TextureImage map;
  map.width = map.height = size;
  map.texels.resize(std::size_t(size) * std::size_t(size));
  forEachTexel(size, size, threads, [&](int r, int c) { map.at(r, c) = texel(r, c); });
  return map;
}

ScalarTexture scalarMap(int size, int threads, const std::function<float(int, int)>& texel) {
  ScalarTexture map;
  map.width = map.height = size;
  map.texels.resize(std::size_t(size) * std::size_t(size));
  forEachTexel(size, size, threads,
               [&](int r, int c) { map.texels[std::size_t(r) * std::size_t(size) + std::size_t(c)] = texel(r, c); });
  return map;
}

}  // namespace

TextureImage skinAlbedoMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads) {
  const SkinField field(head, spec);
  const SkinTexelAtlas atlas = makeSkinTexelAtlas(head.skin, size, size);
  return rgbMap(size, threads, [&](int r, int c) {
    const SkinPoint s = field.at(atlas, r, c);
    return field.albedo(s, field.pore(s.position, s));
  });
}

namespace {

// A scalar map of the skin: `value` of the field at each texel, with that texel's pore.
ScalarTexture scalarSkinMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads,
                            float (SkinField::*value)(const SkinPoint&, float) const) {
  const SkinField field(head, spec);
  const SkinTexelAtlas atlas = makeSkinTexelAtlas(head.skin, size, size);
  return scalarMap(size, threads, [&](int r, int c) {
    const SkinPoint s = field.at(atlas, r, c);
    return (field.*value)(s, field.texelPore(s, size, size));
  });
}

}  // namespace

ScalarTexture skinRoughnessMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads) {
  return scalarSkinMap(head, spec, size, threads, &SkinField::roughness);
}

ScalarTexture skinSpecularMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads) {
  return scalarSkinMap(head, spec, size, threads, &SkinField::specular);
}

TextureImage skinNormalMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads) {
  const SkinField field(head, spec);
  const SkinTexelAtlas atlas = makeSkinTexelAtlas(head.skin, size, size);
  return rgbMap(size, threads, [&](int r, int c) {
    const Eigen::Vector3f n = field.normal(field.at(atlas, r, c), size, size);
    return Eigen::Vector3f(0.5f * n + Eigen::Vector3f::Constant(0.5f));
  });
}

}  // namespace orator::rig
