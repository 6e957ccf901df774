// SYNTHETIC skin maps in the head template's UV layout (docs/head-template.md, "UVs"; texel
// convention of face/texture_image.h), made by code from the template's surface, regions and
// feature points: no photographs. Deterministic: the same spec and size give the same texels,
// bit for bit, with any number of threads.
//
// - albedo (linear Rec.709 reflectance, each channel clamped to [0.02, 0.9]): the base colour
//   (the face's own texture if it has one, else `skinColor` with redder lips inside a sharp
//   vermilion border, flushed cheeks, a bluish shade under the eyes and `beardShadow` over the
//   beard area), times a low-frequency blotchy variation and darker pores;
// - roughness (GGX perceptual roughness): 0.5, lower over the oily T-zone (forehead, nose)
//   and the wet lips, higher in pores;
// - specular (a weight 0–1 on the specular lobe): 1, less in pores;
// - normal (tangent space, Raw): from a height field of pores (about 1 mm apart, up to 120 µm
//   deep, larger and denser on the nose and cheeks), crossed fine wrinkles, the lips' vertical
//   furrows and a micro-relief; x along the
//   tangent (increasing u), y along the bitangent (increasing v), z the outward normal,
//   stored as n · 0.5 + 0.5.
// Pores are sampled 2 × 2 per texel of the scalar maps, which are made at half the albedo's
// resolution, so that they average rather than alias.
#pragma once

#include "face/texture_image.h"
#include "template/head_template.h"

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace orator::rig {

// A one-channel map with TextureImage's texel convention.
struct ScalarTexture {
  int width = 0, height = 0;
  std::vector<float> texels;  // row-major, row 0 at v = 1

  float at(int row, int column) const { return texels[std::size_t(row) * std::size_t(width) + std::size_t(column)]; }
};

struct SkinMapSpec {
  Eigen::Vector3f skinColor{0.62f, 0.42f, 0.33f};  // linear Rec.709, used where there is no face texture
  // The face's own colour (Face Space's texture of a designed face, a scan's extracted
  // texture), any size, in the template's UV layout; the procedural detail multiplies it.
  std::optional<TextureImage> faceTexture;
  float beardShadow = 0.3f;  // 0 none … 1 a dark shaven beard
  std::uint64_t seed = 16;
};

// `threads`: 0 uses every core; any count gives the same texels.
TextureImage skinAlbedoMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads = 0);
ScalarTexture skinRoughnessMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads = 0);
ScalarTexture skinSpecularMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads = 0);
TextureImage skinNormalMap(const HeadTemplate& head, const SkinMapSpec& spec, int size, int threads = 0);

}  // namespace orator::rig
