// How well the axes of Viseme Space line up with the articulation that made the frames (§V-B:
// "when it comes to a simple action like rounding the mouth, there was a single IC that
// corresponds to this effect. In the case of PCs, this rounding is never found in isolation").
// Pearson's r between every ground-truth articulation parameter and every component (IC or PC)
// over the same frames; a parameter's best component is the one of largest |r|. The sign of an
// IC or PC is a convention (fast_ica.h, deformation_pca.h), so only |r| is compared.
#pragma once

#include <Eigen/Core>

namespace orator::rig {

// r(i, j) between row i of `a` and row j of `b` (rows = variables, columns = the same samples).
// A constant row has r = 0 with everything. Throws std::invalid_argument for fewer than two
// samples or different sample counts.
Eigen::MatrixXd correlationMatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

struct BestComponent {
  int component = -1;  // 0-based
  double r = 0;        // signed
};

// The entry of largest |r| in one row of a correlation matrix.
BestComponent bestComponent(const Eigen::MatrixXd& correlations, Eigen::Index row);

}  // namespace orator::rig
