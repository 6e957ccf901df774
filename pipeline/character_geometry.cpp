#include "pipeline/character_geometry.h"

#include <map>

#include "face/face_model.h"
#include "pipeline/character.h"
#include "pipeline/character_materials.h"
#include "scene/closed_mesh.h"

namespace orator::pipeline {
namespace {

// A part's faces, fan-triangulated, split by material group, with area-weighted smooth normals
// so that an eyeball reads round.
void addPart(const rig::PartMesh& part, const shot::CharacterSpec& spec, render::SceneDescription& scene, bool cornea,
             bool moves, const CharacterTextureFiles* textures) {
  std::map<std::string, render::TriangleMesh> by_group;
  for (size_t f = 0; f < part.faces.size(); ++f) {
    const std::string group = cornea ? "cornea" : (f < part.faceGroups.size() ? part.faceGroups[f] : part.name);
    const std::string material_key = group.rfind("tooth", 0) == 0 ? "teeth" : group;
    render::TriangleMesh& mesh = by_group[material_key];
    const std::vector<int>& face = part.faces[f];
    for (size_t k = 1; k + 1 < face.size(); ++k)
      for (int corner : {face[0], face[k], face[k + 1]}) mesh.indices.push_back(std::uint32_t(corner));
  }
  for (auto& [group, mesh] : by_group) {
    mesh.name = part.name + ":" + group;
    mesh.positions.assign(part.positions.begin(), part.positions.end());
    for (render::Vec3& p : mesh.positions) p += spec.position;
    mesh.uvs.assign(part.uvs.begin(), part.uvs.end());
    mesh.normals = areaWeightedNormals(mesh.positions, mesh.indices);
    mesh.deforming = moves;
    mesh.material = int(scene.materials.size());
    mesh.casts_shadows = !cornea;
    // The gums, the mouth's lining and each piece of an eyeball are open: their subsurface
    // materials scatter at the surface (TriangleMesh::encloses_volume); teeth and tongue are closed.
    mesh.encloses_volume = render::isClosedMesh(mesh.indices);
    scene.materials.push_back(partMaterial(group, spec, textures));
    scene.meshes.push_back(std::move(mesh));
  }
}

}  // namespace

std::vector<render::Vec3> areaWeightedNormals(const std::vector<render::Vec3>& positions,
                                              const std::vector<std::uint32_t>& indices) {
  std::vector<render::Vec3> normals(positions.size(), render::Vec3::Zero());
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const render::Vec3 &a = positions[indices[t]], &b = positions[indices[t + 1]], &c = positions[indices[t + 2]];
    const render::Vec3 n = (b - a).cross(c - a);  // length = twice the area: area weighting
    for (int k = 0; k < 3; ++k) normals[indices[t + size_t(k)]] += n;
  }
  for (render::Vec3& n : normals) n = n.squaredNorm() > 0 ? render::Vec3(n.normalized()) : render::Vec3::UnitY();
  return normals;
}

void addHeadGeometry(const rig::Shape& shape, const rig::HeadParts& parts, const shot::CharacterSpec& spec,
                     render::SceneDescription& scene, bool animated, const CharacterTextureFiles* textures) {
  const rig::HeadTemplate& head = headTemplate();
  render::SubdivisionSurface skin;
  skin.name = "skin";
  skin.level = spec.subdivision_level;
  for (const Eigen::Vector3f& p : shape) skin.control_positions.push_back(p + spec.position);
  for (const auto& quad : head.skin.faces) {
    skin.face_vertex_counts.push_back(4);
    skin.face_vertex_indices.insert(skin.face_vertex_indices.end(), quad.begin(), quad.end());
  }
  skin.uvs = head.skin.uvs;
  for (const auto& corners : head.skin.faceUvs) skin.uv_indices.insert(skin.uv_indices.end(), corners.begin(), corners.end());
  skin.material = int(scene.materials.size());
  scene.materials.push_back(skinMaterial(spec, textures));
  scene.subdivision_surfaces.push_back(std::move(skin));

  // The lower jaw's parts move with the performance (character_pose.h): refit, not static.
  for (const rig::PartMesh* part : {&parts.leftEyeball, &parts.rightEyeball, &parts.upperGum, &parts.lowerGum,
                                    &parts.upperTeeth, &parts.lowerTeeth, &parts.tongue})
    addPart(*part, spec, scene, false,
            animated && (part == &parts.lowerGum || part == &parts.lowerTeeth || part == &parts.tongue), textures);
  for (const rig::PartMesh* cornea : {&parts.leftCornea, &parts.rightCornea})
    addPart(*cornea, spec, scene, true, false, textures);
}

}  // namespace orator::pipeline
