#include "scene/subdivision_refiner.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <stdexcept>

namespace orator::render {
namespace {

using namespace OpenSubdiv;

// A texture coordinate as OpenSubdiv's face-varying interpolation expects it.
struct OsdUv {
  float t[2];
  void Clear() { t[0] = t[1] = 0.0f; }
  void AddWithWeight(const OsdUv& src, float weight) {
    t[0] += weight * src.t[0];
    t[1] += weight * src.t[1];
  }
};

// The point type OpenSubdiv's stencil and limit templates expect.
struct OsdPoint {
  float p[3];
  void Clear() { p[0] = p[1] = p[2] = 0.0f; }
  void AddWithWeight(const OsdPoint& src, float weight) {
    p[0] += weight * src.p[0];
    p[1] += weight * src.p[1];
    p[2] += weight * src.p[2];
  }
};

}  // namespace

SubdivisionRefiner::SubdivisionRefiner(const SubdivisionSurface& surface)
    : control_count_(surface.control_positions.size()) {
  const std::string where = "subdivision surface '" + surface.name + "'";
  size_t corners = 0;
  for (int n : surface.face_vertex_counts) {
    if (n < 3) throw std::invalid_argument(where + ": a face has fewer than three vertices");
    corners += size_t(n);
  }
  if (corners != surface.face_vertex_indices.size())
    throw std::invalid_argument(where + ": face vertex counts and indices disagree");
  for (int i : surface.face_vertex_indices)
    if (i < 0 || size_t(i) >= control_count_) throw std::invalid_argument(where + ": a face index is out of range");
  if (surface.crease_edges.size() != surface.crease_sharpness.size() ||
      surface.corner_vertices.size() != surface.corner_sharpness.size())
    throw std::invalid_argument(where + ": creases or corners lack sharpness values");
  if (surface.level < 0 || surface.level > 6) throw std::invalid_argument(where + ": level must be 0 to 6");
  const bool has_uvs = !surface.uvs.empty();
  if (has_uvs) {
    if (surface.uv_indices.size() != corners)
      throw std::invalid_argument(where + ": there must be one uv index per face corner");
    for (int i : surface.uv_indices)
      if (i < 0 || size_t(i) >= surface.uvs.size()) throw std::invalid_argument(where + ": a uv index is out of range");
  }

  std::vector<Far::Index> crease_pairs;
  for (const auto& [a, b] : surface.crease_edges) {
    crease_pairs.push_back(a);
    crease_pairs.push_back(b);
  }
  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = int(control_count_);
  descriptor.numFaces = int(surface.face_vertex_counts.size());
  descriptor.numVertsPerFace = surface.face_vertex_counts.data();
  descriptor.vertIndicesPerFace = surface.face_vertex_indices.data();
  descriptor.numCreases = int(surface.crease_edges.size());
  descriptor.creaseVertexIndexPairs = crease_pairs.data();
  descriptor.creaseWeights = surface.crease_sharpness.data();
  descriptor.numCorners = int(surface.corner_vertices.size());
  descriptor.cornerVertexIndices = surface.corner_vertices.data();
  descriptor.cornerWeights = surface.corner_sharpness.data();
  Far::TopologyDescriptor::FVarChannel uv_channel;
  if (has_uvs) {
    uv_channel.numValues = int(surface.uvs.size());
    uv_channel.valueIndices = surface.uv_indices.data();
    descriptor.numFVarChannels = 1;
    descriptor.fvarChannels = &uv_channel;
  }

  Sdc::Options sdc;
  // Open boundaries (the lip seam, the eyelids, the neck) are interpolated: the limit curve
  // runs along the boundary edges instead of shrinking away from them. Valence-2 boundary
  // corners are smoothed (EDGE_AND_CORNER would pin them); the template has none.
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  // UVs stay put along seams and at their corners (OpenSubdiv's default for texture layouts,
  // as Blender and USD use it): a texture then meets itself across the seam.
  sdc.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  refiner_.reset(Factory::Create(descriptor, Factory::Options(Sdc::SCHEME_CATMARK, sdc)));
  if (!refiner_) throw std::invalid_argument(where + ": OpenSubdiv rejected the topology (non-manifold?)");
  Far::TopologyRefiner::UniformOptions uniform(surface.level);
  uniform.fullTopologyInLastLevel = true;  // the limit projection needs it
  refiner_->RefineUniform(uniform);

  Far::StencilTableFactory::Options options;
  options.generateIntermediateLevels = false;
  options.generateOffsets = true;
  stencils_.reset(Far::StencilTableFactory::Create(*refiner_, options));

  const Far::TopologyLevel& finest = refiner_->GetLevel(surface.level);
  refined_count_ = size_t(finest.GetNumVertices());
  for (int f = 0; f < finest.GetNumFaces(); ++f) {
    const Far::ConstIndexArray v = finest.GetFaceVertices(f);
    const Far::ConstIndexArray t = has_uvs ? finest.GetFaceFVarValues(f) : Far::ConstIndexArray();
    for (int k = 1; k + 1 < v.size(); ++k) {
      for (int corner : {0, k, k + 1}) {
        triangles_.push_back(std::uint32_t(v[corner]));
        if (has_uvs) triangle_uvs_.push_back(std::uint32_t(t[corner]));
      }
    }
  }
  if (has_uvs) refineUvs(surface);
}

void SubdivisionRefiner::refineUvs(const SubdivisionSurface& surface) {
  static_assert(sizeof(OsdUv) == sizeof(Vec2), "OsdUv must alias Eigen::Vector2f");
  const int levels = refiner_->GetMaxLevel();
  std::vector<Vec2> level_uvs = surface.uvs;
  const Far::PrimvarRefiner primvar(*refiner_);
  for (int level = 1; level <= levels; ++level) {
    std::vector<Vec2> next(size_t(refiner_->GetLevel(level).GetNumFVarValues()));
    const OsdUv* source = reinterpret_cast<const OsdUv*>(level_uvs.data());
    OsdUv* destination = reinterpret_cast<OsdUv*>(next.data());
    primvar.InterpolateFaceVarying(level, source, destination);
    level_uvs = std::move(next);
  }
  uvs_.resize(level_uvs.size());
  const OsdUv* finest = reinterpret_cast<const OsdUv*>(level_uvs.data());
  OsdUv* limit = reinterpret_cast<OsdUv*>(uvs_.data());
  primvar.LimitFaceVarying(finest, limit);
}

SubdivisionRefiner::~SubdivisionRefiner() = default;

void SubdivisionRefiner::evaluate(const std::vector<Vec3>& control, std::vector<Vec3>& positions,
                                  std::vector<Vec3>& normals) const {
  static_assert(sizeof(OsdPoint) == sizeof(Vec3), "OsdPoint must alias Eigen::Vector3f");
  std::vector<Vec3> refined(refined_count_);
  // Level 0 has no stencils: the control points are the finest level.
  if (refiner_->GetMaxLevel() == 0)
    refined = control;
  else
    stencils_->UpdateValues(reinterpret_cast<const OsdPoint*>(control.data()), reinterpret_cast<OsdPoint*>(refined.data()));
  positions.resize(refined_count_);
  std::vector<Vec3> du(refined_count_), dv(refined_count_);
  const Far::PrimvarRefiner primvar(*refiner_);
  OsdPoint* p = reinterpret_cast<OsdPoint*>(positions.data());
  OsdPoint* tu = reinterpret_cast<OsdPoint*>(du.data());
  OsdPoint* tv = reinterpret_cast<OsdPoint*>(dv.data());
  primvar.Limit(reinterpret_cast<const OsdPoint*>(refined.data()), p, tu, tv);
  normals.resize(refined_count_);
  for (size_t i = 0; i < refined_count_; ++i) {
    const Vec3 n = du[i].cross(dv[i]);
    const float length = n.norm();
    normals[i] = length > 0 ? Vec3(n / length) : Vec3(0, 1, 0);
  }
}

}  // namespace orator::render
