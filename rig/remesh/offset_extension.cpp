#include "remesh/offset_extension.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace orator::rig {

CoincidentGroups coincidentGroups(const std::vector<Eigen::Vector3f>& positions) {
  std::map<std::tuple<float, float, float>, int> groupAt;
  CoincidentGroups g;
  g.group.resize(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    const auto key = std::make_tuple(positions[v].x(), positions[v].y(), positions[v].z());
    g.group[v] = groupAt.emplace(key, int(groupAt.size())).first->second;
  }
  g.groupCount = int(groupAt.size());
  return g;
}

std::vector<Eigen::Vector3f> extendOffsetsHarmonically(const QuadMesh& topology, const CoincidentGroups& groups,
                                                       const std::vector<Eigen::Vector3f>& offsets,
                                                       const std::vector<char>& fixed) {
  const int nodeCount = groups.groupCount;
  const std::vector<int>& node = groups.group;
  std::vector<Eigen::Vector3d> nodeOffset(size_t(nodeCount), Eigen::Vector3d::Zero());
  std::vector<int> fixedCount(size_t(nodeCount), 0);
  for (size_t v = 0; v < node.size(); ++v)
    if (fixed[v]) nodeOffset[size_t(node[v])] += offsets[v].cast<double>(), ++fixedCount[size_t(node[v])];
  for (int n = 0; n < nodeCount; ++n)
    if (fixedCount[size_t(n)] > 0) nodeOffset[size_t(n)] /= double(fixedCount[size_t(n)]);

  std::set<std::pair<int, int>> edges;
  for (const std::array<int, 4>& face : topology.faces)
    for (int k = 0; k < 4; ++k) {
      const int a = node[size_t(face[k])], b = node[size_t(face[(k + 1) % 4])];
      if (a != b) edges.insert({std::min(a, b), std::max(a, b)});
    }

  std::vector<int> unknown(size_t(nodeCount), -1);
  int unknownCount = 0;
  for (int n = 0; n < nodeCount; ++n)
    if (fixedCount[size_t(n)] == 0) unknown[size_t(n)] = unknownCount++;
  if (unknownCount > 0) {
    // Σ_neighbours (x_n − x_m) = 0 at every free node; a tiny diagonal term pins free regions
    // that touch no fixed node to zero instead of leaving the system singular.
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(unknownCount, 3);
    std::vector<double> degree(size_t(unknownCount), 1e-9);
    for (const auto& [a, b] : edges)
      for (const auto& [n, m] : {std::make_pair(a, b), std::make_pair(b, a)}) {
        const int i = unknown[size_t(n)];
        if (i < 0) continue;
        degree[size_t(i)] += 1;
        if (unknown[size_t(m)] >= 0)
          entries.emplace_back(i, unknown[size_t(m)], -1.0);
        else
          rhs.row(i) += nodeOffset[size_t(m)].transpose();
      }
    for (int i = 0; i < unknownCount; ++i) entries.emplace_back(i, i, degree[size_t(i)]);
    Eigen::SparseMatrix<double> laplacian(unknownCount, unknownCount);
    laplacian.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
    const Eigen::MatrixX3d solution = solver.solve(rhs);
    for (int n = 0; n < nodeCount; ++n)
      if (unknown[size_t(n)] >= 0) nodeOffset[size_t(n)] = solution.row(unknown[size_t(n)]).transpose();
  }

  std::vector<Eigen::Vector3f> result(offsets.size());
  for (size_t v = 0; v < node.size(); ++v) result[v] = nodeOffset[size_t(node[v])].cast<float>();
  return result;
}

}  // namespace orator::rig
