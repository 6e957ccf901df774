#include "visemes/rig_model.h"

#include "visemes/personalised_visemes.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace orator::rig {
namespace {

void require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument("StoredVisemeSpace: " + what);
}

}  // namespace

StoredVisemeSpace::StoredVisemeSpace(Eigen::VectorXd mean, Eigen::MatrixXd components, Eigen::VectorXd variance,
                                     double totalVariance, Eigen::MatrixXd rotation,
                                     std::vector<IndependentComponentReport> icStatistics)
    : mean_(std::move(mean)),
      components_(std::move(components)),
      variance_(std::move(variance)),
      totalVariance_(totalVariance),
      rotation_(std::move(rotation)),
      icStatistics_(std::move(icStatistics)) {
  const Eigen::Index k = variance_.size();
  require(k > 0 && mean_.size() > 0 && mean_.size() % 3 == 0,
          "needs a mean of 3V coordinates and at least one component");
  require(components_.rows() == mean_.size() && components_.cols() == k, "U must be 3V x k");
  require(rotation_.rows() == k && rotation_.cols() == k, "W must be k x k");
  require(Eigen::Index(icStatistics_.size()) == k, "needs one IC report per component");
  require(mean_.allFinite() && components_.allFinite() && variance_.allFinite() && rotation_.allFinite(),
          "non-finite entries");
  for (Eigen::Index i = 0; i < k; ++i)
    require(variance_(i) > 0 && (i == 0 || variance_(i) <= variance_(i - 1)),
            "the variances must be positive and descending");
  require(totalVariance_ >= variance_.sum() * (1 - 1e-12), "the total variance is less than the components'");
  modes_ = components_ * variance_.cwiseSqrt().asDiagonal() * rotation_.transpose();
}

StoredVisemeSpace StoredVisemeSpace::of(const VisemeSpace& space) {
  return StoredVisemeSpace(space.mean(), space.pca().components(), space.pcaVariance(), space.totalVariance(),
                           space.rotation(), space.icStatistics());
}

Eigen::VectorXd StoredVisemeSpace::deformation(const Eigen::VectorXd& s) const {
  if (s.size() != componentCount())
    throw std::invalid_argument("StoredVisemeSpace: IC coordinates have " + std::to_string(s.size()) +
                                " entries, not " + std::to_string(componentCount()));
  return mean_ + modes_ * s;
}

Eigen::VectorXd StoredVisemeSpace::principalDeformation(int pc, double deviations) const {
  if (pc < 0 || pc >= componentCount())
    throw std::invalid_argument("StoredVisemeSpace: no principal component " + std::to_string(pc + 1));
  return mean_ + deviations * std::sqrt(variance_(pc)) * components_.col(pc);
}

Eigen::VectorXd StoredVisemeSpace::pcaCoordinates(const Eigen::VectorXd& deformation) const {
  if (deformation.size() != mean_.size())
    throw std::invalid_argument("StoredVisemeSpace: a deformation has " + std::to_string(deformation.size()) +
                                " coordinates, not " + std::to_string(mean_.size()));
  return components_.transpose() * (deformation - mean_);
}

Eigen::VectorXd StoredVisemeSpace::coordinates(const Eigen::VectorXd& deformation) const {
  return rotation_ * pcaCoordinates(deformation).cwiseQuotient(variance_.cwiseSqrt());
}

Shape deformedShape(const Shape& neutral, const Eigen::VectorXd& deformation) {
  if (deformation.size() != 3 * Eigen::Index(neutral.size()))
    throw std::invalid_argument("deformedShape: " + std::to_string(deformation.size()) + " coordinates for " +
                                std::to_string(neutral.size()) + " vertices");
  Shape shape(neutral.size());
  for (size_t v = 0; v < neutral.size(); ++v)
    shape[v] = neutral[v] + deformation.segment<3>(3 * Eigen::Index(v)).cast<float>();
  return shape;
}

VisemeTable RigModel::visemesFor(const Eigen::VectorXd& faceWeights) const {
  return personalisedVisemes(referenceVisemes, faceWeights);
}

}  // namespace orator::rig
