// The camera in film terms (camera_rays.h): the pinhole's field of view, the thin lens's
// aperture and plane of focus, and the batched rays against the single ones.
#include "scene/camera_rays.h"

#include <catch2/catch.hpp>

using namespace orator::render;

namespace {

Camera portrait() {
  Camera camera;
  camera.position = {10, 5, 120};
  camera.look_at = {0, 0, 0};
  camera.focal_length_mm = 85;
  camera.sensor_width_mm = 36;
  return camera;
}

}  // namespace

TEST_CASE("camera rays: a pinhole sees the sensor's field of view, unit directions from the camera", "[camera]") {
  const Camera camera = portrait();
  const CameraRays rays(camera, 640, 360);
  const Vec3 forward = (camera.look_at - camera.position).normalized();
  const Vec3 right = forward.cross(camera.up).normalized(), up = right.cross(forward);

  const Ray centre = rays.generate(320, 180);
  CHECK((centre.origin - camera.position).norm() < 1e-5f);
  CHECK((centre.direction - forward).norm() < 1e-5f);
  // The left edge of the film, half a sensor width off axis, one focal length behind the lens;
  // the top edge, half the sensor height (36 × 360 / 640 mm) the other way.
  const Ray left = rays.generate(0, 180), top = rays.generate(320, 0);
  CHECK(left.direction.norm() == Approx(1.0f).epsilon(1e-6));
  CHECK(left.direction.dot(right) / left.direction.dot(forward) == Approx(-18.0f / 85.0f).epsilon(1e-5));
  CHECK(top.direction.dot(up) / top.direction.dot(forward) == Approx(0.5f * 36.0f * 360 / 640 / 85.0f).epsilon(1e-5));
  CHECK(rays.viewDepth(camera.position + 30.0f * forward + 7.0f * right) == Approx(30.0f));
}

TEST_CASE("camera rays: a thin lens starts rays on its aperture and focuses them on the plane of focus", "[camera]") {
  Camera camera = portrait();
  camera.f_stop = 2.8f;
  camera.focus_distance_cm = 90;
  const CameraRays rays(camera, 640, 360);
  const Vec3 forward = (camera.look_at - camera.position).normalized();
  const float aperture_radius_cm = 0.5f * 85.0f / 2.8f / 10.0f;
  const Ray through_centre = rays.generate(100, 250);
  const Vec3 focus = through_centre.origin + through_centre.direction * (90.0f / through_centre.direction.dot(forward));
  float widest = 0;
  for (const Vec2& lens : {Vec2(0.0f, 0.0f), Vec2(0.99f, 0.5f), Vec2(0.1f, 0.9f), Vec2(0.7f, 0.2f)}) {
    INFO("lens " << lens.transpose());
    const Ray ray = rays.generate(100, 250, lens, 0.25f);
    const Vec3 offset = ray.origin - camera.position;
    CHECK(std::abs(offset.dot(forward)) < 1e-4f);  // on the lens plane
    CHECK(offset.norm() <= aperture_radius_cm * 1.0001f);
    widest = std::max(widest, offset.norm());
    CHECK(ray.time == 0.25f);
    const Vec3 hit = ray.origin + ray.direction * (90.0f / ray.direction.dot(forward) - offset.dot(forward));
    CHECK((hit - focus).norm() < 1e-3f);
  }
  CHECK(widest > 0.9f * aperture_radius_cm);  // the corners of the square reach the rim
}

TEST_CASE("camera rays: rays made in a batch are those made one by one, bit for bit", "[camera]") {
  Camera camera = portrait();
  camera.f_stop = 4;
  const CameraRays rays(camera, 320, 180);
  float x[8], y[8], time[8], lens_x[8], lens_y[8];
  for (int k = 0; k < 8; ++k) {
    x[k] = 10.3f + 37.1f * float(k);
    y[k] = 170.9f - 21.7f * float(k);
    time[k] = 0.125f * float(k);
    lens_x[k] = 0.07f + 0.11f * float(k);
    lens_y[k] = 0.93f - 0.1f * float(k);
  }
  for (int count : {3, 8}) {
    Ray batch[8];
    rays.generate(x, y, lens_x, lens_y, time, count, batch);
    for (int k = 0; k < count; ++k) {
      const Ray one = rays.generate(x[k], y[k], Vec2(lens_x[k], lens_y[k]), time[k]);
      INFO("ray " << k << " of " << count);
      CHECK(batch[k].origin == one.origin);
      CHECK(batch[k].direction == one.direction);
      CHECK(batch[k].time == one.time);
    }
  }
}
