#include "rig_snapshots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "character_geometry.h"
#include "face/jaw_rig.h"
#include "face/part_placement.h"
#include "integrator/frame_renderer.h"
#include "scene_assembly.h"
#include "tile_sheet.h"
#include "visemes/articulation_parameters.h"
#include "visemes/component_correlation.h"

namespace orator::app {
namespace {

constexpr double kDeviations = 2;  // Fig. 10's snapshots at ±2σ
constexpr float kLabelColor[4] = {3.0f, 3.0f, 3.0f, 1.0f};
constexpr const char* kColumnLabels[3] = {"-2 SD", "mean", "+2 SD"};  // ASCII: OIIO draws no σ

// Below this |r| a component is not named after an articulation parameter.
constexpr double kNamedCorrelation = 0.3;

// ", jaw_opening r = -1.00": the articulation parameter the component correlates with best.
std::string bestParameter(const Eigen::MatrixXd& correlations, int component) {
  if (correlations.size() == 0) return "";
  const rig::BestComponent best = rig::bestComponent(correlations.col(component).transpose(), 0);
  if (std::abs(best.r) < kNamedCorrelation) return "";
  char text[96];
  std::snprintf(text, sizeof text, ", %s r = %+.2f",
                std::string(rig::articulationParameterName(rig::ArticulationParameter(best.component))).c_str(),
                best.r);
  return text;
}

int rowCount(const rig::RigModel& model, int count) { return std::clamp(count, 0, model.visemeSpace.componentCount()); }

// The neutral face's parts with the lower jaw's turned to follow the skin's chin area (§IV-B).
void addDeformedHead(const rig::HeadTemplate& head, const rig::Shape& neutral, const rig::Shape& skin,
                     const CharacterSpec& spec, render::SceneDescription& scene) {
  const size_t firstMesh = scene.meshes.size();
  // Parts placed on the neutral face: a deformation must not move the upper teeth or the eyes.
  addCharacterGeometry(head, neutral, spec, scene);
  scene.subdivision_surfaces.back().control_positions.assign(skin.begin(), skin.end());
  for (render::Vec3& p : scene.subdivision_surfaces.back().control_positions) p += spec.position;

  const rig::JawRig jaw(head, neutral);
  const rig::JawPose pose = jaw.solve(jaw.chinAreaCentroid(skin) - jaw.chinAreaCentroid(neutral)).pose;
  const rig::HeadParts moved = jaw.moveParts(rig::placePartsOnSkin(head, neutral), pose);
  const Eigen::Matrix3f turn = jaw.lowerJawTransform(pose).linear();
  for (const rig::PartMesh* part : {&moved.lowerGum, &moved.lowerTeeth, &moved.tongue})
    for (size_t m = firstMesh; m < scene.meshes.size(); ++m) {
      render::TriangleMesh& mesh = scene.meshes[m];
      if (mesh.name.rfind(part->name + ":", 0) != 0) continue;  // character_geometry.cpp names them part:group
      for (size_t i = 0; i < mesh.positions.size(); ++i) {
        mesh.positions[i] = part->positions[i] + spec.position;
        mesh.normals[i] = turn * mesh.normals[i];
      }
    }
}

}  // namespace

std::vector<SnapshotRow> principalComponentRows(const rig::RigModel& model, int count) {
  const rig::StoredVisemeSpace& space = model.visemeSpace;
  std::vector<SnapshotRow> rows;
  for (int pc = 0; pc < rowCount(model, count); ++pc) {
    char label[64];
    std::snprintf(label, sizeof label, "PC %d: %.1f %% of the variance", pc + 1,
                  100 * space.variance()(pc) / space.totalVariance());
    rows.push_back(
        {label + bestParameter(model.pcCorrelation, pc),
         {space.principalDeformation(pc, -kDeviations), space.mean(), space.principalDeformation(pc, kDeviations)}});
  }
  return rows;
}

std::vector<SnapshotRow> independentComponentRows(const rig::RigModel& model, int count) {
  const rig::StoredVisemeSpace& space = model.visemeSpace;
  std::vector<SnapshotRow> rows;
  for (int ic = 0; ic < rowCount(model, count); ++ic) {
    char label[64];
    std::snprintf(label, sizeof label, "IC %d: kurtosis %.1f", ic + 1, space.icStatistics()[size_t(ic)].excessKurtosis);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(space.componentCount());
    s(ic) = -kDeviations;
    const Eigen::VectorXd minus = space.deformation(s);
    s(ic) = kDeviations;
    rows.push_back({label + bestParameter(model.icCorrelation, ic), {minus, space.mean(), space.deformation(s)}});
  }
  return rows;
}

render::Camera snapshotCamera(const rig::HeadTemplate& head, const rig::Shape& face) {
  constexpr float kDistance = 50.0f;  // with a 135 mm lens: about 13 cm across, nose to chin
  const Eigen::Vector3f mouth =
      0.5f * (face[size_t(head.featurePoints.at("2.2"))] + face[size_t(head.featurePoints.at("2.3"))]);
  render::Camera camera;
  camera.look_at = render::Vec3(mouth.x(), mouth.y() - 1.5f, mouth.z());
  camera.position = camera.look_at + render::Vec3(0.0f, 3.0f, kDistance);
  camera.focal_length_mm = 135;
  camera.sensor_width_mm = 36;
  camera.f_stop = 0;
  camera.focus_distance_cm = kDistance;
  return camera;
}

render::Film renderSnapshotSheet(const Shot& look, const rig::RigModel& model, const std::vector<SnapshotRow>& rows,
                                 const SnapshotRequest& request, const SnapshotProgress& progress) {
  Shot shot = look;
  CharacterSpec character = look.character.value_or(CharacterSpec{});
  character.face.reset();
  character.scanned_skin.reset();
  character.position = render::Vec3::Zero();
  shot.character.reset();
  shot.render.width = shot.render.height = request.tile;
  shot.render.samples_per_pixel = request.spp;
  shot.shutter_open = shot.shutter_close = 0;
  const rig::HeadTemplate head = rig::makeHeadTemplate();
  const rig::Shape& neutral = model.meanReferenceFace;
  render::SceneDescription base = assembleScene(shot);
  base.camera = snapshotCamera(head, neutral);
  const render::RenderSettings settings = renderSettingsFor(shot, 1, request.threads);

  const int tile = request.tile;
  render::Film sheet(3 * tile, int(rows.size()) * tile);
  OIIO::ImageBuf labels(OIIO::ImageSpec(sheet.width, sheet.height, 4, OIIO::TypeDesc::FLOAT), sheet.rgba.data());
  const int size = std::clamp(tile / 14, 9, 20), margin = std::max(2, tile / 40);
  for (size_t r = 0; r < rows.size(); ++r)
    for (int c = 0; c < 3; ++c) {
      render::SceneDescription scene = base;
      addDeformedHead(head, neutral, rig::deformedShape(neutral, rows[r].deformations[size_t(c)]), character, scene);
      const render::FrameResult result = render::renderFrame(prepareFrameScene(shot, scene), settings);
      const int x0 = c * tile, y0 = int(r) * tile;
      copyTile(result.film, x0, y0, sheet);
      drawLabel(labels, x0 + tile / 2, y0 + tile - margin - size / 5, kColumnLabels[c], size, kLabelColor,
                OIIO::ImageBufAlgo::TextAlignX::Center);
      if (progress) progress(r * 3 + size_t(c) + 1, rows.size() * 3);
    }
  // Row labels last, across the row's top, over the tiles already drawn.
  for (size_t r = 0; r < rows.size(); ++r)
    drawLabel(labels, margin, int(r) * tile + margin + size, rows[r].label, size, kLabelColor,
              OIIO::ImageBufAlgo::TextAlignX::Left);
  return sheet;
}

}  // namespace orator::app
