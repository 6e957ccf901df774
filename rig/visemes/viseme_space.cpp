#include "visemes/viseme_space.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace orator::rig {

VisemeSpace::VisemeSpace(DeformationPca pca, const Eigen::MatrixXd& sphered, const FastIcaOptions& options)
    : pca_(std::move(pca)), ica_(fastIca(sphered, options)) {
  modes_ = pca_.components() * pca_.variance().cwiseSqrt().asDiagonal() * ica_.unmixing.transpose();
}

VisemeSpace VisemeSpace::fromDeformations(const Eigen::MatrixXd& deformations, const VisemeSpaceOptions& options) {
  DeformationPca pca = DeformationPca::fromDeformations(deformations, options.componentCount);
  const Eigen::MatrixXd sphered = pca.sphereAll(deformations);
  return VisemeSpace(std::move(pca), sphered, options.ica);
}

VisemeSpace VisemeSpace::fromBasis(const Eigen::MatrixXd& basis, const Eigen::MatrixXd& weights,
                                   const VisemeSpaceOptions& options) {
  DeformationPca pca = DeformationPca::fromBasis(basis, weights, options.componentCount);
  const Eigen::MatrixXd sphered = pca.sphereAllWeights(weights);
  return VisemeSpace(std::move(pca), sphered, options.ica);
}

Eigen::VectorXd VisemeSpace::coordinates(const Eigen::VectorXd& deformation) const {
  return ica_.unmixing * pca_.sphere(deformation);
}

Eigen::MatrixXd VisemeSpace::coordinatesAll(const Eigen::MatrixXd& deformations) const {
  return ica_.unmixing * pca_.sphereAll(deformations);
}

Eigen::VectorXd VisemeSpace::coordinatesOfWeights(const Eigen::VectorXd& weights) const {
  return ica_.unmixing * pca_.coordinatesOfWeights(weights).cwiseQuotient(pca_.variance().cwiseSqrt());
}

void VisemeSpace::checkCoordinates(Eigen::Index size) const {
  if (size != componentCount())
    throw std::invalid_argument("VisemeSpace: IC coordinates have " + std::to_string(size) + " entries, not " +
                                std::to_string(componentCount()));
}

Eigen::VectorXd VisemeSpace::deformation(const Eigen::VectorXd& s) const {
  checkCoordinates(s.size());
  return mean() + modes_ * s;
}

Shape VisemeSpace::shape(const Shape& neutral, const Eigen::VectorXd& s) const {
  if (int(neutral.size()) != vertexCount())
    throw std::invalid_argument("VisemeSpace: the neutral shape has " + std::to_string(neutral.size()) +
                                " vertices, not " + std::to_string(vertexCount()));
  const Eigen::VectorXd p = deformation(s);
  Shape shape(neutral.size());
  for (size_t v = 0; v < neutral.size(); ++v) shape[v] = neutral[v] + p.segment<3>(3 * Eigen::Index(v)).cast<float>();
  return shape;
}

Eigen::MatrixXd deformationSamples(const std::vector<Shape>& frames, const Shape& neutral) {
  Eigen::MatrixXd samples(3 * Eigen::Index(neutral.size()), Eigen::Index(frames.size()));
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].size() != neutral.size())
      throw std::invalid_argument("deformationSamples: frame " + std::to_string(i) + " has " +
                                  std::to_string(frames[i].size()) + " vertices, the neutral " +
                                  std::to_string(neutral.size()));
    for (size_t v = 0; v < neutral.size(); ++v)
      samples.block<3, 1>(3 * Eigen::Index(v), Eigen::Index(i)) = (frames[i][v] - neutral[v]).cast<double>();
  }
  return samples;
}

}  // namespace orator::rig
