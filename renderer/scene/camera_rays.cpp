#include "scene/camera_rays.h"

#include <emmintrin.h>

#include "sampling/sin_cos.h"

namespace orator::render {
namespace {

// GCC's vector arithmetic on __m128 (+, -, *, / lane by lane, scalars broadcast) keeps the
// formulas readable; each lane does exactly what the scalar code would.
__m128 select(__m128 mask, __m128 if_set, __m128 otherwise) {
  return _mm_or_ps(_mm_and_ps(mask, if_set), _mm_andnot_ps(mask, otherwise));
}

__m128 broadcast(float x) { return _mm_set1_ps(x); }

// concentricSampleDisk (sampling/concentric_disk.h), four lanes at once, bit for bit.
void concentricSampleDisk4(__m128 u, __m128 v, __m128& disk_x, __m128& disk_y) {
  const __m128 sign_bit = broadcast(-0.0f);
  const __m128 x = 2.0f * u - 1.0f, y = 2.0f * v - 1.0f;
  const __m128 ax = _mm_andnot_ps(sign_bit, x), ay = _mm_andnot_ps(sign_bit, y);
  const __m128 major = _mm_max_ps(ax, ay), minor = _mm_min_ps(ax, ay);
  const __m128 at_centre = _mm_cmpeq_ps(major, _mm_setzero_ps());
  // At the centre the angle is irrelevant (the radius is 0); divide by 1 there, not by 0.
  const __m128 ratio = minor / select(at_centre, broadcast(1.0f), major);
  __m128 sin, cos;
  sinCosQuarterPi(0.785398163397448309616f * ratio, sin, cos);
  const __m128 x_major = _mm_cmpgt_ps(ax, ay);
  const __m128 along_x = major * select(x_major, cos, sin), along_y = major * select(x_major, sin, cos);
  disk_x = _mm_andnot_ps(at_centre, _mm_or_ps(along_x, _mm_and_ps(sign_bit, x)));
  disk_y = _mm_andnot_ps(at_centre, _mm_or_ps(along_y, _mm_and_ps(sign_bit, y)));
}

}  // namespace

CameraRays::CameraRays(const Camera& camera, int width, int height)
    : origin_(camera.position),
      // Aperture diameter = focal length / N; millimetres to centimetres.
      aperture_radius_cm_(camera.f_stop > 0 ? 0.5f * camera.focal_length_mm / camera.f_stop / 10.0f : 0.0f) {
  forward_ = (camera.look_at - camera.position).normalized();
  right_ = forward_.cross(camera.up).normalized();
  up_ = right_.cross(forward_);
  const float sensor_height = camera.sensor_width_mm * float(height) / float(width);
  // The film point, in millimetres on a sensor one focal length behind the lens, scaled to the
  // ray's depth: the pinhole ray through it meets the plane of focus at focus distance.
  depth_ = aperture_radius_cm_ > 0 ? camera.focus_distance_cm : 1.0f;
  const float scale = depth_ / camera.focal_length_mm;
  x_scale_ = camera.sensor_width_mm / float(width) * scale;
  x_offset_ = -0.5f * camera.sensor_width_mm * scale;
  y_scale_ = -sensor_height / float(height) * scale;
  y_offset_ = 0.5f * sensor_height * scale;
}

Ray CameraRays::generate(float x, float y, const Vec2& lens, float time) const {
  const float xs[4] = {x, x, x, x}, ys[4] = {y, y, y, y}, times[4] = {time, time, time, time};
  const float lens_x[4] = {lens.x(), lens.x(), lens.x(), lens.x()}, lens_y[4] = {lens.y(), lens.y(), lens.y(), lens.y()};
  Ray rays[4];
  generate(xs, ys, lens_x, lens_y, times, 1, rays);
  return rays[0];
}

void CameraRays::generate(const float* x, const float* y, const float* lens_x, const float* lens_y, const float* time,
                          int count, Ray* rays) const {
  for (int first = 0; first < count; first += 4) {
    __m128 a = _mm_loadu_ps(x + first) * x_scale_ + x_offset_;
    __m128 b = _mm_loadu_ps(y + first) * y_scale_ + y_offset_;
    __m128 origin[3] = {broadcast(origin_.x()), broadcast(origin_.y()), broadcast(origin_.z())};
    if (aperture_radius_cm_ > 0) {
      // Thin lens: every ray through the lens meets the pinhole ray on the plane of focus.
      __m128 disk_x, disk_y;
      concentricSampleDisk4(_mm_loadu_ps(lens_x + first), _mm_loadu_ps(lens_y + first), disk_x, disk_y);
      disk_x = aperture_radius_cm_ * disk_x;
      disk_y = aperture_radius_cm_ * disk_y;
      for (int k = 0; k < 3; ++k) origin[k] = origin[k] + (disk_x * right_[k] + disk_y * up_[k]);
      a = a - disk_x;
      b = b - disk_y;
    }
    const __m128 inverse_length = 1.0f / _mm_sqrt_ps(a * a + b * b + depth_ * depth_);
    const __m128 ai = a * inverse_length, bi = b * inverse_length, di = depth_ * inverse_length;
    __m128 direction[3];
    for (int k = 0; k < 3; ++k) direction[k] = ai * right_[k] + bi * up_[k] + di * forward_[k];
    // Lanes to rays: (origin, t_near = 0) and (direction, time), two 16-byte stores each.
    __m128 zero = _mm_setzero_ps(), times = _mm_loadu_ps(time + first);
    _MM_TRANSPOSE4_PS(origin[0], origin[1], origin[2], zero);
    _MM_TRANSPOSE4_PS(direction[0], direction[1], direction[2], times);
    const __m128 origins[4] = {origin[0], origin[1], origin[2], zero};
    const __m128 directions[4] = {direction[0], direction[1], direction[2], times};
    for (int k = 0; k < 4; ++k) {
      _mm_store_ps(&rays[first + k].origin.x(), origins[k]);
      _mm_store_ps(&rays[first + k].direction.x(), directions[k]);
    }
  }
}

}  // namespace orator::render
