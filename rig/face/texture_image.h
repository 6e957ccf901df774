// A colour texture in the head template's UV layout (docs/head-template.md, "UVs"): linear
// Rec.709 reflectance, row 0 at the top (v = 1), texel (row, column) centred at
// u = (column + ½) / width, v = 1 − (row + ½) / height, as OBJ and the renderer read UVs.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace orator::rig {

struct TextureImage {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> texels;  // row-major

  Eigen::Vector3f& at(int row, int column) { return texels[std::size_t(row) * std::size_t(width) + std::size_t(column)]; }
  const Eigen::Vector3f& at(int row, int column) const {
    return texels[std::size_t(row) * std::size_t(width) + std::size_t(column)];
  }
  // Bilinear at (u, v), clamped to the edge texels.
  Eigen::Vector3f sample(const Eigen::Vector2f& uv) const;
};

// A half-float RGB EXR, written to a temporary name and renamed. Throws std::runtime_error
// naming the file.
void writeTextureExr(const std::filesystem::path& path, const TextureImage& texture);

}  // namespace orator::rig
