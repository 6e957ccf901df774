// Steps 1–3 of the ICA chain of §V-B: centre the deformation samples, keep the leading k
// principal components, and sphere them (scale each PC to unit variance).
//
// A sample is a deformation p_ij = Shape_ij − Shape_neutral_j of frame i of person j, the x y z
// of each vertex stacked (3V coordinates, cm); the caller subtracts each person's own neutral.
//   step 1  p̄ = mean of all samples, p̃ = p − p̄;
//   step 2  Σ = (1 / (N − 1)) Σ p̃ p̃ᵀ = U Λ Uᵀ, keeping the k largest eigenvalues Λ (cm²) and
//           their orthonormal eigenvectors U (3V × k);
//   step 3  z = Λ^(−1/2) Uᵀ p̃, which has identity covariance over the samples; its inverse
//           within the kept subspace is p = p̄ + U Λ^(1/2) z.
//
// Two ways in, with the same result:
//   fromDeformations  the samples themselves (3V × N). Exact, through the smaller of the N × N
//                     Gram matrix and the 3V × 3V covariance: memory min(3V, N)² doubles, time
//                     O(min² · max). Fine for toy meshes; for the 7,620-coordinate face with
//                     thousands of frames, use the basis path.
//   fromBasis         every sample is B d for one fixed linear basis B (3V × m) and weights d
//                     (m × N): the dots → mesh RBF of §V-A is linear, so B maps the m = 3 × 116
//                     dot displacements to the mesh. Then p̄ = B d̄ and Σ = B Σ_d Bᵀ, and with
//                     M = BᵀB the eigenproblem is the m × m one of M^(1/2) Σ_d M^(1/2) = Q Λ Qᵀ,
//                     U = B M^(−1/2) Q (orthonormal because Qᵀ M^(−1/2) BᵀB M^(−1/2) Q = I). No
//                     3V × 3V or N × N matrix is formed. A rank-deficient B uses the
//                     pseudo-inverse root.
// Sign convention: the largest-magnitude entry of each column of U is positive, in mesh
// coordinates, so both paths give the same U.
#pragma once

#include <Eigen/Core>

namespace orator::rig {

class DeformationPca {
 public:
  // At least two samples, and at least `componentCount` directions of non-zero variance.
  static DeformationPca fromDeformations(const Eigen::MatrixXd& deformations, int componentCount);
  static DeformationPca fromBasis(const Eigen::MatrixXd& basis, const Eigen::MatrixXd& weights, int componentCount);

  int componentCount() const { return int(variance_.size()); }
  Eigen::Index dimension() const { return mean_.size(); }
  const Eigen::VectorXd& mean() const { return mean_; }              // p̄
  const Eigen::MatrixXd& components() const { return components_; }  // U, orthonormal columns
  const Eigen::VectorXd& variance() const { return variance_; }      // Λ, descending, cm²
  double totalVariance() const { return totalVariance_; }            // trace Σ, over all directions
  // Σ Λ / trace Σ: the paper reports 98.5 % for k = 16.
  double varianceCovered() const { return variance_.sum() / totalVariance_; }

  // Uᵀ (p − p̄), cm: the orthogonal projection onto the kept PCs.
  Eigen::VectorXd coordinates(const Eigen::VectorXd& deformation) const;
  // Step 3, z = Λ^(−1/2) Uᵀ (p − p̄), of one sample or of every column.
  Eigen::VectorXd sphere(const Eigen::VectorXd& deformation) const;
  Eigen::MatrixXd sphereAll(const Eigen::MatrixXd& deformations) const;
  // p̄ + U Λ^(1/2) z.
  Eigen::VectorXd unsphere(const Eigen::VectorXd& sphered) const;

  // The basis path also projects basis weights d directly, without forming B d:
  // Uᵀ (B d − p̄) = Uᵀ B (d − d̄). Throws when built fromDeformations.
  bool hasBasis() const { return weightProjection_.size() > 0; }
  Eigen::Index basisSize() const { return weightMean_.size(); }
  Eigen::VectorXd coordinatesOfWeights(const Eigen::VectorXd& weights) const;
  Eigen::MatrixXd sphereAllWeights(const Eigen::MatrixXd& weights) const;

 private:
  DeformationPca() = default;
  void applySignConvention();
  void checkDimension(Eigen::Index rows) const;
  void checkBasisSize(Eigen::Index rows) const;

  Eigen::VectorXd mean_;
  Eigen::MatrixXd components_;
  Eigen::VectorXd variance_;
  double totalVariance_ = 0;
  Eigen::VectorXd weightMean_;        // d̄ (basis path only)
  Eigen::MatrixXd weightProjection_;  // Uᵀ B, k × m (basis path only)
};

}  // namespace orator::rig
