#pragma once
// Sine and cosine for the sampling routines (lens, cosine-weighted and visible-normal
// directions, sphere and environment lights), by polynomials rather than libm: glibc picks its
// sincosf at run time by CPU (an FMA and a plain SSE2 variant), which may round differently on
// farm nodes of different generations; these are plain multiplies and adds (the build keeps
// the compiler from fusing them), so every node gets the same bits, and they cost a fraction
// of the library call.
//
// The polynomials on [-π/4, π/4] are the minimax fits of the Cephes library's sinf and cosf
// (S. L. Moshier), good to float precision there; larger angles are reduced by quadrants.
#include <cmath>

namespace orator::render {

struct SinCos {
  float sin, cos;
};

// sin a and cos a for |a| <= π/4. A template so that four lanes of an SSE register (__m128,
// with GCC's vector arithmetic) get exactly the same operations as one float.
template <class Value>
inline void sinCosQuarterPi(Value a, Value& sin, Value& cos) {
  const Value a2 = a * a;
  sin = a + a * a2 * (-1.6666654611e-1f + a2 * (8.3321608736e-3f + a2 * -1.9515295891e-4f));
  cos =
      1.0f - 0.5f * a2 + a2 * a2 * (4.166664568298827e-2f + a2 * (-1.388731625493765e-3f + a2 * 2.443315711809948e-5f));
}

inline SinCos sinCosQuarterPi(float a) {
  SinCos r;
  sinCosQuarterPi(a, r.sin, r.cos);
  return r;
}

// sin 2πu and cos 2πu for any finite u (samplers pass u in [0, 1)).
inline SinCos sinCos2Pi(float u) {
  // 2πu = q π/2 + a with q the nearest integer to 4u, |a| <= π/4 (a hair more where 4u is
  // within rounding of a half). For |u| < 2 both 4u and 4u - q are exact in float, so the
  // reduction adds no error. (The conversion rounds in integers: std::round is a libm call on
  // the baseline x86-64 target.)
  const float quarters = 4.0f * u;
  const int q = int(quarters + std::copysign(0.5f, quarters));
  const SinCos r = sinCosQuarterPi((quarters - float(q)) * 1.57079632679489661923f);
  switch (q & 3) {
    case 0:
      return {r.sin, r.cos};
    case 1:
      return {r.cos, -r.sin};
    case 2:
      return {-r.sin, -r.cos};
    default:
      return {-r.cos, r.sin};
  }
}

}  // namespace orator::render
