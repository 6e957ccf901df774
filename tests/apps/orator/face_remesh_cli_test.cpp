// `orator face scans` and `orator face remesh`, run as a user would, and a shot whose face is a
// scan (`character.face: {scan: …}`).
#include <catch2/catch.hpp>

#include "face/face_file.h"
#include "pipeline/character.h"
#include "pipeline/character_textures.h"
#include "support/orator_process.h"
#include "support/shot_fixture.h"
#include "support/shot_issues.h"
#include "support/temp_folder.h"
#include "synthetic/scan_ground_truth.h"
#include "synthetic/synthetic_face_model.h"
#include "template/obj_import.h"

using namespace orator::test;

namespace {

// A small synthetic population on disk, written once for these tests (coarser than the default
// scanner, so it is quick; the Remeshing Tool's accuracy is tested in tests/rig/remesh).
const std::filesystem::path& scanFolder() {
  static const TempFolder folder;
  static const bool written = [] {
    const ProcessResult r =
        runOrator("face scans --size 10 --columns 384 --rows 384 -o " + quoted((folder / "scans").string()));
    INFO(r.output);
    REQUIRE(r.exit_status == 0);
    CHECK_THAT(r.output, Catch::Contains("Progress: 100%") && Catch::Contains("wrote 10 synthetic scans"));
    return true;
  }();
  (void)written;
  static const std::filesystem::path path = folder / "scans";
  return path;
}

}  // namespace

TEST_CASE("face cli: scans writes each person's scan and ground truth", "[face][cli]") {
  for (const char* file : {"person_00.exr", "person_09.exr", "person_09.truth.obj", "person_09.truth.yaml"})
    CHECK(std::filesystem::is_regular_file(scanFolder() / file));
}

TEST_CASE("face cli: remesh fits a synthetic scan, reports its fitting error and writes a head a shot can use",
          "[face][cli]") {
  TempFolder out;
  const std::string name = (out / "p4").string();
  const ProcessResult r =
      runOrator("face remesh " + quoted((scanFolder() / "person_04.exr").string()) + " -o " + quoted(name));
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("9.3   detected") && Catch::Contains("fitting error against the ground truth") &&
                           Catch::Contains("surface distance: mean") && Catch::Contains("reference weights"));
  const orator::rig::HeadTemplate head = orator::rig::makeHeadTemplate();
  const orator::rig::Shape skin = orator::rig::readSkinObj(name + ".obj", head);
  // The remeshed head, back in the template's frame, is the person's true skin to within the
  // tool's correspondence error (about 1 mm RMS; the surface itself is much closer).
  const std::optional<orator::rig::ScanGroundTruth> truth =
      orator::rig::readScanGroundTruth(scanFolder() / "person_04.exr", head);
  REQUIRE(truth);
  double squared = 0;
  for (size_t v = 0; v < skin.size(); ++v) {
    const Eigen::Vector3f unposed = truth->pose.rotation.transpose() * (truth->skin[v] - truth->pose.translation);
    squared += (skin[v] - unposed).squaredNorm();
  }
  CHECK(std::sqrt(squared / double(skin.size())) < 0.25);  // cm
  const orator::rig::FaceFile face = orator::rig::readFaceFile(name + ".face.yaml", orator::rig::defaultFaceModel());
  CHECK(face.coordinates.size() == orator::rig::defaultFaceModel().space().componentCount());
  CHECK(std::filesystem::is_regular_file(name + ".texture.exr"));
}

TEST_CASE("face cli: remesh of a missing or featureless scan is bad input, and nothing is written", "[face][cli]") {
  TempFolder out;
  const ProcessResult missing =
      runOrator("face remesh " + quoted((out / "none.exr").string()) + " -o " + quoted((out / "x").string()));
  CHECK(missing.exit_status == 2);
  CHECK_THAT(missing.output, Catch::Contains("none.exr") && Catch::Contains("no such scan file"));
  out.write("flat.ply",
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "-10 -15 8\n10 -15 8\n10 12 8\n-10 12 8\n4 0 1 2 3\n");
  const ProcessResult flat =
      runOrator("face remesh " + quoted((out / "flat.ply").string()) + " -o " + quoted((out / "x").string()));
  CHECK(flat.exit_status == 2);
  CHECK_THAT(flat.output, Catch::Contains("flat.ply") && Catch::Contains("not found") && Catch::Contains("sidecar"));
  CHECK_FALSE(std::filesystem::exists(out / "x.obj"));
  CHECK_FALSE(std::filesystem::exists(out / "x.face.yaml"));
}

TEST_CASE("shot face: a scan is remeshed into the character's skin; a bad scan is a located error", "[face]") {
  ShotFixture fixture;
  fixture.lines.insert(fixture.lines.end(), {"character:", "  head: template",
                                             "  face: {scan: " + (scanFolder() / "person_02.exr").string() + "}"});
  const orator::shot::Shot shot = orator::shot::readShot(fixture.write());
  REQUIRE(shot.character);
  const auto remeshed = orator::pipeline::resolveCharacter(shot, orator::pipeline::ScanResolution::Remesh);
  REQUIRE(remeshed);
  const orator::rig::HeadTemplate head = orator::rig::makeHeadTemplate();
  CHECK_FALSE(remeshed->skin == head.skin.positions);
  CHECK(remeshed->faceCoordinates == orator::rig::defaultFaceModel().space().coordinates(remeshed->skin));
  // Its colour comes with it, in the template's UVs, and is what the skin's albedo map starts
  // from (pipeline/character_textures.h).
  REQUIRE(remeshed->faceTexture);
  CHECK(remeshed->faceTexture->width == 256);
  CHECK(orator::pipeline::skinMapSpecOf(*remeshed).faceTexture->texels == remeshed->faceTexture->texels);
  // Validation checks the scan's file but does not remesh it: the template stands in.
  const auto checked = orator::pipeline::resolveCharacter(shot, orator::pipeline::ScanResolution::CheckFile);
  CHECK(checked->skin == head.skin.positions);
  CHECK_FALSE(checked->faceTexture);

  ShotFixture bad;
  bad.lines.insert(bad.lines.end(), {"character:", "  head: template", "  face: {scan: nowhere.exr}"});
  requireSingleIssue(issuesOf([&] { orator::shot::readShot(bad.write()); }), int(bad.lines.size()), 16,
                     "character.face.scan", ": not found");
  ShotFixture unknown;
  unknown.folder.write("face.xyz", "not a scan");
  unknown.lines.insert(unknown.lines.end(), {"character:", "  head: template", "  face: {scan: face.xyz}"});
  requireSingleIssue(shotIssues(unknown.write()), int(unknown.lines.size()), 16, "character.face.scan",
                     "unknown scan format '.xyz'");
  ShotFixture mixed;
  mixed.lines.insert(mixed.lines.end(), {"character:", "  head: template", "  face: {scan: a.exr, sex: 1}"});
  requireSingleIssue(shotIssues(mixed.write()), int(mixed.lines.size()), 9, "character.face", "takes no other keys");
}

TEST_CASE("face cli: `orator validate` checks a scanned face's file without remeshing it; `render` remeshes",
          "[face][cli]") {
  // A scan with no face on it: the Remeshing Tool finds no features, but only when it runs.
  ShotFixture fixture;
  fixture.folder.write("flat.ply",
                       "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                       "-10 -15 8\n10 -15 8\n10 12 8\n-10 12 8\n4 0 1 2 3\n");
  fixture.lines.insert(fixture.lines.end(), {"character:", "  head: template", "  face: {scan: flat.ply}"});
  const std::string shot = quoted(fixture.write().string());
  const ProcessResult validated = runOrator("validate " + shot);
  INFO(validated.output);
  CHECK(validated.exit_status == 0);
  CHECK_THAT(validated.output, Catch::Contains("the scanned face is remeshed when the shot is rendered"));
  const ProcessResult rendered = runOrator("render --quiet --frames 1 --spp 1 " + shot);
  INFO(rendered.output);
  CHECK(rendered.exit_status == 2);
  CHECK_THAT(rendered.output, Catch::Contains("character.face.scan") && Catch::Contains("not found"));
  CHECK_FALSE(std::filesystem::exists(fixture.folder / "out/ball.0001.exr"));
}
