#pragma once
// Whether a triangle mesh encloses a volume: every edge is shared by exactly two triangles that
// run along it in opposite directions (a closed, consistently oriented 2-manifold). A subsurface
// random walk needs one: inside an open sheet (the mouth's lining, a single-sided shell) it leaves
// through the back and the sheet renders dark.
#include <cstdint>
#include <vector>

namespace orator::render {

bool isClosedMesh(const std::vector<std::uint32_t>& indices);

}  // namespace orator::render
