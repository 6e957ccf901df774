// Regression against golden images (golden_images/README.md): each golden shot is rendered
// again with another seed and compared statistically with its reference render.
#include <catch2/catch.hpp>
#include <algorithm>
#include <string>

#include "film/image_comparison.h"
#include "integrator/frame_renderer.h"
#include "materials/rough_conductor.h"
#include "materials/subsurface_material.h"
#include "pipeline/scene_assembly.h"

using namespace orator;
using render::ComparableImage;

namespace {

const std::filesystem::path kRepo(ORATOR_SOURCE_DIR);
// The golden shot `name` rendered with `seed`, after `edit` changes its scene.
template <class Edit>
ComparableImage renderGoldenShot(const std::string& name, std::uint32_t seed, Edit edit) {
  const shot::Shot shot = shot::readShot(kRepo / "scenes/golden" / (name + ".yaml"));
  render::SceneDescription scene = pipeline::loadShotScene(shot, pipeline::ScanResolution::Remesh).scene;
  edit(scene);
  const render::FrameScene prepared(scene, false);
  render::RenderSettings settings = pipeline::renderSettingsFor(shot, 1, 0);
  settings.seed = seed;
  return render::comparableImage(render::renderFrame(prepared, settings).film, "the render");
}

// The default thresholds (film/image_comparison.h): 5 combined standard errors, with ~150
// blocks × 3 channels a false alarm about once in 4,000 runs for Gaussian block means.
render::ImageComparison compareWithGolden(const ComparableImage& rendered, const std::string& name = "materials") {
  return render::compareImages(render::readComparableImage(kRepo / "golden_images" / (name + ".exr")), rendered);
}

std::string describe(const render::ImageComparison& result) {
  return "worst block: " + std::to_string(result.worst_block_sigma) + " sigma; " + std::to_string(result.failed_blocks) +
         " of " + std::to_string(result.blocks) + " failed";
}

// The head golden shot rendered with another seed after `edit`, compared with its golden image.
template <class Edit>
render::ImageComparison compareHeadWithGolden(Edit edit) {
  return compareWithGolden(renderGoldenShot("head_neutral", 2, edit), "head_neutral");
}

}  // namespace

TEST_CASE("golden: the materials shot matches its golden image with another seed", "[golden]") {
  const auto result = compareWithGolden(renderGoldenShot("materials", 2, [](render::SceneDescription&) {}));
  INFO(describe(result));
  CHECK(result.blocks == 16 * 9);
  CHECK(result.failed_blocks == 0);
  CHECK(result.passed);
}

TEST_CASE("golden: the comparison catches a 10 % brighter key light", "[golden]") {
  const auto result = compareWithGolden(
      renderGoldenShot("materials", 2, [](render::SceneDescription& scene) { scene.rect_lights.at(0).power_w *= 1.10f; }));
  INFO(describe(result));
  CHECK(result.failed_blocks > result.blocks / 4);
}

TEST_CASE("golden: the comparison catches a rougher gold", "[golden]") {
  const auto result =
      compareWithGolden(renderGoldenShot("materials", 2,
                                         [](render::SceneDescription& scene) {
                                           scene.materials.at(1) = std::make_shared<render::RoughConductor>(
                                               *render::measuredConductorIor("gold"), render::GgxDistribution(0.35f));
                                         }));
  INFO(describe(result));
  CHECK(result.failed_blocks > 0);
}

TEST_CASE("golden: the head's comparison catches skin that scatters half as far", "[golden][subsurface]") {
  const auto result = compareHeadWithGolden([](render::SceneDescription& scene) {
    const auto& skin = dynamic_cast<const render::SubsurfaceMaterial&>(*scene.materials.at(0));
    render::SubsurfaceParameters p = skin.parameters();
    p.radius *= 0.5f;
    scene.materials.at(0) = std::make_shared<render::SubsurfaceMaterial>(p);
  });
  INFO(describe(result));
  CHECK(result.failed_blocks > 0);
}

TEST_CASE("golden: the head's comparison catches a missing rim light", "[golden]") {
  const auto result = compareHeadWithGolden([](render::SceneDescription& scene) {
    auto& lights = scene.rect_lights;
    lights.erase(std::remove_if(lights.begin(), lights.end(), [](const render::RectLight& l) { return l.name == "rim"; }),
                 lights.end());
  });
  INFO(describe(result));
  CHECK(result.failed_blocks > 0);
}

TEST_CASE("golden: the head's comparison catches the head 1 mm to one side", "[golden]") {
  const auto result = compareHeadWithGolden([](render::SceneDescription& scene) {
    const render::Vec3 shift(0.1f, 0, 0);  // cm
    for (auto& surface : scene.subdivision_surfaces)
      for (auto& p : surface.control_positions) p += shift;
    for (auto& mesh : scene.meshes)
      for (auto& p : mesh.positions) p += shift;
  });
  INFO(describe(result));
  CHECK(result.failed_blocks > 0);
}
