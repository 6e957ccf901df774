#pragma once
// A validated shot file (format version 1; see docs/shot-format.md), as plain values. Every
// path in it is already resolved against the shot file's folder. Reading a shot does no heavy
// work: a face file, a scan or a performance stays a reference, with the place in the shot
// where it was given, until the pipeline resolves it (pipeline/character.h,
// pipeline/performance.h), so a farm's submit host reads shots cheaply.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "description/scene_description.h"
#include "io/located_error.h"

namespace orator::shot {

struct MaterialSpec {
  enum class Type { Diffuse, Conductor, Dielectric, Subsurface } type = Type::Diffuse;
  render::Color color{0.8f, 0.8f, 0.8f};  // diffuse albedo
  float roughness = 0.1f;                 // GGX alpha (conductor, dielectric)
  std::string preset;                     // conductor: gold, silver, copper, aluminium
  SourceLocation preset_location;         // checked against the renderer's presets when the scene is assembled
  std::string preset_key_path;
  render::Color eta{1, 1, 1}, k{0, 0, 0};  // conductor: complex IOR when no preset
  float ior = 1.5f;                        // dielectric
  render::Color tint{1, 1, 1};             // dielectric transmittance tint
  // subsurface (materials/subsurface_material.h): `color` is the albedo, `ior` and `roughness`
  // (GGX alpha) the coat's first lobe.
  render::Color radius_mm{1.30f, 0.95f, 0.67f};  // mean free path per channel
  float roughness_2 = 0.5f;                      // GGX alpha of the coat's second lobe
  float lobe_mix = 0.3f;                         // its weight
  float specular = 1.0f;                         // the coat's reflectance scale
};

struct ObjectSpec {
  std::string name;
  std::filesystem::path mesh;
  SourceLocation mesh_location;  // for errors found while loading the mesh
  std::string mesh_key_path;
  MaterialSpec material;
  std::optional<int> subdivision_level;  // Catmull-Clark level; none: render the polygons as they are
};

struct EnvironmentSpec {
  std::filesystem::path map;  // empty: uniform `color`
  SourceLocation map_location;
  std::string map_key_path;
  render::Color color{1, 1, 1};
  float intensity = 1.0f;
  float rotation_degrees = 0.0f;
};

// The renderer's settings as the shot gives them (the frame and the thread count are set per
// render), with what only a shot has: its frame rate, its frames and the background.
struct RenderSpec {
  render::RenderSettings settings;
  double fps = 24.0;
  std::vector<int> frames{1};
  // `frames: performance`: every frame the performance's line spans, from frame 1 at its start
  // (pipeline/performance.h, performanceFrames); `frames` is filled in then.
  bool frames_from_performance = false;
  render::Color background{0, 0, 0};
  // GGX energy compensation of the conductors and dielectrics (materials/microfacet_albedo.h);
  // off renders the single-scattering BSDFs, for comparisons with renderers without it.
  bool energy_compensation = true;
};

struct OutputSpec {
  std::string path_pattern;  // absolute, with '#' frame padding
  bool preview = true;       // an 8-bit PNG beside each EXR
  std::string display = "sRGB";
  std::string view = "ACES 1.0 - SDR Video";
};

// The character's face (§IV-A, §III-B) as the shot asks for it, not yet made:
// - Design: a face in the default Face Space by attributes (sex, age, weight), by Face Space
//   coordinates, or both (rig/face/face_design_spec.h);
// - File: a face file (`orator face design`), read and checked against Face Space;
// - Scan: a scan (EXR, OBJ or PLY) the Remeshing Tool fits when the shot is rendered.
struct FaceSpec {
  enum class Source { Design, File, Scan } source = Source::Design;
  std::optional<float> sex, age, weight;             // 0 female … 1 male; years; 0 lean … 1 heavy
  std::optional<std::vector<double>> coordinates;    // cm, the leading components
  SourceLocation coordinates_location;               // of the list
  std::vector<SourceLocation> coordinate_locations;  // one per coordinate
  SourceLocation age_location;
  std::filesystem::path file;  // the face file or the scan
  SourceLocation location;     // of the face (or its file or scan), for the pipeline's errors
  std::string key_path;
};

// The character: the generic head template of §III-A with its parts of §IV-B, its skin a
// face in Face Space (§IV-A) or a remeshed scan (§III-B). The skin is a Catmull-Clark surface;
// the parts are rigid meshes; everything is moved by `position`.
struct CharacterSpec {
  std::optional<FaceSpec> face;  // none: the generic template as it is
  render::Vec3 position{0, 0, 0};
  int subdivision_level = 2;
  render::Color skin_color{0.62f, 0.42f, 0.33f};
  render::Color iris_color{0.23f, 0.33f, 0.42f};
};

// IC coordinates by their 1-based number, as the shot writes them ({ic2: 0.5}).
using CoordinateMap = std::vector<std::pair<int, double>>;

// §VII-C, the animator's changes, checked against Viseme Space and the timeline when the
// performance is made (pipeline/character_animation.h):
// a viseme's point replaced or offset, for every instance or for the one at a time;
struct VisemeEditSpec {
  std::string viseme;        // a name of rig/speech/viseme.h, e.g. "vowel_a"
  std::optional<double> at;  // s
  std::optional<std::vector<double>> replace;
  CoordinateMap offset;
  SourceLocation location;
  std::string key_path;
};
// IC coordinates offset over a time range, eased in and out;
struct CoordinateOffsetSpec {
  double from = 0, to = 0, ease = 0.1;  // s
  CoordinateMap offset;
  SourceLocation location;
  std::string key_path;
};
// an expression's slider keyed over time (Fig. 14).
struct ExpressionTrackSpec {
  std::string expression;                       // a name in the expression library, e.g. "joy_3"
  std::vector<std::pair<double, double>> keys;  // (s, slider 0 … 2)
  SourceLocation location;
  std::string key_path;
};

// What the character says (§VI): text that espeak-ng speaks, a timed-phoneme file with the
// audio it belongs to, or a ready viseme timeline. The Animation Tool follows the timeline, with
// the animator's edits and expressions on top (§VII).
struct PerformanceSpec {
  // Curves: a performance as `orator export --curves` writes it, perhaps edited by an animator;
  // it holds the face's motion itself, so no viseme table, blinks or keys go with it.
  enum class Source { Text, Phonemes, Timeline, Curves } source = Source::Text;
  std::string text;
  SourceLocation text_location;
  std::string voice = "en-us";
  int rate_wpm = 175;
  int pitch = 50;
  std::filesystem::path phonemes, audio, timeline, curves;
  SourceLocation curves_location;
  std::string notation = "auto";  // of the phoneme file: auto, arpabet, ipa or espeak
  // An actor's own visemes (a viseme table file) instead of the character's personalised ones.
  std::filesystem::path visemes;
  SourceLocation visemes_location;
  // A captured expression library (a folder) instead of the synthetic FACS expressions.
  std::filesystem::path expressions;
  SourceLocation expressions_location;
  bool blinks = true;
  std::vector<VisemeEditSpec> viseme_edits;
  std::vector<CoordinateOffsetSpec> offsets;
  std::vector<ExpressionTrackSpec> emotions;
};

struct Shot {
  std::filesystem::path file;
  render::Camera camera;  // the shutter is in render.settings
  std::vector<render::PointLight> point_lights;
  std::vector<render::DistantLight> distant_lights;
  std::vector<render::RectLight> rect_lights;
  std::vector<render::SphereLight> sphere_lights;
  std::optional<EnvironmentSpec> environment;
  std::vector<ObjectSpec> objects;
  std::optional<CharacterSpec> character;
  std::optional<PerformanceSpec> performance;
  RenderSpec render;
  OutputSpec output;
};

inline constexpr int kShotFormatVersion = 1;

// Reads and validates a shot. Throws InputError listing every problem found.
Shot readShot(const std::filesystem::path& file);

}  // namespace orator::shot
