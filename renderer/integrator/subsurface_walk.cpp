#include "integrator/subsurface_walk.h"

#include <algorithm>
#include <cmath>

#include "sampling/hash_random.h"
#include "scene/ray_offset.h"

namespace orator::render {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr std::uint32_t kWalkTag = 0x77616c6bU;  // "walk"
// Geometry that is not the boundary (teeth inside the lips) is stepped through at most this many
// times per flight.
constexpr int kMaxPassThroughs = 16;

Vec3 uniformSphereDirection(float u0, float u1) {
  const float z = 1 - 2 * u0;
  const float r = std::sqrt(std::max(0.0f, 1 - z * z));
  const float phi = 2 * kPi * u1;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// The closest hit on the boundary mesh along the ray within t_far, stepping through any other
// geometry on the way. The hit's t is measured from the ray's own origin.
bool intersectBoundary(const EmbreeScene& bvh, unsigned boundary, Ray ray, float t_far, SurfaceHit& hit) {
  float travelled = 0;
  for (int pass = 0; pass <= kMaxPassThroughs; ++pass) {
    if (!bvh.intersect(ray, t_far - travelled, hit)) return false;
    if (hit.geometry == boundary) {
      hit.t += travelled;
      return true;
    }
    // Past the other surface: offset along the ray's own side of it.
    const Vec3 point = ray.origin + hit.t * ray.direction;
    const Vec3 side = ray.direction.dot(hit.geometric_normal) > 0 ? hit.geometric_normal : Vec3(-hit.geometric_normal);
    const Vec3 origin = offsetRayOrigin(point, side);
    travelled += (origin - ray.origin).dot(ray.direction);
    ray.origin = origin;
  }
  return false;
}

}  // namespace

std::optional<WalkExit> walkSubsurface(const EmbreeScene& bvh, unsigned boundary, const Vec3& entry,
                                       const Vec3& inward_normal, const Vec3& direction, float time,
                                       const SubsurfaceMedium& medium, const WalkRandoms& randoms, RayCounts& rays) {
  const Color& sigma_t = medium.extinction;
  const Color& omega = medium.single_scattering_albedo;
  Ray ray;
  ray.origin = offsetRayOrigin(entry, inward_normal);
  ray.direction = direction;
  ray.time = time;
  Color throughput = Color::Ones();
  for (int step = 0; step < kMaxWalkSteps; ++step) {
    const PixelSampleRandom random(randoms.seed, randoms.key, randoms.vertex, kWalkTag + std::uint32_t(step));
    // The channel that samples this flight, in proportion to the throughput.
    const float total = throughput.sum();
    if (!(total > 0)) return std::nullopt;
    const Color channel_pdf = throughput / total;
    const float pick = random.uniform(0) * total;
    const int channel = pick < throughput[0] ? 0 : (pick < throughput[0] + throughput[1] ? 1 : 2);
    const float distance = -std::log1p(-random.uniform(1)) / sigma_t[channel];

    SurfaceHit hit;
    ++rays.bounce;
    if (intersectBoundary(bvh, boundary, ray, distance, hit)) {
      // Out of the body: the probability of flying at least hit.t, mixed over the channels.
      const Color transmittance = (-sigma_t * hit.t).array().exp();
      throughput = throughput.cwiseProduct(transmittance) / channel_pdf.dot(transmittance);
      return WalkExit{ray, hit, throughput};
    }
    // A scattering at `distance`: its density, mixed over the channels.
    const Color transmittance = (-sigma_t * distance).array().exp();
    const Color density = sigma_t.cwiseProduct(transmittance);
    throughput = throughput.cwiseProduct(omega.cwiseProduct(density)) / channel_pdf.dot(density);
    if (step >= kRouletteStartStep) {
      const float survival = std::min(1.0f, throughput.maxCoeff());
      if (random.uniform(2) >= survival) return std::nullopt;
      throughput /= survival;
    }
    ray.origin += distance * ray.direction;
    ray.direction = uniformSphereDirection(random.uniform(3), random.uniform(4));
  }
  return std::nullopt;
}

}  // namespace orator::render
