#include "face/jaw_weights.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <utility>

namespace orator::rig {
namespace {

enum class Constraint { free, still, withJaw };

// Where the skin stops following the jaw, from this face's feature points. Seen from the
// side, (z, y), each side of the face with its own points:
// - the body of the mandible lies in front of the jaw angle 2.13 / 2.14 and below the line
//   from the mouth corner 8.3 / 8.4 to it: rigid;
// - the skin below the mandible's lower border (chin 2.1 to the jaw angle) stretches down
//   to the throat, half a chin height (stomion 2.3 to 2.1) lower: still beyond;
// - the nape, half a chin height behind the jaw angle, and the skull above the ear hinge
//   are still; below the ear hinge and in front of the nape lies the ramus, free;
// - the cheeks follow in part below the cheekbones 5.3 / 5.4 and are still above them.
class JawLandmarks {
 public:
  JawLandmarks(const HeadTemplate& head, const Shape& skin, const JawHinges& hinges) : earHingeY_(hinges.ear.y()) {
    auto at = [&](const char* name) {
      const Eigen::Vector3f& p = skin[size_t(head.featurePoints.at(name))];
      return Eigen::Vector2f(p.z(), p.y());
    };
    left_ = {at("8.3"), at("2.13"), at("5.3").y()};
    right_ = {at("8.4"), at("2.14"), at("5.4").y()};
    chin_ = at("2.1");
    margin_ = 0.5f * (at("2.3") - chin_).norm();
  }

  Constraint of(SkinRegion region, const Eigen::Vector3f& p) const {
    const Side& side = p.x() >= 0 ? left_ : right_;
    const bool onNape = p.z() < side.angle.x() - margin_;
    switch (region) {
      case SkinRegion::chin:
      case SkinRegion::lips_lower:
        return Constraint::withJaw;
      case SkinRegion::forehead:
      case SkinRegion::brows:
      case SkinRegion::eye_socket:
      case SkinRegion::eyelid_upper:
      case SkinRegion::eyelid_lower:
      case SkinRegion::nose:
      case SkinRegion::nostril_cavity:
      case SkinRegion::lips_upper:
      case SkinRegion::ears:
        return Constraint::still;
      case SkinRegion::scalp:
        return p.y() < earHingeY_ && !onNape ? Constraint::free : Constraint::still;
      case SkinRegion::jaw:
      case SkinRegion::neck:
        if (onNape || p.y() < lineY(chin_, side.angle, p.z()) - margin_) return Constraint::still;
        if (region == SkinRegion::jaw && p.z() > side.angle.x() && p.y() < lineY(side.corner, side.angle, p.z()))
          return Constraint::withJaw;
        return Constraint::free;
      case SkinRegion::cheeks:
        return p.y() > side.cheekboneY ? Constraint::still : Constraint::free;
      case SkinRegion::mouth_cavity:  // its vertices off the seam belong to the lips' faces
        return Constraint::free;
    }
    return Constraint::free;
  }

 private:
  struct Side {
    Eigen::Vector2f corner, angle;  // (z, y)
    float cheekboneY;
  };
  static float lineY(const Eigen::Vector2f& a, const Eigen::Vector2f& b, float z) {
    return b.y() + (z - b.x()) * (a.y() - b.y()) / (a.x() - b.x());
  }

  float earHingeY_;
  Side left_, right_;
  Eigen::Vector2f chin_;
  float margin_;
};

// Edge weights 1 / length², so that on a rectangular patch of the grid the system is the
// usual finite-difference Laplacian whatever the spacing of rows and columns.
std::vector<Eigen::Triplet<double>> edgeWeights(const QuadMesh& mesh, const Shape& skin) {
  std::vector<std::pair<int, int>> edges;
  for (const auto& face : mesh.faces)
    for (int k = 0; k < 4; ++k) edges.emplace_back(std::minmax(face[k], face[(k + 1) % 4]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<Eigen::Triplet<double>> weights;
  for (const auto& [i, j] : edges) {
    const double length2 = std::max(1e-8, double((skin[size_t(i)] - skin[size_t(j)]).squaredNorm()));
    weights.emplace_back(i, j, 1 / length2);
  }
  return weights;
}

}  // namespace

std::vector<float> jawSkinWeights(const HeadTemplate& head, const Shape& skin, const JawHinges& hinges,
                                  const std::vector<int>& rigid) {
  const size_t n = skin.size();
  const JawLandmarks landmarks(head, skin, hinges);
  // The still parts are marked first; the jaw's own parts then win where they touch them.
  std::vector<Constraint> constraint(n, Constraint::free);
  for (Constraint wanted : {Constraint::still, Constraint::withJaw})
    for (size_t f = 0; f < head.skin.faces.size(); ++f)
      for (int v : head.skin.faces[f])
        if (landmarks.of(head.faceRegions[f], skin[size_t(v)]) == wanted) constraint[size_t(v)] = wanted;
  for (int v : head.neckBoundary) constraint[size_t(v)] = Constraint::still;
  // The seam's corners are shared by both chains and stay free: they follow the jaw in part.
  const std::vector<int>& upper = head.lipSeam.upper;
  const std::vector<int>& lower = head.lipSeam.lower;
  for (size_t k = 1; k + 1 < upper.size(); ++k) constraint[size_t(upper[k])] = Constraint::still;
  for (size_t k = 1; k + 1 < lower.size(); ++k) constraint[size_t(lower[k])] = Constraint::withJaw;
  for (int v : rigid) constraint[size_t(v)] = Constraint::withJaw;

  // Solve L_ff w_f = −L_fc w_c for the free vertices.
  std::vector<int> unknown(n, -1);
  int freeCount = 0;
  for (size_t v = 0; v < n; ++v)
    if (constraint[v] == Constraint::free) unknown[v] = freeCount++;
  std::vector<float> weights(n, 0.f);
  for (size_t v = 0; v < n; ++v)
    if (constraint[v] == Constraint::withJaw) weights[v] = 1.f;
  if (freeCount == 0) return weights;

  std::vector<Eigen::Triplet<double>> system;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(freeCount);
  // A tiny pull towards 0 keeps the system definite should a free patch touch no constrained
  // vertex; such a patch then stays still.
  for (int i = 0; i < freeCount; ++i) system.emplace_back(i, i, 1e-9);
  for (const Eigen::Triplet<double>& e : edgeWeights(head.skin, skin)) {
    const int a = e.row(), b = e.col();
    for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
      const int i = unknown[size_t(from)];
      if (i < 0) continue;
      system.emplace_back(i, i, e.value());
      const int j = unknown[size_t(to)];
      if (j >= 0)
        system.emplace_back(i, j, -e.value());
      else
        rhs(i) += e.value() * weights[size_t(to)];
    }
  }
  Eigen::SparseMatrix<double> laplacian(freeCount, freeCount);
  laplacian.setFromTriplets(system.begin(), system.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  const Eigen::VectorXd solution = solver.solve(rhs);
  for (size_t v = 0; v < n; ++v)
    if (unknown[v] >= 0) weights[v] = float(std::clamp(solution(unknown[v]), 0.0, 1.0));
  return weights;
}

}  // namespace orator::rig
