#pragma once
// The random walk through a subsurface material's body (materials/subsurface_material.h): from
// where light enters the surface, free flights and isotropic scatterings inside the mesh until
// the walk crosses the mesh's surface again (index-matched: it leaves wherever it reaches it),
// as in Cycles' and Arnold's random-walk subsurface scattering (Chiang, Kutz, Burley 2016,
// "Practical and Controllable Subsurface Scattering for Production Path Tracing").
//
// Colour: one channel's extinction samples each flight, the channel chosen in proportion to the
// walk's throughput, and the weight is divided by the mean of the three channels' pdfs (the
// one-sample MIS of Chiang et al. §3, "spectral MIS"), so each channel stays unbiased.
//
// Other geometry inside the body (teeth, eyes, against or under the skin) does not end the walk:
// it passes through them, so they leave no dark rim on the skin around them. Only the entered
// mesh's own surface is the body's boundary.
//
// Russian roulette on the throughput after kRouletteStartStep steps; a walk that reaches
// kMaxSteps is dropped (its energy lost: a body of albedo 0.99 loses about 1e-3 of its light so).
#include <cstdint>
#include <optional>

#include "film/film.h"
#include "materials/material.h"
#include "scene/embree_scene.h"

namespace orator::render {

struct WalkExit {
  Ray ray;         // the last flight, which crossed the boundary
  SurfaceHit hit;  // where, on the entered mesh
  Color weight;    // the body's transmission along the walk, per channel
};

// Random numbers for the walk of one path vertex: hashed from the path's own key and the step.
struct WalkRandoms {
  std::uint32_t seed = 0, key = 0, vertex = 0;
};

constexpr int kMaxWalkSteps = 1024;
constexpr int kRouletteStartStep = 16;

// `boundary`: the Embree id of the entered mesh. `entry` a point on its surface and `direction`
// (unit) into the body; `inward_normal` the geometric normal turned into the body, for the
// offset of the first flight. No value when the walk is absorbed or dropped.
std::optional<WalkExit> walkSubsurface(const EmbreeScene& bvh, unsigned boundary, const Vec3& entry,
                                       const Vec3& inward_normal, const Vec3& direction, float time,
                                       const SubsurfaceMedium& medium, const WalkRandoms& randoms, RayCounts& rays);

}  // namespace orator::render
