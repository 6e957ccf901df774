// `orator face contact-sheet -o sheet.png`: every face of a synthetic population, rendered and
// tiled with its id ("ref" marks the ten reference faces), through the look shot's OCIO
// display transform, written atomically. The faces are SYNTHETIC (rig/face/population.h).
//
//   orator face contact-sheet -o sheet.png [--population-seed 1] [--size 48] [--tile 160] [--spp 16]
//                             [--columns N] [--shot LOOK.yaml] [--threads N] [--quiet]
#include <cstdio>
#include <iostream>

#include "exit_status.h"
#include "face_commands.h"
#include "face_contact_sheet.h"
#include "shot_outputs.h"

namespace orator::app {
namespace {

struct ContactSheetOptions {
  std::string out;
  std::uint64_t population_seed = rig::kDefaultPopulationSeed;
  int population_size = rig::kDefaultPopulationSize;
  std::string look_shot = ORATOR_DEFAULT_LOOK_SHOT;
  bool quiet = false;
  ContactSheetRequest request;
};

int runContactSheet(const ContactSheetOptions& options) {
  const std::filesystem::path out = options.out;
  if (out.extension() != ".png") {
    std::cerr << "orator face contact-sheet: -o: the contact sheet is a PNG; got '" << options.out << "'\n";
    return kExitBadInput;
  }
  Shot look;
  std::unique_ptr<render::DisplayPreviewWriter> writer;
  try {
    look = readShot(options.look_shot);
    writer = std::make_unique<render::DisplayPreviewWriter>(
        render::DisplayTransform{ocioConfigPath(), look.output.display, look.output.view});
  } catch (const ShotValidationError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    std::cerr << "orator face contact-sheet: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    const rig::FaceModel model(options.population_seed, options.population_size);
    const size_t count = model.population().people.size();
    const ContactSheetLayout layout = contactSheetLayout(int(count), options.request.columns);
    if (!options.quiet)
      std::printf("contact sheet: %zu synthetic faces (population seed %llu), %d x %d tiles of %d px, %d spp\n", count,
                  (unsigned long long)options.population_seed, layout.columns, layout.rows, options.request.tile,
                  options.request.spp);
    const render::Film sheet =
        renderContactSheet(look, model, options.request, [&](size_t i, const rig::SyntheticPerson& person, double s) {
          if (options.quiet) return;
          std::printf("  face %zu/%zu: person %d%s, %.2f s\n", i + 1, count, person.id,
                      person.isReference ? " (reference)" : "", s);
          std::fflush(stdout);
        });
    if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
    writer->write(out, sheet);
    if (!options.quiet) std::printf("wrote %s (%dx%d)\n", out.string().c_str(), sheet.width, sheet.height);
    return kExitSuccess;
  } catch (const ShotValidationError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "orator face contact-sheet: " << e.what() << "\n";
    return kExitRenderFailure;
  }
}

}  // namespace

void addFaceContactSheetCommand(CLI::App& face, int& exit_status) {
  auto options = std::make_shared<ContactSheetOptions>();
  CLI::App* sheet = face.add_subcommand("contact-sheet", "Render every face of the synthetic population into one PNG");
  sheet->add_option("-o,--out", options->out, "Output PNG")->required();
  sheet->add_option("--population-seed", options->population_seed, "Seed of the synthetic population")
      ->capture_default_str();
  sheet->add_option("--size", options->population_size, "People in the population (at least 10)")
      ->check(CLI::Range(rig::kReferenceFaceCount, 10000))
      ->capture_default_str();
  sheet->add_option("--tile", options->request.tile, "Tile size in pixels")
      ->check(CLI::Range(16, 2048))
      ->capture_default_str();
  sheet->add_option("--spp", options->request.spp, "Samples per pixel")
      ->check(CLI::Range(1, 1 << 16))
      ->capture_default_str();
  sheet->add_option("--columns", options->request.columns, "Tiles per row (default: about 4:3)")
      ->check(CLI::Range(1, 1000));
  sheet->add_option("--shot", options->look_shot, "Shot whose lights, environment and character materials to use")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  sheet->add_option("--threads", options->request.threads, "Render threads; 0 uses every core")
      ->check(CLI::Range(0, 4096));
  sheet->add_flag("--quiet", options->quiet, "Print errors only");
  sheet->callback([options, &exit_status] { exit_status = runContactSheet(*options); });
}

}  // namespace orator::app
