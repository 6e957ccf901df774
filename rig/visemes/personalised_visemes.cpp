#include "visemes/personalised_visemes.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace orator::rig {

Eigen::VectorXd visemeWeights(const Eigen::VectorXd& faceWeights) {
  if (faceWeights.size() == 0) throw std::invalid_argument("visemeWeights: no weights");
  return faceWeights.array() + (1 - faceWeights.sum()) / double(faceWeights.size());
}

VisemeTable personalisedVisemes(const std::vector<PersonVisemes>& references, const Eigen::VectorXd& faceWeights) {
  if (references.empty()) throw std::invalid_argument("personalisedVisemes: no reference persons");
  if (faceWeights.size() != Eigen::Index(references.size()))
    throw std::invalid_argument("personalisedVisemes: " + std::to_string(faceWeights.size()) + " weights for " +
                                std::to_string(references.size()) + " reference persons");
  if (!faceWeights.allFinite()) throw std::invalid_argument("personalisedVisemes: the weights are not all finite");
  const Eigen::Index k = references.front().visemes.front().mean.size();
  for (const PersonVisemes& reference : references)
    for (const VisemePoint& point : reference.visemes)
      if (point.mean.size() != k || point.covariance.rows() != k || point.covariance.cols() != k)
        throw std::invalid_argument("personalisedVisemes: reference " + reference.name +
                                    " has visemes of another dimension than " + std::to_string(k));

  const Eigen::VectorXd a = visemeWeights(faceWeights);
  VisemeTable table;
  for (size_t v = 0; v < table.size(); ++v) {
    VisemePoint& point = table[v];
    point.mean = Eigen::VectorXd::Zero(k);
    point.covariance = Eigen::MatrixXd::Zero(k, k);
    double spreadWeight = 0;
    for (size_t i = 0; i < references.size(); ++i) {
      const double ai = a(Eigen::Index(i));
      point.mean += ai * references[i].visemes[v].mean;
      if (references[i].instances[v] < 2) continue;
      point.covariance += std::abs(ai) * references[i].visemes[v].covariance;
      spreadWeight += std::abs(ai);
    }
    if (spreadWeight > 0) point.covariance /= spreadWeight;
  }
  return table;
}

}  // namespace orator::rig
