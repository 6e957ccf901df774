#include "face/texture_extraction.h"

#include "template/uv_triangle_raster.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace orator::rig {
namespace {

enum class TexelState : unsigned char { outsideCharts, unseen, seen };

// Fills every texel that is not seen with the mean of its seen 4-neighbours, in passes, so
// the colour grows outwards from what the scanner saw (a deterministic dilation).
void fillFromNeighbours(TextureImage& texture, std::vector<TexelState>& state) {
  std::vector<bool> known(state.size());
  for (std::size_t i = 0; i < state.size(); ++i) known[i] = state[i] == TexelState::seen;
  if (std::none_of(known.begin(), known.end(), [](bool k) { return k; })) {
    std::fill(texture.texels.begin(), texture.texels.end(), Eigen::Vector3f::Constant(0.5f));
    return;
  }
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<bool> next = known;
    for (int r = 0; r < texture.height; ++r)
      for (int c = 0; c < texture.width; ++c) {
        const std::size_t i = std::size_t(r) * std::size_t(texture.width) + std::size_t(c);
        if (known[i]) continue;
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        int count = 0;
        for (const auto [dr, dc] : {std::array<int, 2>{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || rr >= texture.height || cc < 0 || cc >= texture.width) continue;
          const std::size_t j = std::size_t(rr) * std::size_t(texture.width) + std::size_t(cc);
          if (known[j]) sum += texture.texels[j], ++count;
        }
        if (count == 0) continue;
        texture.texels[i] = sum / float(count);
        next[i] = changed = true;
      }
    known.swap(next);
  }
}

}  // namespace

ExtractedTexture extractSkinTexture(const QuadMesh& skin, const CylindricalScan& scan, int size) {
  ExtractedTexture result;
  TextureImage& texture = result.texture;
  texture.width = texture.height = size;
  texture.texels.assign(std::size_t(size) * std::size_t(size), Eigen::Vector3f::Zero());
  std::vector<TexelState> state(texture.texels.size(), TexelState::outsideCharts);

  for (std::size_t f = 0; f < skin.faces.size(); ++f)
    for (const std::array<int, 3> corners : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      std::array<Eigen::Vector2f, 3> uv;
      std::array<Eigen::Vector3f, 3> p;
      for (int k = 0; k < 3; ++k) {
        uv[std::size_t(k)] = skin.uvs[std::size_t(skin.faceUvs[f][std::size_t(corners[std::size_t(k)])])];
        p[std::size_t(k)] = skin.positions[std::size_t(skin.faces[f][std::size_t(corners[std::size_t(k)])])];
      }
      forEachTexelInUvTriangle(uv, size, size, [&](int r, int c, const Eigen::Vector3f& w) {
        const Eigen::Vector3f point = w[0] * p[0] + w[1] * p[1] + w[2] * p[2];
        const std::size_t i = std::size_t(r) * std::size_t(size) + std::size_t(c);
        if (const auto color = scan.interpolatedColor(std::atan2(point.x(), point.z()), point.y())) {
          texture.texels[i] = *color;
          state[i] = TexelState::seen;
        } else if (state[i] == TexelState::outsideCharts) {
          state[i] = TexelState::unseen;
        }
      });
    }
  const auto seen = std::count(state.begin(), state.end(), TexelState::seen);
  const auto unseen = std::count(state.begin(), state.end(), TexelState::unseen);
  result.coverage = seen + unseen > 0 ? float(seen) / float(seen + unseen) : 0.f;
  fillFromNeighbours(texture, state);
  return result;
}

}  // namespace orator::rig
