#include "visemes/component_correlation.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace orator::rig {
namespace {

// Rows centred and scaled to unit length; a constant row stays zero.
Eigen::MatrixXd standardisedRows(const Eigen::MatrixXd& x) {
  Eigen::MatrixXd centred = x.colwise() - x.rowwise().mean();
  for (Eigen::Index r = 0; r < centred.rows(); ++r) {
    const double norm = centred.row(r).norm();
    if (norm > 0) centred.row(r) /= norm;
  }
  return centred;
}

}  // namespace

Eigen::MatrixXd correlationMatrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.cols() != b.cols())
    throw std::invalid_argument("correlationMatrix: " + std::to_string(a.cols()) + " samples against " +
                                std::to_string(b.cols()));
  if (a.cols() < 2) throw std::invalid_argument("correlationMatrix: needs at least two samples");
  return standardisedRows(a) * standardisedRows(b).transpose();
}

BestComponent bestComponent(const Eigen::MatrixXd& correlations, Eigen::Index row) {
  BestComponent best;
  for (Eigen::Index c = 0; c < correlations.cols(); ++c)
    if (best.component < 0 || std::abs(correlations(row, c)) > std::abs(best.r)) best = {int(c), correlations(row, c)};
  return best;
}

}  // namespace orator::rig
