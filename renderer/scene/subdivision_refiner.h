#pragma once
// Catmull-Clark refinement of a SubdivisionSurface with OpenSubdiv. The topology, the refiner
// and the stencil table are built once per topology; each frame then costs one stencil
// application (control points → finest level) and one limit projection (finest level → limit
// positions and tangents, hence exact limit normals).
#include <memory>
#include <vector>

#include "description/scene_description.h"

#include <opensubdiv/version.h>

namespace OpenSubdiv {
namespace OPENSUBDIV_VERSION {
namespace Far {
class TopologyRefiner;
template <typename REAL>
class StencilTableReal;
}  // namespace Far
}  // namespace OPENSUBDIV_VERSION
}  // namespace OpenSubdiv

namespace orator::render {

class SubdivisionRefiner {
 public:
  // Throws std::invalid_argument naming the surface if its topology is unusable.
  explicit SubdivisionRefiner(const SubdivisionSurface& surface);
  ~SubdivisionRefiner();
  SubdivisionRefiner(const SubdivisionRefiner&) = delete;
  SubdivisionRefiner& operator=(const SubdivisionRefiner&) = delete;

  size_t controlVertexCount() const { return control_count_; }
  size_t refinedVertexCount() const { return refined_count_; }
  // Two triangles per refined quad (a fan for other polygons at level 0).
  const std::vector<std::uint32_t>& triangleIndices() const { return triangles_; }

  // The surface's texture coordinates at the finest level (face-varying, so seams stay seams),
  // at their limit, and for each corner of triangleIndices() the index of its uv; both empty
  // when the surface has none. They depend on the topology alone: computed once.
  const std::vector<Vec2>& refinedUvs() const { return uvs_; }
  const std::vector<std::uint32_t>& triangleUvIndices() const { return triangle_uvs_; }

  // Limit positions and unit normals of the refined vertices for these control positions.
  void evaluate(const std::vector<Vec3>& control, std::vector<Vec3>& positions, std::vector<Vec3>& normals) const;

 private:
  void refineUvs(const SubdivisionSurface& surface);

  std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner_;
  std::unique_ptr<const OpenSubdiv::Far::StencilTableReal<float>> stencils_;
  size_t control_count_ = 0, refined_count_ = 0;
  std::vector<std::uint32_t> triangles_;
  std::vector<Vec2> uvs_;
  std::vector<std::uint32_t> triangle_uvs_;
};

}  // namespace orator::render
