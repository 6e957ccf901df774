#pragma once
// The renderer's whole input for one frame: plain geometry, materials by index, a camera and
// lights. Nothing here knows where the data came from (an OBJ, the face rig, a test); that is
// the point of the rig → renderer split.
//
// Conventions: centimetres, right-handed, Y up. Colours are linear Rec.709 (scene-referred).
// Geometry that moves during the shutter gives its positions at shutter open and close.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orator::render {

using Vec3 = Eigen::Vector3f;
using Vec2 = Eigen::Vector2f;
using Color = Eigen::Vector3f;

class Material;

// Rigid placement of a part: object space → world space (no per-instance alignment padding,
// so it can live in vectors of meshes freely).
using RigidTransform = Eigen::Transform<float, 3, Eigen::Affine, Eigen::DontAlign>;

struct TriangleMesh {
  std::string name;
  std::vector<Vec3> positions;           // at shutter open (or all the time)
  std::vector<Vec3> positions_close;     // at shutter close; empty: not moving
  std::vector<Vec3> normals;             // per vertex, unit length; empty: shade with face normals
  std::vector<Vec3> normals_close;       // with positions_close, when both are given
  // Texture coordinates: corner c (of `indices`) has uvs[uv_indices[c]], or uvs[indices[c]] when
  // uv_indices is empty (per vertex). Empty uvs: none (textures read at (0, 0)).
  std::vector<Vec2> uvs;
  std::vector<std::uint32_t> uv_indices;
  std::vector<std::uint32_t> indices;    // three per triangle
  int material = 0;                      // index into SceneDescription::materials
  bool deforming = false;                // positions change from frame to frame: refit, don't rebuild
  // A rigid part (an eye, the teeth): `positions` are in its own space and `transform` places
  // it, at shutter open and (if given) at close. It moves from frame to frame at the cost of a
  // new transform, with no refit. A rigid part cannot also be deforming.
  std::optional<RigidTransform> transform;
  std::optional<RigidTransform> transform_close;
  // False for a clear cover such as a cornea: shadow rays pass through it. Biased (it focuses
  // no light onto what it covers), but otherwise a unidirectional path tracer leaves what lies
  // behind it in its shadow, lit only by rare caustic paths.
  bool casts_shadows = true;
  // False for an open sheet with no inside (the mouth's lining, a single-sided shell): a
  // subsurface material there scatters at the surface, light leaving where it entered through
  // the material's exit lobe with its albedo (the flat, thick limit), since a random walk would
  // leave through the sheet's back. scene/closed_mesh.h tells whether a mesh is closed.
  bool encloses_volume = true;
};

// A Catmull-Clark subdivision surface (OpenSubdiv), refined uniformly to `level` and rendered
// at its limit positions and normals. Any quad or mixed polygon mesh can be one.
struct SubdivisionSurface {
  std::string name;
  std::vector<Vec3> control_positions;        // at shutter open
  std::vector<Vec3> control_positions_close;  // at shutter close; empty: not moving
  std::vector<int> face_vertex_counts;
  std::vector<int> face_vertex_indices;
  std::vector<std::pair<int, int>> crease_edges;  // vertex pairs
  std::vector<float> crease_sharpness;            // one per crease edge; 10 or more is infinitely sharp
  std::vector<int> corner_vertices;
  std::vector<float> corner_sharpness;
  // Face-varying texture coordinates: corner c (of face_vertex_indices) has uvs[uv_indices[c]].
  // Empty: none. Carried for the interchange formats (USD's primvars:st, OBJ's vt).
  std::vector<Vec2> uvs;
  std::vector<int> uv_indices;
  int level = 2;
  int material = 0;
  bool encloses_volume = true;  // as TriangleMesh's; a head's skin, open only at its eyes, mouth and neck, does
};

// Pinhole or thin-lens camera described as a film camera is: a lens of `focal_length_mm` in
// front of a sensor `sensor_width_mm` wide (the height follows from the image aspect). An
// `f_stop` of 0 is a pinhole; otherwise the lens focuses at `focus_distance_cm`.
struct Camera {
  Vec3 position{0, 0, 100};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  float focal_length_mm = 50.0f;
  float sensor_width_mm = 36.0f;
  float f_stop = 0.0f;
  float focus_distance_cm = 100.0f;
};

// Point light: radiant intensity in W/sr; irradiance falls off with distance in metres.
struct PointLight {
  std::string name;
  Vec3 position{0, 100, 100};
  Color color{1, 1, 1};
  float intensity_w_per_sr = 1.0f;
};

// Distant light (a sun): `direction` points from the scene towards the light; irradiance in
// W/m² on a surface facing it.
struct DistantLight {
  std::string name;
  Vec3 direction{0, 1, 0};
  Color color{1, 1, 1};
  float irradiance_w_per_m2 = 1.0f;
};

// Area lights are Lambertian emitters, visible to the camera and to reflections. `power_w` is
// the radiant flux leaving them; `color` is normalised to luminance 1 (see blackbodyColor), so
// the radiance is power / (π · area) · color, with areas in m².
//
// Rectangle: centred at `center`, spanning ±`half_u` and ±`half_v`; it emits towards
// half_u × half_v (and both ways if `two_sided`, with the power split over both faces).
struct RectLight {
  std::string name;
  Vec3 center{0, 100, 0};
  Vec3 half_u{10, 0, 0};
  Vec3 half_v{0, 0, -10};
  Color color{1, 1, 1};
  float power_w = 10.0f;
  bool two_sided = false;
};

struct SphereLight {
  std::string name;
  Vec3 center{0, 100, 0};
  float radius_cm = 5.0f;
  Color color{1, 1, 1};
  float power_w = 10.0f;
};

// Radiance from every direction, as a lat-long image (see lights/environment_map.h). An empty
// image with `uniform_radiance` set is a constant environment.
struct EnvironmentLight {
  int width = 0, height = 0;
  std::vector<float> rgb;  // width × height × 3, rows from the top; empty: uniform
  Color uniform_radiance{1, 1, 1};
  float intensity = 1.0f;
  float rotation_y_degrees = 0.0f;
};

struct SceneDescription {
  Camera camera;
  std::vector<std::shared_ptr<const Material>> materials;  // at least one when there is geometry
  std::vector<TriangleMesh> meshes;
  std::vector<SubdivisionSurface> subdivision_surfaces;
  std::vector<PointLight> point_lights;
  std::vector<DistantLight> distant_lights;
  std::vector<RectLight> rect_lights;
  std::vector<SphereLight> sphere_lights;
  std::optional<EnvironmentLight> environment;
  Color background{0, 0, 0};  // seen by camera rays that escape when there is no environment
};

// Maximum path depths per kind of bounce; a path stops at whichever limit it reaches first.
struct PathDepths {
  int total = 8;
  int diffuse = 4;
  int glossy = 6;
  int transmission = 12;
};

struct RenderSettings {
  int width = 640;
  int height = 360;
  int samples_per_pixel = 16;
  std::uint32_t seed = 0;
  int frame = 1;
  int threads = 0;  // 0: every core
  PathDepths depths;
  bool multiple_importance_sampling = true;  // off only to test that both estimators agree
  // Firefly clamp: the largest luminance one sample may add after the first bounce. Biased
  // (it removes energy); 0 turns it off, which is the default.
  float clamp_indirect = 0.0f;
  // Adaptive sampling: 0 is off. Otherwise a pixel stops once the standard error of its mean
  // falls below this fraction of its luminance (checked after min_samples, then every 8).
  float adaptive_threshold = 0.0f;
  int adaptive_min_samples = 16;
  // Shutter interval in frames, relative to the frame's time (for example -0.25 to 0.25).
  float shutter_open = 0.0f;
  float shutter_close = 0.0f;
  bool gaussian_filter = true;  // else a one-pixel box
};

}  // namespace orator::render
