#include "face/face_space.h"

#include <stdexcept>

namespace orator::rig {
namespace {

Eigen::VectorXd stack(const Shape& shape) {
  Eigen::VectorXd v(3 * shape.size());
  for (size_t i = 0; i < shape.size(); ++i) v.segment<3>(3 * i) = shape[i].cast<double>();
  return v;
}

Eigen::MatrixXd stackAll(const std::vector<Shape>& shapes) {
  if (shapes.size() < 2) throw std::invalid_argument("FaceSpace: needs at least two shapes");
  Eigen::MatrixXd samples(3 * shapes.front().size(), Eigen::Index(shapes.size()));
  for (size_t j = 0; j < shapes.size(); ++j) {
    if (shapes[j].size() != shapes.front().size())
      throw std::invalid_argument("FaceSpace: shapes differ in vertex count");
    samples.col(Eigen::Index(j)) = stack(shapes[j]);
  }
  return samples;
}

}  // namespace

FaceSpace::FaceSpace(const std::vector<Shape>& shapes) : pca_(stackAll(shapes)) {}

Eigen::VectorXd FaceSpace::coordinates(const Shape& shape) const {
  if (int(shape.size()) != vertexCount()) throw std::invalid_argument("FaceSpace: shape has the wrong vertex count");
  return pca_.coordinates(stack(shape));
}

Shape FaceSpace::reconstruct(const Eigen::VectorXd& coordinates) const {
  const Eigen::VectorXd stacked = pca_.reconstruct(coordinates);
  Shape shape(vertexCount());
  for (int i = 0; i < vertexCount(); ++i) shape[i] = stacked.segment<3>(3 * i).cast<float>();
  return shape;
}

}  // namespace orator::rig
