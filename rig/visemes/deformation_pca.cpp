#include "visemes/deformation_pca.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

namespace orator::rig {
namespace {

// Relative to the largest eigenvalue; below it a direction is rounding noise.
constexpr double kRankTolerance = 1e-10;

void checkSamples(Eigen::Index dimension, Eigen::Index samples, int componentCount) {
  if (samples < 2) throw std::invalid_argument("DeformationPca: needs at least two samples (columns)");
  if (componentCount < 1) throw std::invalid_argument("DeformationPca: componentCount must be at least 1");
  if (componentCount > dimension || componentCount > samples - 1)
    throw std::invalid_argument("DeformationPca: " + std::to_string(componentCount) + " components requested, but " +
                                std::to_string(samples) + " samples in " + std::to_string(dimension) +
                                " dimensions span at most " + std::to_string(std::min(dimension, samples - 1)));
}

// The k largest eigenvalues of an ascending spectrum must be clearly non-zero.
void checkRank(const Eigen::VectorXd& ascending, int componentCount) {
  const Eigen::Index n = ascending.size();
  const double largest = ascending(n - 1), kth = ascending(n - componentCount);
  if (!(largest > 0) || !(kth > kRankTolerance * largest)) {
    int rank = 0;
    while (rank < n && ascending(n - 1 - rank) > kRankTolerance * largest) ++rank;
    throw std::invalid_argument("DeformationPca: " + std::to_string(componentCount) +
                                " components requested, but the samples vary along only " + std::to_string(rank) +
                                " directions");
  }
}

// The leading k eigenpairs, descending.
void leading(const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eigen, int k, Eigen::VectorXd& values,
             Eigen::MatrixXd& vectors) {
  values = eigen.eigenvalues().tail(k).reverse();
  vectors = eigen.eigenvectors().rightCols(k).rowwise().reverse();
}

}  // namespace

DeformationPca DeformationPca::fromDeformations(const Eigen::MatrixXd& deformations, int componentCount) {
  const Eigen::Index dimension = deformations.rows(), n = deformations.cols();
  checkSamples(dimension, n, componentCount);
  if (!deformations.allFinite())
    throw std::invalid_argument("DeformationPca: the deformations have non-finite entries");
  DeformationPca pca;
  pca.mean_ = deformations.rowwise().mean();  // step 1
  const Eigen::MatrixXd centred = deformations.colwise() - pca.mean_;
  const double scale = 1.0 / double(n - 1);
  if (n <= dimension) {  // step 2 through the Gram matrix: if G v = λ v, G = p̃ᵀp̃, then p̃ v / √λ is in U
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(centred.transpose() * centred);
    checkRank(eigen.eigenvalues(), componentCount);
    Eigen::VectorXd lambda;
    Eigen::MatrixXd v;
    leading(eigen, componentCount, lambda, v);
    pca.components_ = centred * v * lambda.cwiseSqrt().cwiseInverse().asDiagonal();
    pca.variance_ = lambda * scale;
    pca.totalVariance_ = eigen.eigenvalues().sum() * scale;
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(centred * centred.transpose() * scale);
    checkRank(eigen.eigenvalues(), componentCount);
    leading(eigen, componentCount, pca.variance_, pca.components_);
    pca.totalVariance_ = eigen.eigenvalues().sum();
  }
  pca.applySignConvention();
  return pca;
}

DeformationPca DeformationPca::fromBasis(const Eigen::MatrixXd& basis, const Eigen::MatrixXd& weights,
                                         int componentCount) {
  if (basis.cols() != weights.rows())
    throw std::invalid_argument("DeformationPca: the basis has " + std::to_string(basis.cols()) +
                                " columns but the weights have " + std::to_string(weights.rows()) + " rows");
  const Eigen::Index n = weights.cols();
  checkSamples(std::min(basis.rows(), basis.cols()), n, componentCount);
  if (!basis.allFinite() || !weights.allFinite())
    throw std::invalid_argument("DeformationPca: the basis or the weights have non-finite entries");
  DeformationPca pca;
  pca.weightMean_ = weights.rowwise().mean();  // step 1, in weight space: p̄ = B d̄
  pca.mean_ = basis * pca.weightMean_;
  const Eigen::MatrixXd centred = weights.colwise() - pca.weightMean_;
  const Eigen::MatrixXd weightCovariance = centred * centred.transpose() / double(n - 1);

  // M^(1/2) and its pseudo-inverse, from M = BᵀB = V μ Vᵀ.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> metric(basis.transpose() * basis);
  const Eigen::VectorXd& mu = metric.eigenvalues();
  Eigen::VectorXd root(mu.size()), inverseRoot(mu.size());
  for (Eigen::Index i = 0; i < mu.size(); ++i) {
    const bool kept = mu(i) > kRankTolerance * mu(mu.size() - 1) && mu(i) > 0;
    root(i) = kept ? std::sqrt(mu(i)) : 0;
    inverseRoot(i) = kept ? 1 / root(i) : 0;
  }
  const Eigen::MatrixXd& v = metric.eigenvectors();
  const Eigen::MatrixXd metricRoot = v * root.asDiagonal() * v.transpose();
  const Eigen::MatrixXd metricInverseRoot = v * inverseRoot.asDiagonal() * v.transpose();

  // Step 2: Σ = B Σ_d Bᵀ shares its non-zero spectrum with M^(1/2) Σ_d M^(1/2) = Q Λ Qᵀ.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(metricRoot * weightCovariance * metricRoot);
  checkRank(eigen.eigenvalues(), componentCount);
  Eigen::MatrixXd q;
  leading(eigen, componentCount, pca.variance_, q);
  pca.totalVariance_ = eigen.eigenvalues().sum();
  pca.components_ = basis * (metricInverseRoot * q);
  pca.weightProjection_ = q.transpose() * metricRoot;  // Uᵀ B = Qᵀ M^(−1/2) M = Qᵀ M^(1/2)
  pca.applySignConvention();
  return pca;
}

void DeformationPca::applySignConvention() {
  for (Eigen::Index c = 0; c < components_.cols(); ++c) {
    Eigen::Index largest;
    components_.col(c).cwiseAbs().maxCoeff(&largest);
    if (components_(largest, c) >= 0) continue;
    components_.col(c) *= -1;
    if (hasBasis()) weightProjection_.row(c) *= -1;
  }
}

void DeformationPca::checkDimension(Eigen::Index rows) const {
  if (rows != dimension())
    throw std::invalid_argument("DeformationPca: a deformation has " + std::to_string(rows) + " coordinates, not " +
                                std::to_string(dimension()));
}

void DeformationPca::checkBasisSize(Eigen::Index rows) const {
  if (!hasBasis()) throw std::logic_error("DeformationPca: built from deformations, so it has no basis weights");
  if (rows != basisSize())
    throw std::invalid_argument("DeformationPca: the weights have " + std::to_string(rows) + " entries, not " +
                                std::to_string(basisSize()));
}

Eigen::VectorXd DeformationPca::coordinates(const Eigen::VectorXd& deformation) const {
  checkDimension(deformation.size());
  return components_.transpose() * (deformation - mean_);
}

Eigen::VectorXd DeformationPca::sphere(const Eigen::VectorXd& deformation) const {
  return coordinates(deformation).cwiseQuotient(variance_.cwiseSqrt());
}

Eigen::MatrixXd DeformationPca::sphereAll(const Eigen::MatrixXd& deformations) const {
  checkDimension(deformations.rows());
  // Uᵀ p − Uᵀ p̄ rather than Uᵀ (p − p̄): no centred copy of a large sample matrix.
  Eigen::MatrixXd z = components_.transpose() * deformations;
  z.colwise() -= components_.transpose() * mean_;
  return variance_.cwiseSqrt().cwiseInverse().asDiagonal() * z;
}

Eigen::VectorXd DeformationPca::unsphere(const Eigen::VectorXd& sphered) const {
  if (sphered.size() != componentCount())
    throw std::invalid_argument("DeformationPca: sphered coordinates have " + std::to_string(sphered.size()) +
                                " entries, not " + std::to_string(componentCount()));
  return mean_ + components_ * sphered.cwiseProduct(variance_.cwiseSqrt());
}

Eigen::VectorXd DeformationPca::coordinatesOfWeights(const Eigen::VectorXd& weights) const {
  checkBasisSize(weights.size());
  return weightProjection_ * (weights - weightMean_);
}

Eigen::MatrixXd DeformationPca::sphereAllWeights(const Eigen::MatrixXd& weights) const {
  checkBasisSize(weights.rows());
  Eigen::MatrixXd z = weightProjection_ * weights;
  z.colwise() -= weightProjection_ * weightMean_;
  return variance_.cwiseSqrt().cwiseInverse().asDiagonal() * z;
}

}  // namespace orator::rig
