// The shot sections that issue 3 added: area and environment lights, lighting rigs in their own
// files, materials, subdivision, lens and shutter, and the render controls.
#include <OpenImageIO/imageio.h>

#include <catch2/catch.hpp>

#include "materials/rough_conductor.h"
#include "materials/subsurface_material.h"
#include "pipeline/scene_assembly.h"
#include "shot/shot.h"
#include "support/shot_fixture.h"
#include "support/shot_issues.h"

using namespace orator::shot;
using namespace orator::pipeline;
using orator::InputError;
using orator::LocatedIssue;
using orator::test::requireSingleIssue;
using orator::test::ShotFixture;

namespace {
std::vector<LocatedIssue> issuesOf(const std::filesystem::path& file) { return orator::test::shotIssues(file); }
}  // namespace

namespace {

// Replaces the fixture's point light (lines 15-17) with these lines.
void setLights(ShotFixture& fixture, const std::vector<std::string>& lines) {
  fixture.lines.resize(14);
  fixture.lines.insert(fixture.lines.end(), lines.begin(), lines.end());
}

}  // namespace

TEST_CASE("shot sections: a rect light faces what it looks at, with its power and temperature", "[shot]") {
  ShotFixture fixture;
  setLights(fixture, {"  - type: rect", "    position: [0, 100, 0]", "    look_at: [0, 0, 0]", "    size: [40, 20]",
                      "    power: 30", "    temperature: 3200"});
  const Shot shot = readShot(fixture.write());
  REQUIRE(shot.rect_lights.size() == 1);
  const orator::render::RectLight& light = shot.rect_lights[0];
  const orator::render::Vec3 normal = light.half_u.cross(light.half_v).normalized();
  CHECK(normal.y() == Approx(-1.0f));               // facing down, at the origin
  CHECK(2 * light.half_u.norm() == Approx(40.0f));  // width
  CHECK(2 * light.half_v.norm() == Approx(20.0f));  // height
  CHECK(light.power_w == 30.0f);
  CHECK(light.color.x() > light.color.z());  // 3200 K is warm
}

TEST_CASE("shot sections: a light gives a colour or a temperature, not both", "[shot]") {
  ShotFixture fixture;
  setLights(fixture, {"  - type: sphere", "    position: [0, 100, 0]", "    radius: 5", "    power: 10",
                      "    color: [1, 1, 1]", "    temperature: 5600"});
  requireSingleIssue(issuesOf(fixture.write()), 20, 18, "lights[0].temperature", "not both");
}

TEST_CASE("shot sections: a temperature outside 1000-40000 K is out of range", "[shot]") {
  ShotFixture fixture;
  setLights(fixture, {"  - type: point", "    position: [0, 100, 100]", "    intensity: 2", "    temperature: 500"});
  requireSingleIssue(issuesOf(fixture.write()), 18, 18, "lights[0].temperature", "out of range");
}

TEST_CASE("shot sections: a lighting rig in its own file, with its problems located in that file", "[shot]") {
  ShotFixture fixture;
  fixture.folder.write("rigs/key.yaml",
                       "- type: rect\n  position: [0, 100, 0]\n  look_at: [0, 0, 0]\n  size: [40, 20]\n  power: 30\n");
  fixture.lines.resize(13);
  fixture.lines.push_back("lights: rigs/key.yaml");
  CHECK(readShot(fixture.write()).rect_lights.size() == 1);

  const auto rig = fixture.folder.write(
      "rigs/key.yaml",
      "- type: rect\n  position: [0, 100, 0]\n  look_at: [0, 0, 0]\n  size: [40, 20]\n  power: lots\n");
  const std::vector<LocatedIssue> issues = issuesOf(fixture.write());
  REQUIRE(issues.size() == 1);
  CHECK(issues[0].where.file == rig.lexically_normal());
  CHECK(issues[0].where.line == 5);
  CHECK(issues[0].key_path == "lights[0].power");

  fixture.lines.back() = "lights: rigs/missing.yaml";
  requireSingleIssue(issuesOf(fixture.write()), 14, 9, "lights", "lighting rig not found");
}

TEST_CASE("shot sections: an environment map that is missing or corrupt is located at its key", "[shot]") {
  ShotFixture fixture;
  setLights(fixture, {"  - type: environment", "    map: sky.exr"});
  requireSingleIssue(issuesOf(fixture.write()), 16, 10, "lights[0].map", "not found");
  fixture.folder.write("sky.exr", "garbage");
  requireSingleIssue(issuesOf(fixture.write()), 16, 10, "lights[0].map", "sky.exr");
}

TEST_CASE("shot sections: an environment map is loaded and at most one environment is allowed", "[shot]") {
  ShotFixture fixture;
  OIIO::ImageSpec spec(4, 2, 3, OIIO::TypeDesc::FLOAT);
  std::vector<float> texels(4 * 2 * 3, 0.5f);
  auto out = OIIO::ImageOutput::create("openexr");
  REQUIRE(out->open((fixture.folder / "sky.exr").string(), spec));
  REQUIRE(out->write_image(OIIO::TypeDesc::FLOAT, texels.data()));
  out->close();
  setLights(fixture, {"  - type: environment", "    map: sky.exr", "    intensity: 2", "    rotation: 90"});
  const orator::render::SceneDescription scene = loadShotScene(readShot(fixture.write()), ScanResolution::Remesh).scene;
  REQUIRE(scene.environment);
  CHECK(scene.environment->width == 4);
  CHECK(scene.environment->intensity == 2.0f);
  fixture.lines.push_back("  - type: environment");
  requireSingleIssue(issuesOf(fixture.write()), 19, 11, "lights[1].type", "at most one");
}

TEST_CASE("shot sections: materials by type, with presets checked", "[shot]") {
  ShotFixture fixture;
  fixture.set(6, "  - material: {type: conductor, preset: gold, roughness: 0.3}");
  const Shot shot = readShot(fixture.write());
  CHECK(shot.objects[0].material.type == MaterialSpec::Type::Conductor);
  CHECK(shot.objects[0].material.roughness == Approx(0.3f));
  CHECK(loadShotScene(shot, ScanResolution::Remesh).scene.materials.size() == 1);

  fixture.set(6, "  - material: {type: conductor, preset: unobtainium}");
  requireSingleIssue(issuesOf(fixture.write()), 6, 41, "objects[0].material.preset", "unknown conductor preset");
  fixture.set(6, "  - material: {type: velvet}");
  requireSingleIssue(issuesOf(fixture.write()), 6, 22, "objects[0].material.type", "unknown material type");
  fixture.set(6, "  - material: {type: dielectric, ior: 1}");
  requireSingleIssue(issuesOf(fixture.write()), 6, 39, "objects[0].material.ior", "no interface");
}

TEST_CASE("shot sections: a subsurface material in millimetres and GGX alpha", "[shot]") {
  ShotFixture fixture;
  fixture.set(6, "  - material: {type: subsurface, color: [0.6, 0.4, 0.3], radius_mm: [2, 1, 0.5], roughness: 0.25}");
  const Shot shot = readShot(fixture.write());
  const MaterialSpec& spec = shot.objects[0].material;
  CHECK(spec.type == MaterialSpec::Type::Subsurface);
  CHECK(spec.ior == Approx(1.4f));  // skin's, not glass's default
  const auto materials = assembleScene(shot, std::nullopt).materials;
  const auto* material = dynamic_cast<const orator::render::SubsurfaceMaterial*>(materials.at(0).get());
  REQUIRE(material);
  CHECK(material->parameters().radius.x() == Approx(0.2f));     // cm
  CHECK(material->parameters().roughness == Approx(0.5f));      // sqrt of alpha 0.25
  CHECK(material->parameters().albedo.z() == Approx(0.3f));

  fixture.set(6, "  - material: {type: subsurface, radius_mm: [1, 0, 1]}");
  requireSingleIssue(issuesOf(fixture.write()), 6, 45, "objects[0].material.radius_mm", "must be positive");
  fixture.set(6, "  - material: {type: subsurface, ior: 0.9}");
  requireSingleIssue(issuesOf(fixture.write()), 6, 39, "objects[0].material.ior", "out of range");
}

TEST_CASE("shot sections: render.energy_compensation turns the GGX compensation off", "[shot]") {
  ShotFixture fixture;
  fixture.set(6, "  - material: {type: conductor, preset: gold, roughness: 0.6}");
  const orator::render::Vec3 wo(0, 0, 1), wi = orator::render::Vec3(0.3f, 0, 1).normalized();
  const auto single =
      orator::render::RoughConductor(*orator::render::measuredConductorIor("gold"),
                                     orator::render::GgxDistribution(0.6f), orator::render::EnergyCompensation::kOff)
          .evaluate(wo, wi);
  // On by default: a rough metal is brighter than single scattering makes it.
  CHECK(assembleScene(readShot(fixture.write()), std::nullopt).materials.at(0)->evaluate(wo, wi).x() > 1.05f * single.x());
  fixture.lines.insert(fixture.lines.begin() + 10, "  energy_compensation: false");
  CHECK(assembleScene(readShot(fixture.write()), std::nullopt).materials.at(0)->evaluate(wo, wi).isApprox(single));
  fixture.lines[10] = "  energy_compensation: maybe";
  requireSingleIssue(issuesOf(fixture.write()), 11, 24, "render.energy_compensation", "");
}

TEST_CASE("shot sections: an object gives a colour or a material, not both", "[shot]") {
  ShotFixture fixture;
  fixture.set(6, "  - color: [0.5, 0.5, 0.5]");
  fixture.lines.insert(fixture.lines.begin() + 7, "    material: {type: diffuse}");
  requireSingleIssue(issuesOf(fixture.write()), 6, 12, "objects[0].color", "not both");
}

TEST_CASE("shot sections: subdivision turns an OBJ's quads into a Catmull-Clark surface", "[shot]") {
  ShotFixture fixture;
  fixture.folder.write("quad.obj", "v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nf 1 2 3 4\n");
  fixture.set(7, "    mesh: quad.obj");
  fixture.lines.insert(fixture.lines.begin() + 7, "    subdivision: 2");
  const orator::render::SceneDescription scene = loadShotScene(readShot(fixture.write()), ScanResolution::Remesh).scene;
  REQUIRE(scene.subdivision_surfaces.size() == 1);
  CHECK(scene.subdivision_surfaces[0].level == 2);
  CHECK(scene.subdivision_surfaces[0].face_vertex_counts == std::vector<int>{4});
  CHECK(scene.meshes.empty());
  fixture.lines[7] = "    subdivision: 9";
  requireSingleIssue(issuesOf(fixture.write()), 8, 18, "objects[0].subdivision", "out of range");
}

TEST_CASE("shot sections: lens, shutter and render controls", "[shot]") {
  ShotFixture fixture;
  fixture.lines.insert(fixture.lines.begin() + 4, {"  f_stop: 2.8", "  shutter: [-0.25, 0.25]"});
  fixture.lines.insert(fixture.lines.begin() + 12, {"  max_depth: {total: 5, diffuse: 2}", "  clamp: 10",
                                                    "  adaptive: {threshold: 0.02, min_samples: 32}", "  filter: box"});
  const Shot shot = readShot(fixture.write());
  CHECK(shot.camera.f_stop == Approx(2.8f));
  CHECK(shot.camera.focus_distance_cm == Approx((shot.camera.look_at - shot.camera.position).norm()));
  CHECK(shot.render.settings.shutter_open == -0.25f);
  const orator::render::RenderSettings settings = renderSettingsFor(shot, 7, 1);
  CHECK(settings.frame == 7);
  CHECK(settings.depths.total == 5);
  CHECK(settings.depths.diffuse == 2);
  CHECK(settings.depths.glossy == 6);  // the default stays
  CHECK(settings.clamp_indirect == 10.0f);
  CHECK(settings.adaptive_threshold == Approx(0.02f));
  CHECK(settings.adaptive_min_samples == 32);
  CHECK_FALSE(settings.gaussian_filter);
  CHECK(settings.shutter_close == 0.25f);

  fixture.lines[5] = "  shutter: [0.5, 0.25]";
  requireSingleIssue(issuesOf(fixture.write()), 6, 18, "camera.shutter[1]", "closes before it opens");
}

TEST_CASE("shot sections: a light's colour is normalised to luminance 1; power sets the amount", "[shot]") {
  ShotFixture fixture;
  setLights(fixture, {"  - type: rect", "    position: [0, 100, 0]", "    look_at: [0, 0, 0]", "    size: [40, 20]",
                      "    power: 30", "    color: [0.5, 0.5, 0.5]"});
  const Shot shot = readShot(fixture.write());
  CHECK(shot.rect_lights.at(0).color.isApprox(orator::render::Color(1, 1, 1), 1e-5f));
  fixture.lines.back() = "    color: [0, 0, 0]";
  requireSingleIssue(issuesOf(fixture.write()), 20, 12, "lights[0].color", "needs some luminance");
}

TEST_CASE("shot sections: a rect light without a size is reported, not a crash", "[shot]") {
  ShotFixture fixture;
  setLights(fixture, {"  - type: rect", "    position: [0, 100, 0]", "    look_at: [0, 0, 0]", "    power: 30"});
  requireSingleIssue(issuesOf(fixture.write()), 15, 5, "lights[0].size", "missing required key 'size'");
}
