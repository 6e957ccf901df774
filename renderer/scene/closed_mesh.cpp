#include "scene/closed_mesh.h"

#include <cstddef>
#include <unordered_map>

namespace orator::render {

bool isClosedMesh(const std::vector<std::uint32_t>& indices) {
  if (indices.empty()) return false;
  // Each directed edge once; its reverse must be there as well.
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(indices.size());
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = indices[t + std::size_t(k)], b = indices[t + std::size_t((k + 1) % 3)];
      if (++directed[key(a, b)] > 1) return false;  // two triangles the same way along an edge
    }
  for (const auto& [edge, count] : directed)
    if (!directed.count(key(std::uint32_t(edge & 0xffffffffU), std::uint32_t(edge >> 32)))) return false;
  return true;
}

}  // namespace orator::render
