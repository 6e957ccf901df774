// `orator render SHOT`: renders the shot's frames to EXR (and PNG previews).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <regex>

#include "character_visemes.h"
#include "commands.h"
#include "exit_status.h"
#include "film/exr_writer.h"
#include "frame_spec.h"
#include "integrator/frame_renderer.h"
#include "output_pattern.h"
#include "render_progress.h"
#include "rig_model_cache.h"
#include "scene_assembly.h"
#include "shot_outputs.h"
#include "shot_performance.h"
#include "visemes/rig_model_io.h"

namespace orator::app {
namespace {

struct RenderOptions {
  std::string shot;
  std::string frames;
  std::optional<int> spp;
  std::string resolution;
  int threads = 0;
  std::string out;
  std::string rig_model;  // empty: the cached model of the default inputs
  bool quiet = false;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void applyOverrides(const RenderOptions& options, Shot& shot) {
  if (!options.frames.empty()) {
    try {
      shot.render.frames = parseFrameSpec(options.frames);
    } catch (const FrameSpecError& e) {
      throw UsageError(std::string("--frames: ") + e.what());
    }
  }
  if (options.spp) shot.render.samples_per_pixel = *options.spp;
  if (!options.resolution.empty()) {
    std::smatch m;
    if (!std::regex_match(options.resolution, m, std::regex(R"((\d{1,5})x(\d{1,5}))")) || std::stoi(m[1]) < 1 ||
        std::stoi(m[2]) < 1 || std::stoi(m[1]) > 16384 || std::stoi(m[2]) > 16384)
      throw UsageError("--resolution: expected WIDTHxHEIGHT, each 1 to 16384, got '" + options.resolution + "'");
    shot.render.width = std::stoi(m[1]);
    shot.render.height = std::stoi(m[2]);
  }
  if (!options.out.empty()) {
    // Command-line paths are relative to the working folder, shot paths to the shot file.
    shot.output.path_pattern = std::filesystem::absolute(options.out).lexically_normal().string();
    if (std::filesystem::path(options.out).extension() != ".exr")
      throw UsageError("--out: the output path must end in .exr, got '" + options.out + "'");
  }
  if (shot.render.frames.size() > 1 && !hasFramePadding(shot.output.path_pattern))
    throw UsageError("output '" + shot.output.path_pattern + "': " + std::to_string(shot.render.frames.size()) +
                     " frames would overwrite one file; add '####' frame padding");
}

int runRender(const RenderOptions& options) {
  Shot shot;
  render::SceneDescription scene;
  std::unique_ptr<render::DisplayPreviewWriter> preview;
  std::optional<render::FrameScene> frame_scene;
  try {
    shot = readShot(options.shot);
    applyOverrides(options, shot);
    scene = assembleScene(shot);
    preview = makePreviewWriter(shot);
    frame_scene.emplace(prepareFrameScene(shot, scene));
    // A bad performance or rig model stops the render before any frame is written. The
    // Animation Tool will fit its trajectories through the character's visemes.
    if (transcribePerformance(shot)) {
      const rig::RigModel model = loadOrBuildRigModel(options.rig_model, options.quiet ? nullptr : &std::cout);
      const CharacterVisemes visemes = characterVisemes(shot.character.value_or(CharacterSpec{}), model);
      if (!options.quiet)
        std::printf("character: %zu personalised visemes (%d-dimensional Viseme Space) from %d reference persons\n",
                    visemes.visemes.size(), model.visemeSpace.componentCount(), int(model.referenceIds.size()));
    }
  } catch (const rig::RigModelFileError& e) {
    std::cerr << "orator render: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ShotValidationError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << "orator render: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "orator render: " << e.what() << "\n";
    return kExitRenderFailure;
  }

  try {
    const auto start = std::chrono::steady_clock::now();
    const size_t frame_count = shot.render.frames.size();
    RenderProgress progress(frame_count, options.quiet);
    for (size_t i = 0; i < frame_count; ++i) {
      const int frame = shot.render.frames[i];
      const render::RenderSettings settings = renderSettingsFor(shot, frame, options.threads);
      const auto frame_start = std::chrono::steady_clock::now();
      const render::FrameResult result =
          render::renderFrame(*frame_scene, settings, [&](double fraction) { progress.update(i, fraction); });
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - frame_start).count();

      const std::filesystem::path exr = exrPathForFrame(shot, frame);
      std::filesystem::create_directories(exr.parent_path());
      render::writeExr(exr, result.film,
                       {shot.file.string(), frame, settings.samples_per_pixel, settings.seed, seconds, result.rays});
      if (preview) preview->write(previewPathForFrame(shot, frame), result.film);
      if (!options.quiet) {
        std::printf("frame %d: %dx%d, %d spp, %.2f s, %.2f Mrays/s -> %s\n", frame, settings.width, settings.height,
                    settings.samples_per_pixel, seconds, double(result.rays.total()) / seconds * 1e-6,
                    exr.string().c_str());
        std::fflush(stdout);
      }
    }
    if (!options.quiet)
      std::printf("rendered %zu frame(s) in %.2f s\n", frame_count,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  } catch (const std::exception& e) {
    std::cerr << "orator render: " << e.what() << "\n";
    return kExitRenderFailure;
  }
  return kExitSuccess;
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand("render", "Render a shot's frames to OpenEXR, with PNG previews");
  render->add_option("shot", options->shot, "Shot file (YAML)")->required();
  render->add_option("--frames", options->frames,
                     "Frames to render, e.g. 1-10, 1,3,5-9, 1-100x5 (default: the shot's)");
  render->add_option("--spp", options->spp, "Samples per pixel (default: the shot's)")->check(CLI::Range(1, 1 << 20));
  render->add_option("--resolution", options->resolution, "Image size as WIDTHxHEIGHT (default: the shot's)");
  render->add_option("--threads", options->threads, "Render threads; 0 uses every core")->check(CLI::Range(0, 4096));
  render->add_option("--out", options->out, "Output EXR path pattern with #### for the frame (default: the shot's)");
  render->add_option("--rig-model", options->rig_model,
                     "Rig model file for a speaking character (default: the cache; see orator rig build)");
  render->add_flag("--quiet", options->quiet, "Print errors only");
  render->callback([options, &exit_status] { exit_status = runRender(*options); });
}

}  // namespace orator::app
