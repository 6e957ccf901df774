#include "visemes/dots_to_topology.h"

#include "face/jaw_rig.h"

#include <Eigen/Dense>
#include <set>
#include <stdexcept>
#include <string>

namespace orator::rig {
namespace {

// Skin vertices at least `distance` from every dot, thinned greedily in vertex order to be at
// least `spacing` apart (which also keeps one of each pair of coincident slit vertices).
std::vector<int> stillAnchorVertices(const Shape& skin, const std::vector<float>& jawWeights,
                                     const std::vector<int>& dots, float distance, float spacing) {
  std::vector<int> still;
  for (size_t v = 0; v < skin.size(); ++v) {
    bool far = jawWeights[v] == 0.f;
    for (int d : dots) far = far && (skin[v] - skin[size_t(d)]).norm() >= distance;
    for (size_t k = 0; far && k < still.size(); ++k) far = (skin[v] - skin[size_t(still[k])]).norm() >= spacing;
    if (far) still.push_back(int(v));
  }
  return still;
}

}  // namespace

DotsToTopology::DotsToTopology(const HeadTemplate& head, const Shape& layout, std::vector<int> dotVertices,
                               const DotsToTopologyOptions& options)
    : layout_(layout), dotVertices_(std::move(dotVertices)), options_(options) {
  if (layout_.size() != head.skin.positions.size())
    throw std::invalid_argument("DotsToTopology: the layout has " + std::to_string(layout_.size()) +
                                " vertices, the template " + std::to_string(head.skin.positions.size()));
  std::set<int> seen;
  for (int v : dotVertices_) {
    if (v < 0 || size_t(v) >= layout_.size())
      throw std::invalid_argument("DotsToTopology: dot vertex " + std::to_string(v) + " is not on the skin");
    if (!seen.insert(v).second) throw std::invalid_argument("DotsToTopology: two dots on vertex " + std::to_string(v));
  }
  sideWeights_ = JawRig(head, head.skin.positions).skinWeights();
  stillVertices_ = stillAnchorVertices(layout_, sideWeights_, dotVertices_, options_.stillDistance, options_.stillSpacing);

  const Eigen::MatrixXd upper = networkWeights(true), lower = networkWeights(false);
  weights_.resize(Eigen::Index(layout_.size()), dotCount());
  for (Eigen::Index v = 0; v < weights_.rows(); ++v) {
    const double w = sideWeights_[size_t(v)];
    weights_.row(v) = (1 - w) * upper.row(v) + w * lower.row(v);
  }
}

std::vector<DotsToTopology::Anchor> DotsToTopology::anchorsOf(bool upper) const {
  std::vector<Anchor> anchors;
  for (int d = 0; d < dotCount(); ++d) {
    const float w = sideWeights_[size_t(dotVertices_[size_t(d)])];
    if (upper ? w < 1 : w > 0)
      anchors.push_back({d,
                         {layout_[size_t(dotVertices_[size_t(d)])], Eigen::Vector3f::Zero(), RbfKernel::smooth,
                          options_.dotRadius}});
  }
  for (int v : stillVertices_)
    anchors.push_back({-1, {layout_[size_t(v)], Eigen::Vector3f::Zero(), RbfKernel::smooth, options_.stillRadius}});
  return anchors;
}

// RbfNetwork's interpolant, solved once for a unit displacement of each dot: the same system
// [Φ P; Pᵀ 0] [w; c] = [d; 0], with one right-hand side per dot, then evaluated at every vertex.
Eigen::MatrixXd DotsToTopology::networkWeights(bool upper) const {
  const std::vector<Anchor> anchors = anchorsOf(upper);
  const int n = int(anchors.size());
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 4, n + 4);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 4, dotCount());
  for (int i = 0; i < n; ++i) {
    const RbfAnchor& a = anchors[size_t(i)].kernel;
    for (int j = 0; j < n; ++j) {
      const RbfAnchor& b = anchors[size_t(j)].kernel;
      system(i, j) = rbfKernelValue(b.kernel, b.radius, (a.position - b.position).norm());
    }
    system(i, n) = system(n, i) = 1;
    for (int c = 0; c < 3; ++c) system(i, n + 1 + c) = system(n + 1 + c, i) = a.position[c];
    if (anchors[size_t(i)].dot >= 0) rhs(i, anchors[size_t(i)].dot) = 1;
  }
  const Eigen::MatrixXd solution = system.completeOrthogonalDecomposition().solve(rhs);
  Eigen::MatrixXd basis(Eigen::Index(layout_.size()), n + 4);
  for (size_t v = 0; v < layout_.size(); ++v) {
    for (int i = 0; i < n; ++i) {
      const RbfAnchor& a = anchors[size_t(i)].kernel;
      basis(Eigen::Index(v), i) = rbfKernelValue(a.kernel, a.radius, (layout_[v] - a.position).norm());
    }
    basis(Eigen::Index(v), n) = 1;
    for (int c = 0; c < 3; ++c) basis(Eigen::Index(v), n + 1 + c) = layout_[v][c];
  }
  return basis * solution;
}

Eigen::MatrixXd DotsToTopology::fullOperator() const {
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(3 * weights_.rows(), 3 * weights_.cols());
  for (Eigen::Index v = 0; v < weights_.rows(); ++v)
    for (Eigen::Index d = 0; d < weights_.cols(); ++d)
      for (int c = 0; c < 3; ++c) full(3 * v + c, 3 * d + c) = weights_(v, d);
  return full;
}

Shape DotsToTopology::interpolate(const Shape& neutral, const std::vector<Eigen::Vector3f>& dots) const {
  if (neutral.size() != layout_.size() || int(dots.size()) != dotCount())
    throw std::invalid_argument("DotsToTopology::interpolate: " + std::to_string(neutral.size()) + " vertices and " +
                                std::to_string(dots.size()) + " dots, expected " + std::to_string(layout_.size()) +
                                " and " + std::to_string(dotCount()));
  Eigen::MatrixX3d displacement(dotCount(), 3);
  for (int d = 0; d < dotCount(); ++d)
    displacement.row(d) = (dots[size_t(d)] - neutral[size_t(dotVertices_[size_t(d)])]).cast<double>().transpose();
  const Eigen::MatrixX3d skin = weights_ * displacement;
  Shape positions = neutral;
  for (size_t v = 0; v < positions.size(); ++v) positions[v] += skin.row(Eigen::Index(v)).transpose().cast<float>();
  return positions;
}

RbfNetwork DotsToTopology::network(bool upper, const std::vector<Eigen::Vector3f>& dotDisplacements) const {
  if (int(dotDisplacements.size()) != dotCount())
    throw std::invalid_argument("DotsToTopology: " + std::to_string(dotDisplacements.size()) +
                                " dot displacements, expected " + std::to_string(dotCount()));
  std::vector<RbfAnchor> anchors;
  for (const Anchor& a : anchorsOf(upper)) {
    RbfAnchor anchor = a.kernel;
    if (a.dot >= 0) anchor.displacement = dotDisplacements[size_t(a.dot)];
    anchors.push_back(anchor);
  }
  return RbfNetwork(std::move(anchors));
}

RbfNetwork DotsToTopology::upperNetwork(const std::vector<Eigen::Vector3f>& dotDisplacements) const {
  return network(true, dotDisplacements);
}
RbfNetwork DotsToTopology::lowerNetwork(const std::vector<Eigen::Vector3f>& dotDisplacements) const {
  return network(false, dotDisplacements);
}

}  // namespace orator::rig
