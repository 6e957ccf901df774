// Noise per second against Blender Cycles (issue 15). For each scene it writes the same scene
// for both renderers (a JSON and OBJs, which bench/cycles/equal_error_scene.py builds in
// Cycles), renders each at several sample counts and at a reference count, and prints for each
// renderer the render seconds and the RMSE against its own reference, then the time Orator
// needs to reach Cycles' RMSE at 64 spp, as a ratio of the two times measured in the same run,
// and both references' per-channel means (which must agree within 1 %; 2 % for skin).
//
// The scenes (all synthetic):
//   sphere  the plain scene: a diffuse sphere on a diffuse ground, a 2 × 2 rect light of
//           radiance 10 above it, a uniform environment of radiance 0.2, 256², depths 32;
//   head    scenes/hello.yaml's head, unposed, under the studio rig (key, fill, rim, cyclorama);
//   many    the head with 100 small rect lights around it as well;
//   skin    issue 16's: a skin-like sphere (3 cm across; Jensen et al.'s mean free paths, the
//           default skin colour) on a diffuse ground under a rect light above and behind it, so
//           that light shows through its rim, in a dim environment. Its material is the body
//           alone, no coat (Cycles' Subsurface Scattering node, Random Walk, has none).
// So that both renderers compute the same image, every other material becomes Lambertian with the
// material's albedo, the clear covers (corneas) are left out, the lens is a pinhole, and both
// filter pixels by a one-pixel box. Render time is scene preparation (subdivision, BVH, light
// BVH) plus rendering for Orator, and bpy.ops.render.render() (sync, BVH, rendering) for Cycles,
// both on the same threads.
//
// RMSE is against the renderer's own reference, so that it measures noise alone; the two
// references are compared by their means. The timed renders alternate between the renderers
// for --rounds rounds, and each time is the median: the shared machine's load moves single
// times by 2x. Without Blender (ORATOR_BLENDER, or `blender` on the
// PATH) it prints Orator's figures and says that Cycles was skipped.
#include <OpenImageIO/imageio.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>

#include "description/blackbody.h"
#include "description/color.h"
#include "integrator/frame_renderer.h"
#include "materials/diffuse_material.h"
#include "materials/subsurface_material.h"
#include "pipeline/scene_assembly.h"
#include "renderer/scene_builders.h"
#include "support/blender_location.h"

using namespace orator;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct BenchScene {
  std::string name;
  render::SceneDescription scene;
  int width, height;
  // The pixels whose per-channel means the two references must agree on (x, y, width,
  // height); empty: the whole image.
  std::vector<int> mean_region = {};
};

// A rect light from its radiance: Orator takes power, P = π L A (A in m²).
render::RectLight rectOfRadiance(const render::Vec3& center, const render::Vec3& front, float half_size, float radiance,
                                 const render::Color& color) {
  render::RectLight r;
  r.center = center;
  const render::Vec3 t = front.unitOrthogonal(), b = front.cross(t);
  r.half_u = half_size * t;
  r.half_v = half_size * b;  // half_u × half_v = front
  r.color = color;
  r.power_w = float(M_PI) * radiance * (4 * half_size * half_size * 1e-4f);
  return r;
}

BenchScene sphereScene() {
  BenchScene s{"sphere", {}, 256, 256};
  render::SceneDescription& scene = s.scene;
  scene.camera.position = {0, 2.2f, 7};
  scene.camera.look_at = {0, 0.9f, 0};
  scene.materials = {std::make_shared<render::DiffuseMaterial>(render::Color::Constant(0.5f)),
                     std::make_shared<render::DiffuseMaterial>(render::Color::Constant(0.8f))};
  render::TriangleMesh ground = test::floorQuad(50, 0, 0);
  ground.name = "ground";
  scene.meshes = {ground, test::uvSphere({0, 1, 0}, 1, 64, 128, 1)};
  scene.rect_lights = {rectOfRadiance({0.5f, 4, 0.5f}, {0, -1, 0}, 1, 10, render::Color::Ones())};
  render::EnvironmentLight sky;
  sky.uniform_radiance = render::Color::Constant(0.2f);
  scene.environment = sky;
  return s;
}

BenchScene headScene() {
  const shot::Shot shot = shot::readShot(std::string(ORATOR_SOURCE_DIR) + "/scenes/hello.yaml");
  pipeline::ShotScene loaded = pipeline::loadShotScene(shot, pipeline::ScanResolution::Remesh);
  BenchScene s{"head", std::move(loaded.scene), 320, 180};
  render::SceneDescription& scene = s.scene;
  scene.camera.f_stop = 0;
  for (auto& m : scene.materials)
    m = std::make_shared<render::DiffuseMaterial>(m->albedo().cwiseMin(1.0f).cwiseMax(0.0f));
  scene.meshes.erase(std::remove_if(scene.meshes.begin(), scene.meshes.end(),
                                    [](const render::TriangleMesh& m) { return !m.casts_shadows; }),
                     scene.meshes.end());
  return s;
}

// The head and 100 small (3 × 3 cm) lights on a shell 70-110 cm around it, facing it, of
// colour temperatures 2700-9000 K, together as powerful as the rig (0.28 W each, 28 W), and
// nearer: the picture is about 2.4 times as bright. None is within 20° of the camera's axis, so
// none is in view.
BenchScene manyLightScene() {
  BenchScene s = headScene();
  s.name = "many";
  std::mt19937 rng(15);
  auto uniform = [&] { return float(rng() >> 8) * 0x1p-24f; };
  const render::Vec3 head(0, 0, 0);
  const render::Camera& camera = s.scene.camera;
  const render::Vec3 axis = (camera.look_at - camera.position).normalized();
  for (int placed = 0; placed < 100;) {
    // Directions over the front half and the sides, from a little below to well above.
    const float azimuth = float(M_PI) * (uniform() - 0.5f) * 1.6f, elevation = float(M_PI) * (uniform() * 0.5f - 0.15f);
    const render::Vec3 d(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                         std::cos(elevation) * std::cos(azimuth));
    const render::Vec3 center = head + (70 + 40 * uniform()) * d;
    const float radiance = 40 + 120 * uniform(), kelvin = 2700 + 6300 * uniform();
    if ((center - camera.position).normalized().dot(axis) > std::cos(20 * float(M_PI) / 180)) continue;
    ++placed;
    s.scene.rect_lights.push_back(rectOfRadiance(center, -d, 1.5f, radiance, render::blackbodyColor(kelvin)));
  }
  return s;
}

BenchScene skinScene(float radius_scale) {
  BenchScene s{"skin", {}, 256, 256};
  render::SceneDescription& scene = s.scene;
  // The sphere fills most of the frame; the light is out of view (30 degrees above the axis),
  // and the means are the sphere's: a 128² square inside its disc.
  s.mean_region = {64, 64, 128, 128};
  scene.camera.position = {0, 1.5f, 5.5f};
  scene.camera.look_at = {0, 1.5f, 0};
  render::SubsurfaceParameters skin;
  skin.albedo = render::Color(0.62f, 0.42f, 0.33f);
  skin.specular = 0;
  skin.radius *= radius_scale;
  scene.materials = {std::make_shared<render::DiffuseMaterial>(render::Color::Constant(0.5f)),
                     std::make_shared<render::SubsurfaceMaterial>(skin)};
  render::TriangleMesh ground = test::floorQuad(50, 0, 0);
  ground.name = "ground";
  scene.meshes = {ground, test::uvSphere({0, 1.5f, 0}, 1.5f, 96, 192, 1)};
  scene.rect_lights = {rectOfRadiance({0, 8, -6}, render::Vec3(0, -1, 0.8f).normalized(), 1.5f, 40,
                                      render::Color::Ones())};
  render::EnvironmentLight sky;
  sky.uniform_radiance = render::Color::Constant(0.05f);
  scene.environment = sky;
  return s;
}

render::RenderSettings settingsFor(const BenchScene& s, int spp, std::uint32_t seed, int threads) {
  render::RenderSettings settings;
  settings.width = s.width;
  settings.height = s.height;
  settings.samples_per_pixel = spp;
  settings.seed = seed;
  settings.threads = threads;
  settings.depths = {32, 32, 32, 32};
  settings.gaussian_filter = false;
  return settings;
}

// The scene for bench/cycles/equal_error_scene.py: one OBJ per mesh, in world space, with its
// normals; lights by radiance.
void writeForCycles(const BenchScene& s, const render::FrameScene& prepared, const fs::path& folder) {
  nlohmann::json spec;
  spec["resolution"] = {s.width, s.height};
  spec["max_bounces"] = 32;
  const render::Camera& c = s.scene.camera;
  auto array = [](const render::Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  spec["camera"] = {{"position", array(c.position)},
                    {"look_at", array(c.look_at)},
                    {"up", array(c.up)},
                    {"focal_length_mm", c.focal_length_mm},
                    {"sensor_width_mm", c.sensor_width_mm}};
  spec["environment"] = array(s.scene.environment->uniform_radiance * s.scene.environment->intensity);
  spec["rect_lights"] = nlohmann::json::array();
  for (size_t i = 0; i < s.scene.rect_lights.size(); ++i) {
    const render::RectLight& r = s.scene.rect_lights[i];
    spec["rect_lights"].push_back({{"center", array(r.center)},
                                   {"half_u", array(r.half_u)},
                                   {"half_v", array(r.half_v)},
                                   {"radiance", array(prepared.lights().rectRadiance(i, r.half_u.cross(r.half_v)))},
                                   {"two_sided", r.two_sided}});
  }
  spec["meshes"] = nlohmann::json::array();
  const auto& meshes = prepared.shadingMeshes();
  for (size_t i = 0; i < meshes.size(); ++i) {
    const render::TriangleMesh& m = meshes[i];
    const std::string name = "mesh" + std::to_string(i) + ".obj";
    std::ofstream obj(folder / name);
    obj << "o " << (m.name.empty() ? "mesh" + std::to_string(i) : m.name) << "\n";
    const render::RigidTransform t = m.transform ? *m.transform : render::RigidTransform::Identity();
    const Eigen::Matrix3f normal_matrix = t.linear().inverse().transpose();
    for (const render::Vec3& p : m.positions) {
      const render::Vec3 q = t * p;
      obj << "v " << q.x() << " " << q.y() << " " << q.z() << "\n";
    }
    for (const render::Vec3& n : m.normals) {
      const render::Vec3 q = (normal_matrix * n).normalized();
      obj << "vn " << q.x() << " " << q.y() << " " << q.z() << "\n";
    }
    for (size_t k = 0; k < m.indices.size(); k += 3) {
      obj << "f";
      for (int j = 0; j < 3; ++j) {
        const std::uint32_t v = m.indices[k + size_t(j)] + 1;
        obj << " " << v;
        if (!m.normals.empty()) obj << "//" << v;
      }
      obj << "\n";
    }
    const render::Material& material = *s.scene.materials[size_t(m.material)];
    spec["meshes"].push_back({{"obj", name}, {"albedo", array(material.albedo())}});
    if (const auto* subsurface = dynamic_cast<const render::SubsurfaceMaterial*>(&material))
      spec["meshes"].back()["subsurface_radius"] = array(subsurface->parameters().radius);
  }
  std::ofstream(folder / "scene.json") << spec.dump(1);
}

std::vector<float> readRgb(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw std::runtime_error(file.string() + ": cannot read: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> rgb(size_t(spec.width) * size_t(spec.height) * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, rgb.data()))
    throw std::runtime_error(file.string() + ": " + in->geterror());
  return rgb;
}

void writeRgb(const fs::path& file, int width, int height, const std::vector<float>& rgb) {
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out || !out->open(file.string(), OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT)) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) || !out->close())
    throw std::runtime_error(file.string() + ": cannot write");
}

std::vector<float> rgbOf(const render::Film& film) {
  std::vector<float> rgb(size_t(film.width) * size_t(film.height) * 3);
  for (size_t i = 0; i < size_t(film.width) * size_t(film.height); ++i)
    for (size_t k = 0; k < 3; ++k) rgb[3 * i + k] = film.rgba[4 * i + k];
  return rgb;
}

double rmse(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += double(a[i] - b[i]) * double(a[i] - b[i]);
  return std::sqrt(sum / double(a.size()));
}

render::Color channelMeans(const std::vector<float>& rgb, const BenchScene& s) {
  const std::vector<int> all = {0, 0, s.width, s.height};
  const std::vector<int>& r = s.mean_region.empty() ? all : s.mean_region;
  double m[3] = {0, 0, 0};
  for (int y = r[1]; y < r[1] + r[3]; ++y)
    for (int x = r[0]; x < r[0] + r[2]; ++x)
      for (int k = 0; k < 3; ++k) m[k] += rgb[3 * (size_t(y) * size_t(s.width) + size_t(x)) + size_t(k)];
  const double n = double(r[2]) * r[3];
  return render::Color(float(m[0] / n), float(m[1] / n), float(m[2] / n));
}

struct Point {
  int spp;
  double seconds, rmse;
};

// The time at which a renderer's RMSE reaches `target`, by log-log interpolation between its
// measured points (RMSE falls as a power of time), extrapolated from the last two outside them.
double timeToReach(const std::vector<Point>& points, double target) {
  size_t i = 1;
  while (i + 1 < points.size() && points[i].rmse > target) ++i;
  const Point &a = points[i - 1], &b = points[i];
  const double slope = std::log(b.rmse / a.rmse) / std::log(b.seconds / a.seconds);
  return a.seconds * std::exp(std::log(target / a.rmse) / slope);
}

std::vector<int> parseCounts(const std::string& list) {
  std::vector<int> counts;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) counts.push_back(std::stoi(item));
  return counts;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct SceneResult {
  std::vector<Point> orator, cycles;
  render::Color orator_mean, cycles_mean;
  bool has_cycles = false;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Orator vs Blender Cycles: render seconds and RMSE at several sample counts, time to equal RMSE"};
  std::string scenes = "sphere,head,many,skin", out = "equal_error", spp_list = "4,16,64", orator_spp_list = "4,16,64";
  int reference_spp = 1024, threads = 2, rounds = 3;
  bool no_cycles = false;
  float skin_radius_scale = 1;
  cli.add_option("--scenes", scenes, "Comma-separated: sphere, head, many, skin");
  cli.add_option("--out", out, "Folder for the scenes and renders (default ./equal_error)");
  cli.add_option("--cycles-spp", spp_list, "Cycles' sample counts (must include 64)");
  cli.add_option("--orator-spp", orator_spp_list, "Orator's sample counts");
  cli.add_option("--reference-spp", reference_spp, "Both references' sample count");
  cli.add_option("--threads", threads, "Render threads for both")->check(CLI::Range(1, 256));
  cli.add_option("--rounds", rounds, "Alternating timed rounds; each time is the median")->check(CLI::Range(1, 99));
  cli.add_flag("--no-cycles", no_cycles, "Orator's figures only");
  cli.add_option("--skin-radius-scale", skin_radius_scale,
                 "Scale on the skin sphere's mean free paths (0.01: nearly a flat surface's albedo)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(cli, argc, argv);
  const std::vector<int> cycles_counts = parseCounts(spp_list), orator_counts = parseCounts(orator_spp_list);
  if (std::find(cycles_counts.begin(), cycles_counts.end(), 64) == cycles_counts.end()) {
    std::cerr << "--cycles-spp must include 64: the comparison is at Cycles' 64-spp RMSE\n";
    return 2;
  }
  const std::optional<fs::path> blender = no_cycles ? std::nullopt : test::findBlender();
  if (!blender && !no_cycles)
    std::printf(
        "Cycles skipped: no Blender (set ORATOR_BLENDER or put `blender` on the PATH); Orator's figures only\n");

  try {
    std::map<std::string, SceneResult> results;
    std::stringstream names(scenes);
    for (std::string name; std::getline(names, name, ',');) {
      BenchScene s = name == "sphere" ? sphereScene()
                     : name == "head" ? headScene()
                     : name == "many" ? manyLightScene()
                     : name == "skin" ? skinScene(skin_radius_scale)
                                      : BenchScene{};
      if (s.name.empty()) {
        std::cerr << "--scenes: unknown scene '" << name << "' (sphere, head, many or skin)\n";
        return 2;
      }
      const fs::path folder = fs::path(out) / s.name;
      fs::create_directories(folder);
      SceneResult& r = results[s.name];

      const auto prepare_start = Clock::now();
      const render::FrameScene prepared(s.scene, false);
      const double prepare_seconds = secondsSince(prepare_start);  // counted in every Orator time
      writeForCycles(s, prepared, folder);
      std::printf("\n%s: %dx%d, %zu rect lights, depths 32, %d threads (synthetic)\n", s.name.c_str(), s.width,
                  s.height, s.scene.rect_lights.size(), threads);

      // Cycles renders in its own process: a Blender run per round of sample counts, timed inside.
      auto runCycles = [&](const std::string& counts) {
        std::ostringstream command;
        command << *blender << " -b --factory-startup --python "
                << (fs::path(ORATOR_SOURCE_DIR) / "bench/cycles/equal_error_scene.py") << " -- --scene "
                << (folder / "scene.json") << " --out " << folder << " --samples " << counts << " --threads " << threads
                << " > " << (folder / "cycles.log") << " 2>&1";
        if (std::system(command.str().c_str()) != 0)
          throw std::runtime_error("Blender failed; see " + (folder / "cycles.log").string());
        nlohmann::json times;
        std::ifstream(folder / "cycles_times.json") >> times;
        return times;
      };
      std::vector<float> cycles_reference;
      if (blender) {
        runCycles(std::to_string(reference_spp));
        cycles_reference = readRgb(folder / ("cycles_" + std::to_string(reference_spp) + ".exr"));
        r.cycles_mean = channelMeans(cycles_reference, s);
        r.has_cycles = true;
      }
      const render::Film reference_film = render::renderFrame(prepared, settingsFor(s, reference_spp, 1, threads)).film;
      const std::vector<float> reference = rgbOf(reference_film);
      writeRgb(folder / ("orator_" + std::to_string(reference_spp) + ".exr"), s.width, s.height, reference);
      r.orator_mean = channelMeans(reference, s);

      // The timed renders, in alternating rounds (Cycles' sample counts, then Orator's), each
      // count's time the median over the rounds: the machine's load then weighs on both alike.
      // The same seeds every round give the same images, so the RMSE is that of any round.
      std::vector<std::vector<double>> cycles_times(cycles_counts.size()), orator_times(orator_counts.size());
      for (int round = 0; round < rounds; ++round) {
        if (blender) {
          const nlohmann::json times = runCycles(spp_list);
          for (size_t i = 0; i < cycles_counts.size(); ++i)
            cycles_times[i].push_back(times[std::to_string(cycles_counts[i])].get<double>());
        }
        for (size_t i = 0; i < orator_counts.size(); ++i) {
          const auto start = Clock::now();
          const render::Film film =
              render::renderFrame(prepared, settingsFor(s, orator_counts[i], std::uint32_t(100 + i), threads)).film;
          orator_times[i].push_back(prepare_seconds + secondsSince(start));
          if (round + 1 == rounds) {
            const std::vector<float> rgb = rgbOf(film);
            writeRgb(folder / ("orator_" + std::to_string(orator_counts[i]) + ".exr"), s.width, s.height, rgb);
            r.orator.push_back({orator_counts[i], median(orator_times[i]), rmse(rgb, reference)});
          }
        }
      }
      for (size_t i = 0; blender && i < cycles_counts.size(); ++i)
        r.cycles.push_back(
            {cycles_counts[i], median(cycles_times[i]),
             rmse(readRgb(folder / ("cycles_" + std::to_string(cycles_counts[i]) + ".exr")), cycles_reference)});

      std::printf("%-8s %6s %10s %10s\n", "renderer", "spp", "seconds", "RMSE");
      for (const Point& p : r.orator) std::printf("%-8s %6d %10.3f %10.5f\n", "Orator", p.spp, p.seconds, p.rmse);
      for (const Point& p : r.cycles) std::printf("%-8s %6d %10.3f %10.5f\n", "Cycles", p.spp, p.seconds, p.rmse);
      std::printf("means (R, G, B) at %d spp: Orator %.5f %.5f %.5f", reference_spp, r.orator_mean.x(),
                  r.orator_mean.y(), r.orator_mean.z());
      if (r.has_cycles) {
        const render::Color ratio = r.orator_mean.cwiseQuotient(r.cycles_mean);
        const float tolerance = s.name == "skin" ? 0.02f : 0.01f;
        std::printf(", Cycles %.5f %.5f %.5f; Orator / Cycles %.4f %.4f %.4f (%s %.0f %%)\n", r.cycles_mean.x(),
                    r.cycles_mean.y(), r.cycles_mean.z(), ratio.x(), ratio.y(), ratio.z(),
                    (ratio.array() - 1).abs().maxCoeff() <= tolerance ? "within" : "NOT within", 100 * tolerance);
        const Point& c64 = *std::find_if(r.cycles.begin(), r.cycles.end(), [](const Point& p) { return p.spp == 64; });
        const double t = timeToReach(r.orator, c64.rmse);
        std::printf(
            "Cycles at 64 spp: RMSE %.5f in %.3f s; Orator reaches it in %.3f s: time ratio Orator / Cycles %.3f %s\n",
            c64.rmse, c64.seconds, t, t / c64.seconds,
            t / c64.seconds <= 0.5 ? "(target <= 0.5: met)" : "(target <= 0.5: NOT met)");
      } else {
        std::printf("\n");
      }
      std::fflush(stdout);
    }

    if (results.count("head") && results.count("many")) {
      // The cost of 100 more lights: Orator's time to the head's RMSE (Cycles' at 64 spp where
      // Cycles ran, else Orator's own at its middle sample count), absolute and relative to the
      // image's mean luminance (the lights make the picture brighter, and its noise with it).
      const SceneResult &head = results["head"], &many = results["many"];
      const double target =
          head.has_cycles
              ? std::find_if(head.cycles.begin(), head.cycles.end(), [](const Point& p) { return p.spp == 64; })->rmse
              : head.orator[head.orator.size() / 2].rmse;
      const double brighter = double(render::luminance(many.orator_mean) / render::luminance(head.orator_mean));
      const double absolute = timeToReach(many.orator, target) / timeToReach(head.orator, target);
      const double relative = timeToReach(many.orator, target * brighter) / timeToReach(head.orator, target);
      std::printf(
          "\n100 small lights added to the head (%.2fx the mean luminance): Orator's time to RMSE %.5f grows "
          "%.2fx; to the same RMSE relative to the mean, %.2fx (target <= 2)\n",
          brighter, target, absolute, relative);
      if (many.has_cycles)
        std::printf("  Cycles: %.2fx; relative to the mean, %.2fx\n",
                    timeToReach(many.cycles, target) / timeToReach(head.cycles, target),
                    timeToReach(many.cycles, target * brighter) / timeToReach(head.cycles, target));
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
