#include "face/texture_space.h"

#include <stdexcept>

namespace orator::rig {
namespace {

Eigen::VectorXd stack(const TextureImage& texture) {
  Eigen::VectorXd v(3 * texture.texels.size());
  for (std::size_t i = 0; i < texture.texels.size(); ++i) v.segment<3>(Eigen::Index(3 * i)) = texture.texels[i].cast<double>();
  return v;
}

Eigen::MatrixXd stackAll(const std::vector<TextureImage>& textures) {
  if (textures.size() < 2) throw std::invalid_argument("TextureSpace: needs at least two textures");
  Eigen::MatrixXd samples(3 * textures.front().texels.size(), Eigen::Index(textures.size()));
  for (std::size_t j = 0; j < textures.size(); ++j) {
    if (textures[j].width != textures.front().width || textures[j].height != textures.front().height)
      throw std::invalid_argument("TextureSpace: textures differ in size");
    samples.col(Eigen::Index(j)) = stack(textures[j]);
  }
  return samples;
}

}  // namespace

TextureSpace::TextureSpace(const std::vector<TextureImage>& textures)
    : width_(textures.empty() ? 0 : textures.front().width),
      height_(textures.empty() ? 0 : textures.front().height),
      pca_(stackAll(textures)) {}

Eigen::VectorXd TextureSpace::coordinates(const TextureImage& texture) const {
  if (texture.width != width_ || texture.height != height_)
    throw std::invalid_argument("TextureSpace: texture has the wrong size");
  return pca_.coordinates(stack(texture));
}

TextureImage TextureSpace::reconstruct(const Eigen::VectorXd& coordinates) const {
  const Eigen::VectorXd stacked = pca_.reconstruct(coordinates);
  TextureImage texture;
  texture.width = width_;
  texture.height = height_;
  texture.texels.resize(std::size_t(width_) * std::size_t(height_));
  for (std::size_t i = 0; i < texture.texels.size(); ++i) texture.texels[i] = stacked.segment<3>(Eigen::Index(3 * i)).cast<float>();
  return texture;
}

}  // namespace orator::rig
