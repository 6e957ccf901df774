#include "remesh/rough_alignment.h"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

namespace orator::rig {

Eigen::Vector3f RoughAlignment::stretched(const Eigen::Vector3f& p) const {
  return {p.x(), stretch.apply(p.y()), p.z()};
}

Eigen::Vector3f RoughAlignment::apply(const Eigen::Vector3f& p) const {
  return rotation * scale.cwiseProduct(stretched(p)) + translation;
}

Eigen::Vector3f RoughAlignment::toTemplateFrame(const Eigen::Vector3f& q) const {
  return (rotation.transpose() * (q - translation)).cwiseQuotient(scale);
}

RoughAlignment fitGlobalTransform(const std::vector<PointMatch>& matches, const RoughAlignment& start) {
  if (matches.size() < 3) throw std::invalid_argument("the rough alignment needs at least three feature points");
  RoughAlignment a = start;
  std::vector<Eigen::Vector3d> p(matches.size()), q(matches.size());
  std::vector<double> w(matches.size());
  double weightSum = 0;
  for (size_t i = 0; i < matches.size(); ++i) {
    p[i] = a.stretched(matches[i].templatePoint).cast<double>();
    q[i] = matches[i].scanPoint.cast<double>();
    w[i] = std::max(0.f, matches[i].weight);
    weightSum += w[i];
  }
  if (!(weightSum > 0)) throw std::invalid_argument("the rough alignment's feature weights are all zero");

  Eigen::Matrix3d rotation = a.rotation.cast<double>();
  Eigen::Vector3d scale = a.scale.cast<double>(), translation = a.translation.cast<double>();
  constexpr int kIterations = 30;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    // Scale per axis in the rotated frame, from s_c p_c + t'_c = (Rᵀ q)_c; Kabsch below sets t.
    for (int c = 0; c < 3; ++c) {
      double sw = 0, sp = 0, sq = 0, spp = 0, spq = 0;
      for (size_t i = 0; i < p.size(); ++i) {
        const double qc = rotation.col(c).dot(q[i]);
        sw += w[i], sp += w[i] * p[i][c], sq += w[i] * qc, spp += w[i] * p[i][c] * p[i][c], spq += w[i] * p[i][c] * qc;
      }
      const double variance = spp - sp * sp / sw;
      // A degenerate axis (all points at one coordinate) keeps its scale.
      if (variance > 1e-9 * sw) scale[c] = std::clamp((spq - sp * sq / sw) / variance, 0.5, 2.0);
    }
    // Rotation by weighted Kabsch between the scaled points and the scan points.
    Eigen::Vector3d meanP = Eigen::Vector3d::Zero(), meanQ = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < p.size(); ++i) {
      meanP += w[i] * scale.cwiseProduct(p[i]);
      meanQ += w[i] * q[i];
    }
    meanP /= weightSum;
    meanQ /= weightSum;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (size_t i = 0; i < p.size(); ++i)
      covariance += w[i] * (q[i] - meanQ) * (scale.cwiseProduct(p[i]) - meanP).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
    rotation = svd.matrixU() * d * svd.matrixV().transpose();
    translation = meanQ - rotation * meanP;
  }
  a.rotation = rotation.cast<float>();
  a.scale = scale.cast<float>();
  a.translation = translation.cast<float>();
  return a;
}

RoughAlignment fitRoughAlignment(const std::vector<PointMatch>& matches, const FaceBands& templateBands,
                                 const BandFeatures& scanBands) {
  RoughAlignment a;
  constexpr int kRounds = 6;
  for (int round = 0; round < kRounds; ++round) {
    a = fitGlobalTransform(matches, a);
    FaceBands found;
    found.brows = a.toTemplateFrame(scanBands.brows).y();
    found.eyes = a.toTemplateFrame(scanBands.eyes).y();
    found.noseBase = a.toTemplateFrame(scanBands.noseBase).y();
    found.chin = a.toTemplateFrame(scanBands.chin).y();
    found.crown = scanBands.crown ? a.toTemplateFrame(*scanBands.crown).y()
                                  : found.brows + (templateBands.crown - templateBands.brows);
    if (!found.ordered())
      throw std::invalid_argument(
          "the features found are not in order from the crown to the chin (crown, brows, "
          "eyes, nose base, chin): the scan may not show a face upright");
    a.stretch = VerticalStretch(templateBands, found);
  }
  return a;
}

}  // namespace orator::rig
