#include "integrator/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "description/color.h"
#include "materials/image_texture.h"
#include "materials/material.h"
#include "materials/shading_frame.h"
#include "integrator/subsurface_walk.h"
#include "sampling/owen_sobol_batch.h"
#include "scene/ray_offset.h"
#include "scene/unit_vector.h"

namespace orator::render {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr int kRouletteStartDepth = 3;
constexpr int kStratifiedBounces = 2;

// Russian roulette begins after the stratified bounces, so only independent randoms carry its
// number and the stratified bounces spend no sampler dimensions on it.
static_assert(kStratifiedBounces < kRouletteStartDepth, "a stratified bounce would need a roulette number");

// The random numbers one bounce uses.
struct BounceRandoms {
  float light_select, lobe;
  Vec2 light, bsdf;
  float roulette = 1;  // independent bounces only

  // From the sampler: three pairs (the two 1D choices share one), drawn together in SIMD lanes.
  static BounceRandoms stratified(OwenSobolSampler& sampler) {
    Vec2 pairs[3];
    owenSobolNextPairs(sampler, 3, pairs);
    BounceRandoms u;
    u.light_select = pairs[0].x();
    u.lobe = pairs[0].y();
    u.light = pairs[1];
    u.bsdf = pairs[2];
    return u;
  }
  static BounceRandoms independent(const OwenSobolSampler& sampler, const RenderSettings& settings, int bounce) {
    const PixelSampleRandom random(settings.seed, sampler.key(), std::uint32_t(bounce), 0x70617468U);
    BounceRandoms u;
    u.light_select = random.uniform(0);
    u.lobe = random.uniform(1);
    u.light = {random.uniform(2), random.uniform(3)};
    u.bsdf = {random.uniform(4), random.uniform(5)};
    u.roulette = random.uniform(6);
    return u;
  }
};

// Veach's power heuristic with β = 2.
float powerHeuristic(float pdf_a, float pdf_b) {
  if (std::isinf(pdf_a)) return 1.0f;
  if (std::isinf(pdf_b)) return 0.0f;
  const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0 ? a / (a + b) : 0.0f;
}

// The mesh's outside is the side its vertex normals point to, or, where it has none, the side
// that sees a triangle's corners counter-clockwise (Embree's Ng): pbrt-v4's rule
// (Triangle::InteractionFromIntersection). Only this tells a ray entering glass from one leaving
// it; a normal turned to face each ray would make every crossing an entry.
struct SurfacePoint {
  Vec3 position;
  Vec3 geometric_normal;  // unit length, towards the mesh's outside
  Vec3 shading_normal;    // unit length, on geometric_normal's side
  bool front_face;        // the ray arrives from the outside
  Vec2 uv = Vec2::Zero();  // texture coordinates; zero on a mesh without them
  // The surface's derivatives along u and v (world space), for normal maps; zero without uvs.
  Vec3 dpdu = Vec3::Zero(), dpdv = Vec3::Zero();
};

// Where a walk left a subsurface body, and the lobe through which light leaves there.
struct WalkExitVertex {
  SurfacePoint surface;
  const Material* lobe;
};

Vec3 lerp(const Vec3& a, const Vec3& b, float t) { return a + t * (b - a); }

// A rigid part's placement at the ray's time: Embree interpolates instance matrices linearly,
// and so does this, so that shading agrees with the traced surface.
RigidTransform transformAt(const TriangleMesh& mesh, float time) {
  if (!mesh.transform_close) return *mesh.transform;
  RigidTransform t;
  t.matrix() = mesh.transform->matrix() + time * (mesh.transform_close->matrix() - mesh.transform->matrix());
  return t;
}

// The hit point from the triangle's vertices (more accurate than origin + t · direction, which
// matters for the ray offsets) and the interpolated shading normal, both at the ray's time.
SurfacePoint surfacePoint(const TriangleMesh& mesh, const SurfaceHit& hit, const Ray& ray) {
  const std::uint32_t* corner = &mesh.indices[3 * size_t(hit.primitive)];
  const float w0 = 1.0f - hit.u - hit.v;
  auto vertex = [&](const std::vector<Vec3>& open, const std::vector<Vec3>& close, int k) {
    return close.empty() ? open[corner[k]] : lerp(open[corner[k]], close[corner[k]], ray.time);
  };
  const Vec3 p0 = vertex(mesh.positions, mesh.positions_close, 0);
  const Vec3 p1 = vertex(mesh.positions, mesh.positions_close, 1);
  const Vec3 p2 = vertex(mesh.positions, mesh.positions_close, 2);
  Vec3 position = w0 * p0 + hit.u * p1 + hit.v * p2;
  Vec3 geometric = hit.geometric_normal;
  Vec3 shading = Vec3::Zero();
  if (!mesh.normals.empty())
    shading = w0 * vertex(mesh.normals, mesh.normals_close, 0) + hit.u * vertex(mesh.normals, mesh.normals_close, 1) +
              hit.v * vertex(mesh.normals, mesh.normals_close, 2);
  SurfacePoint s;
  if (!mesh.uvs.empty()) {
    const std::uint32_t* uv_corner = mesh.uv_indices.empty() ? corner : &mesh.uv_indices[3 * size_t(hit.primitive)];
    const Vec2 &t0 = mesh.uvs[uv_corner[0]], &t1 = mesh.uvs[uv_corner[1]], &t2 = mesh.uvs[uv_corner[2]];
    s.uv = w0 * t0 + hit.u * t1 + hit.v * t2;
    // Solve [dp1 dp2] = [dpdu dpdv] [duv1 duv2] for the triangle (pbrt-v4 §6.5.3).
    const Vec2 duv1 = t1 - t0, duv2 = t2 - t0;
    const float determinant = duv1.x() * duv2.y() - duv1.y() * duv2.x();
    if (std::abs(determinant) > 1e-12f) {
      const Vec3 dp1 = p1 - p0, dp2 = p2 - p0;
      s.dpdu = (duv2.y() * dp1 - duv1.y() * dp2) / determinant;
      s.dpdv = (duv1.x() * dp2 - duv2.x() * dp1) / determinant;
    }
  }
  if (mesh.transform) {
    const RigidTransform t = transformAt(mesh, ray.time);
    const Eigen::Matrix3f normal_matrix = t.linear().inverse().transpose();
    position = t * position;
    geometric = (normal_matrix * geometric).normalized();
    shading = normal_matrix * shading;
    s.dpdu = t.linear() * s.dpdu;
    s.dpdv = t.linear() * s.dpdv;
  }
  s.position = position;
  s.geometric_normal = shading.dot(geometric) < 0 ? Vec3(-geometric) : geometric;
  s.shading_normal = shading.squaredNorm() > 0 ? unitVector(shading) : s.geometric_normal;
  s.front_face = ray.direction.dot(s.geometric_normal) < 0;
  return s;
}

// The shading normal bent by a tangent-space normal map, in the frame of the surface's uv
// derivatives made orthonormal about the shading normal; unchanged where the surface has no uvs
// or where the bent normal would face away from the true surface (it would leak light).
void bendShadingNormal(const ImageTexture& normal_map, SurfacePoint& surface) {
  if (surface.dpdu.squaredNorm() == 0) return;
  const Vec3& n = surface.shading_normal;
  const Vec3 tangent = surface.dpdu - n * n.dot(surface.dpdu);
  if (tangent.squaredNorm() < 1e-20f) return;
  const Vec3 t = tangent.normalized();
  Vec3 b = n.cross(t);
  if (b.dot(surface.dpdv) < 0) b = -b;  // a mirrored layout
  const Color texel = normal_map.lookup(surface.uv);
  const Vec3 local = 2 * texel - Color::Ones();
  const Vec3 bent = local.x() * t + local.y() * b + local.z() * n;
  if (!(bent.squaredNorm() > 0)) return;
  const Vec3 unit = bent.normalized();
  if (unit.dot(surface.geometric_normal) > 0.05f) surface.shading_normal = unit;
}

}  // namespace

PathTracer::PathTracer(const FrameScene& scene, const RenderSettings& settings) : scene_(scene), settings_(settings) {}

PathSample PathTracer::traceFromFirstHit(const Ray& camera_ray, const SurfaceHit& first_hit, const CameraRays& camera,
                                         OwenSobolSampler& sampler, RayCounts& rays) const {
  const SceneDescription& description = scene_.description();
  const LightSampler& lights = scene_.lights();
  const EnvironmentMap* environment = lights.environment();
  const bool mis = settings_.multiple_importance_sampling;
  PathSample result;
  Color throughput = Color::Ones();
  Ray ray = camera_ray;
  // The last scattering vertex's pdf and shading point, for MIS at the emitter a ray finds
  // (light selection depends on where it was chosen from); infinite for the camera (a delta
  // "pdf": what it sees directly is never weighted down, whatever `previous` says).
  float previous_bsdf_pdf = kInfinity;
  ShadingPoint previous{ray.origin, ray.direction, true};
  // The direction the ray left that vertex in: past clear covers the ray has turned, and the
  // environment's pdf is that of the direction light sampling would have chosen there.
  Vec3 previous_direction = ray.direction;
  int diffuse_bounces = 0, glossy_bounces = 0, transmission_bounces = 0;
  float eta_scale = 1;  // the product of eta² over refractions (pbrt-v4's etaScale)
  // Set when a depth limit ends the path at the next vertex: its ray is still traced so that
  // the emission it finds gets its MIS share (the light-sampled share was already added),
  // but nothing more is sampled there (Cycles' "terminate on the next surface").
  bool last_segment = false;
  SurfaceHit hit = first_hit;
  // Set when a walk through a subsurface body has just left it: the next vertex, in place of a
  // traced hit.
  std::optional<WalkExitVertex> walk_exit;
  // The weight of emission a BSDF-sampled ray found. Without MIS, light sampling alone accounts
  // for a light wherever it could have sampled it (light_pdf > 0), and BSDF rays for the rest:
  // what the camera sees through clear covers, a sky that light sampling leaves to BSDF rays.
  auto misWeight = [&](float bsdf_pdf, float light_pdf) {
    if (mis || std::isinf(bsdf_pdf)) return powerHeuristic(bsdf_pdf, light_pdf);
    return light_pdf > 0 ? 0.0f : 1.0f;
  };
  // Russian roulette with the bounce's number: survive in proportion to the throughput, with
  // the radiance scaling of refraction undone (it says nothing about the path's importance).
  auto survivesRoulette = [&](float u_roulette) {
    const float survival = std::min(1.0f, throughput.maxCoeff() * eta_scale);
    if (survival <= 0 || u_roulette >= survival) return false;
    throughput /= survival;
    return true;
  };

  for (int bounce = 0;; ++bounce) {
    // `indirect`: light that reached the camera over more than one surface. Direct light is
    // never clamped, whether found by light sampling (at bounce 0) or by a BSDF ray (bounce 1).
    auto add = [&](const Color& contribution, bool indirect) {
      Color c = throughput.cwiseProduct(contribution);
      if (indirect && settings_.clamp_indirect > 0) {
        const float y = luminance(c);
        if (y > settings_.clamp_indirect) c *= settings_.clamp_indirect / y;
      }
      result.radiance += c;
    };

    // The vertex to scatter from: where the last walk left a subsurface body, or the surface the
    // ray finds next.
    const Material* material;
    SurfacePoint surface;
    bool clear_cover = false;
    ShadingFrame frame = ShadingFrame::fromNormal(Vec3::UnitZ());
    Vec3 wo;
    // The material's albedo here, looked up once (a texture look-up) for the AOV and the walk.
    std::optional<Color> albedo_here;
    auto albedoHere = [&]() -> const Color& {
      if (!albedo_here) albedo_here = material->albedoAt(surface.uv);
      return *albedo_here;
    };
    if (walk_exit) {
      material = walk_exit->lobe;
      surface = walk_exit->surface;
      walk_exit.reset();
      // The exit lobe looks outwards and ignores wo.
      frame = ShadingFrame::fromNormal(surface.shading_normal);
      wo = Vec3::UnitZ();
    } else {
      // The camera ray's hit is given; an escaped camera ray never gets here (trace()).
      if (bounce > 0 && !scene_.bvh().intersect(ray, kInfinity, hit)) {
        if (environment) {
          const float weight = misWeight(previous_bsdf_pdf, lights.environmentPdf(previous, previous_direction));
          if (weight > 0) add(environment->radiance(ray.direction) * weight, bounce > 1);
        }
        break;
      }

      const GeometryRef geometry = scene_.geometry(hit.geometry);
      if (geometry.kind != GeometryRef::Kind::Mesh) {
        // An emitter: lights do not reflect, so the path ends here.
        const Vec3 point = ray.origin + hit.t * ray.direction;
        Color emitted;
        float light_pdf;
        if (geometry.kind == GeometryRef::Kind::RectLight) {
          emitted = lights.rectRadiance(geometry.index, -ray.direction);
          light_pdf = lights.rectPdf(geometry.index, previous, point, hit.geometric_normal);
        } else {
          emitted = lights.sphereRadiance(geometry.index);
          light_pdf = lights.spherePdf(geometry.index, previous);
        }
        const float weight = misWeight(previous_bsdf_pdf, light_pdf);
        if (weight > 0) add(emitted * weight, bounce > 1);
        if (bounce == 0) {
          result.depth = camera.viewDepth(point);
          result.covered = true;
        }
        break;
      }

      if (last_segment) break;
      const TriangleMesh& mesh = scene_.shadingMeshes()[geometry.index];
      material = description.materials[size_t(mesh.material)].get();
      surface = surfacePoint(mesh, hit, ray);
      if (const ImageTexture* normal_map = material->normalMap()) bendShadingNormal(*normal_map, surface);
      // Materials take wo.z < 0 as a view from inside (the far side of the shading normal). Where
      // the interpolated normal puts wo on the other side than the true surface does (silhouettes
      // of coarse meshes), the true surface's normal shades instead.
      frame = ShadingFrame::fromNormal(surface.shading_normal);
      wo = frame.toLocal(-ray.direction);
      if ((wo.z() > 0) != surface.front_face) {
        frame = ShadingFrame::fromNormal(surface.geometric_normal);
        wo = frame.toLocal(-ray.direction);
      }
      // A clear cover (a cornea) lets shadow rays through: the vertex before it already took the
      // light beyond it, so here it only reflects light, and a path through it keeps the MIS
      // state of the vertex before (below).
      clear_cover = !mesh.casts_shadows;
      if (bounce == 0) {
        result.hit_surface = true;
        result.covered = true;
        result.albedo = albedoHere();
        result.normal = surface.front_face ? surface.shading_normal : Vec3(-surface.shading_normal);
        result.position = surface.position;
        result.depth = camera.viewDepth(surface.position);
        result.object = int(geometry.index);
        result.material = mesh.material;
      }
    }
    // The same dimensions every bounce keep each bounce's samples stratified; they are drawn
    // only once the path has a surface to scatter from (most camera rays here miss).
    // Stratification pays on the first bounces; deeper ones draw cheap independent randoms.
    const BounceRandoms u = bounce < kStratifiedBounces ? BounceRandoms::stratified(sampler)
                                                        : BounceRandoms::independent(sampler, settings_, bounce);
    // Where light may reach this point from: the true surface's side that the viewer is on, and
    // both sides if the material transmits (a transmitting material's relative index is never 1,
    // material.h).
    const ShadingPoint here{surface.position,
                            surface.front_face ? surface.geometric_normal : Vec3(-surface.geometric_normal),
                            material->transmissionEta(wo) != 1.0f};

    // Next-event estimation.
    if (!lights.empty()) {
      if (const auto light = lights.sample(here, u.light_select, u.light)) {
        const Vec3 wi = frame.toLocal(light->wi);
        const bool outside = light->wi.dot(surface.geometric_normal) > 0;
        const bool transmitted = outside != surface.front_face;
        // The shading normal may put a light in front that the true surface has behind it (or
        // the reverse): then no light passes, or it would leak through thin lids and lips.
        const bool sides_agree = outside == (wi.z() > 0);
        const Color f = sides_agree && !(transmitted && clear_cover) ? material->evaluate(wo, wi) : Color::Zero();
        if (!f.isZero()) {
          const Vec3 origin =
              offsetRayOrigin(surface.position, outside ? surface.geometric_normal : Vec3(-surface.geometric_normal));
          float distance = light->distance;
          Vec3 direction = light->wi;
          if (std::isfinite(distance)) {
            // Aim at a point offset off the light's surface, so the light does not shadow itself.
            const Vec3 target = light->delta ? light->point : offsetRayOrigin(light->point, light->light_normal);
            direction = target - origin;
            distance = direction.norm();
            direction *= 1.0f / distance;
          }
          ++rays.shadow;
          if (!scene_.bvh().occluded(origin, direction, distance, ray.time)) {
            const float cos_theta = absCosTheta(wi);
            const float weight = (light->delta || !mis) ? 1.0f : powerHeuristic(light->pdf, material->pdf(wo, wi));
            // Lights are in the camera's medium. Radiance / n^2 is invariant, so the light
            // arrives in the medium on wi's side (another than the camera's only behind clear
            // covers) scaled by that medium's n^2 relative to the camera's: eta_scale, times
            // eta'^2 if wi crosses this interface. Fresnel at the covers is left out.
            const float eta_wi = transmitted ? material->transmissionEta(wo) : 1.0f;
            const float medium_scale = eta_scale * eta_wi * eta_wi;
            add(f.cwiseProduct(light->radiance) * (cos_theta * weight * medium_scale / light->pdf), bounce > 0);
          }
        }
      }
    }

    // Continue the path by sampling the material.
    const auto scattered = material->sample(wo, u.lobe, u.bsdf);
    if (!scattered || scattered->pdf <= 0 || scattered->weight.isZero()) break;
    if (scattered->subsurface) {
      // Into the body: walk it, and scatter next from where the walk leaves (its exit lobe
      // counts as the diffuse bounce).
      if (bounce + 1 >= settings_.depths.total) break;
      const SubsurfaceBody& body = *material->subsurface();
      const TriangleMesh& entered = scene_.shadingMeshes()[scene_.geometry(hit.geometry).index];
      if (!entered.encloses_volume) {
        // An open sheet: light leaves where it entered, on the viewer's side, with the albedo.
        throughput = throughput.cwiseProduct(scattered->weight).cwiseProduct(albedoHere());
        walk_exit = WalkExitVertex{surface, &body.exitLobe()};
        if (!surface.front_face) {
          walk_exit->surface.geometric_normal = -surface.geometric_normal;
          walk_exit->surface.shading_normal = -surface.shading_normal;
          walk_exit->surface.front_face = true;
        }
      } else {
        const Vec3 into = frame.toWorld(scattered->wi);
        const Vec3 inward_normal = surface.front_face ? Vec3(-surface.geometric_normal) : surface.geometric_normal;
        if (into.dot(inward_normal) <= 0) break;  // the shading normal's side disagrees (see NEE)
        const auto walked = walkSubsurface(scene_.bvh(), hit.geometry, surface.position, inward_normal,
                                           unitVector(into), ray.time, body.mediumFor(albedoHere()),
                                           {settings_.seed, sampler.key(), std::uint32_t(bounce)}, rays);
        if (!walked) break;
        throughput = throughput.cwiseProduct(scattered->weight).cwiseProduct(walked->weight);
        const TriangleMesh& body_mesh = scene_.shadingMeshes()[scene_.geometry(walked->hit.geometry).index];
        walk_exit = WalkExitVertex{surfacePoint(body_mesh, walked->hit, walked->ray), &body.exitLobe()};
        walk_exit->surface.front_face = true;  // the exit lobe sends light outwards
        if (const ImageTexture* normal_map = material->normalMap()) bendShadingNormal(*normal_map, walk_exit->surface);
      }
      previous_bsdf_pdf = scattered->pdf;
      previous = here;
      if (bounce + 1 >= kRouletteStartDepth && !survivesRoulette(u.roulette)) break;
      continue;
    }
    if (bounce + 1 >= settings_.depths.total) {
      last_segment = true;
    } else if (scattered->transmission) {
      last_segment = ++transmission_bounces > settings_.depths.transmission;
    } else if (scattered->diffuse) {
      last_segment = ++diffuse_bounces > settings_.depths.diffuse;
    } else {
      last_segment = ++glossy_bounces > settings_.depths.glossy;
    }
    throughput = throughput.cwiseProduct(scattered->weight);
    if (scattered->transmission) eta_scale *= scattered->eta * scattered->eta;
    const bool through_cover = scattered->transmission && clear_cover;
    if (!through_cover) {
      previous_bsdf_pdf = scattered->pdf;
      previous = here;
    }

    if (!last_segment && bounce + 1 >= kRouletteStartDepth && !survivesRoulette(u.roulette)) break;

    const Vec3 wi_world = frame.toWorld(scattered->wi);
    const bool outside = wi_world.dot(surface.geometric_normal) > 0;
    if (outside != (scattered->wi.z() > 0)) break;  // the shading normal's side disagrees (see NEE)
    ray.origin =
        offsetRayOrigin(surface.position, outside ? surface.geometric_normal : Vec3(-surface.geometric_normal));
    ray.direction = unitVector(wi_world);
    if (!through_cover) previous_direction = ray.direction;
    ++rays.bounce;
  }
  return result;
}

}  // namespace orator::render
