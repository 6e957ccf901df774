#pragma once
// Unidirectional path tracing with next-event estimation, multiple importance sampling (the
// power heuristic, Veach 1997 §9.2) and Russian roulette (pbrt-v4 §13.4-13.5): the estimator
// of the rendering equation that every frame uses. Maximum depths are per kind of bounce.
#include "film/film.h"
#include "sampling/owen_sobol_sampler.h"
#include "scene/frame_scene.h"

namespace orator::render {

// One camera sample's radiance and what it first saw, for the AOVs.
struct PathSample {
  Color radiance = Color::Zero();
  bool hit_surface = false;
  bool covered = false;  // the camera ray hit geometry: a surface or an area light (alpha)
  Color albedo = Color::Zero();
  Vec3 normal = Vec3::Zero();
  Vec3 position = Vec3::Zero();
  float depth = 0;
  int object = -1;
  int material = -1;
};

class PathTracer {
 public:
  PathTracer(const FrameScene& scene, const RenderSettings& settings);

  // The path of a camera ray from its first hit, which the caller traced (frame_renderer traces
  // a pixel's camera rays as a packet); `first_hit` is null for a ray that escaped. Inline for
  // those: most camera rays in a portrait escape, and the background is all there is to do.
  PathSample trace(const Ray& camera_ray, const SurfaceHit* first_hit, const CameraRays& camera,
                   OwenSobolSampler& sampler, RayCounts& rays) const {
    ++rays.camera;
    if (!first_hit) {
      PathSample escaped;
      const EnvironmentMap* environment = scene_.lights().environment();
      escaped.radiance = environment ? environment->radiance(camera_ray.direction) : scene_.description().background;
      return escaped;
    }
    return traceFromFirstHit(camera_ray, *first_hit, camera, sampler, rays);
  }

 private:
  PathSample traceFromFirstHit(const Ray& camera_ray, const SurfaceHit& first_hit, const CameraRays& camera,
                               OwenSobolSampler& sampler, RayCounts& rays) const;

  const FrameScene& scene_;
  const RenderSettings& settings_;
};

}  // namespace orator::render
