#include "materials/chandrasekhar_h.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <functional>
#include <cmath>
#include <stdexcept>

namespace orator::render {
namespace {

// Gauss-Legendre nodes and weights on [0, 1] by Golub and Welsch (1969): the nodes are the
// eigenvalues of the Jacobi matrix of the Legendre polynomials, the weights twice the squared
// first components of its eigenvectors.
void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) {
    const double b = k / std::sqrt(4.0 * k * k - 1);
    jacobi(k, k - 1) = jacobi(k - 1, k) = b;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(jacobi);
  nodes.resize(size_t(n));
  weights.resize(size_t(n));
  for (int k = 0; k < n; ++k) {
    nodes[size_t(k)] = 0.5 * (solver.eigenvalues()(k) + 1);
    weights[size_t(k)] = solver.eigenvectors()(0, k) * solver.eigenvectors()(0, k);  // 2 v² on [-1, 1], halved
  }
}

}  // namespace

ChandrasekharH::ChandrasekharH(double omega) : omega_(omega) {
  if (!(omega >= 0 && omega <= 1)) throw std::invalid_argument("single-scattering albedo must be in [0, 1]");
  gaussLegendre(kNodes, nodes_, weights_);
  h_.assign(size_t(kNodes), 1.0);
  // Each step averages the old and new values: near omega = 1 the plain iteration flips H's scale
  // back and forth (1 / (lambda H) on the left against lambda H on the right) and never settles.
  for (int iteration = 0; iteration < 10000; ++iteration) {
    std::vector<double> next(h_.size());
    double change = 0;
    for (size_t i = 0; i < h_.size(); ++i) {
      next[i] = 0.5 * (h_[i] + (*this)(nodes_[i]));
      change = std::max(change, std::abs(next[i] - h_[i]));
    }
    h_ = std::move(next);
    if (change < 1e-13) break;
  }
}

double ChandrasekharH::operator()(double mu) const {
  double integral = 0;
  for (size_t j = 0; j < h_.size(); ++j) integral += weights_[j] * nodes_[j] * h_[j] / (mu + nodes_[j]);
  return 1 / (std::sqrt(1 - omega_) + 0.5 * omega_ * integral);
}

double ChandrasekharH::moment0() const {
  double sum = 0;
  for (size_t j = 0; j < h_.size(); ++j) sum += weights_[j] * h_[j];
  return sum;
}

double ChandrasekharH::moment1() const {
  double sum = 0;
  for (size_t j = 0; j < h_.size(); ++j) sum += weights_[j] * nodes_[j] * h_[j];
  return sum;
}

double ChandrasekharH::planarAlbedo(double mu0) const { return 1 - std::sqrt(1 - omega_) * (*this)(mu0); }

double ChandrasekharH::sphericalAlbedo() const { return 1 - 2 * std::sqrt(1 - omega_) * moment1(); }

}  // namespace orator::render

namespace orator::render {
namespace {

// Spherical albedo at s = sqrt(1 - omega) = k / kSteps, k = 0..kSteps: from 1 at s = 0 down to
// 0 at s = 1, smooth and decreasing.
constexpr int kSteps = 256;

const std::vector<double>& sphericalAlbedoTable() {
  static const std::vector<double> table = [] {
    std::vector<double> values(kSteps + 1);
    for (int k = 0; k <= kSteps; ++k) {
      const double s = double(k) / kSteps;
      values[size_t(k)] = ChandrasekharH(1 - s * s).sphericalAlbedo();
    }
    return values;
  }();
  return table;
}

}  // namespace

double singleScatteringAlbedoFor(double albedo) {
  const std::vector<double>& table = sphericalAlbedoTable();
  albedo = std::clamp(albedo, 0.0, 1.0);
  // The first step whose end falls to or below the albedo (the table decreases), then linear
  // within it.
  const auto end = std::lower_bound(table.begin() + 1, table.end(), albedo, std::greater<double>());
  if (end == table.end()) return 0;
  const int k = int(end - table.begin()) - 1;
  const double a = table[size_t(k)], b = table[size_t(k + 1)];
  const double s = (k + (a - albedo) / (a - b)) / kSteps;
  return 1 - s * s;
}

}  // namespace orator::render
