// §III-B rough alignment: the piecewise constant vertical stretch over the four bands.
#include "remesh/vertical_stretch.h"

#include <catch2/catch.hpp>
#include <stdexcept>

using namespace orator::rig;

namespace {
const FaceBands kTemplate{11.4f, 2.2f, 0.f, -4.7f, -9.7f};
const FaceBands kFound{11.9f, 2.0f, 0.3f, -4.1f, -9.2f};
}  // namespace

TEST_CASE("the band boundaries map exactly onto the found ones") {
  const VerticalStretch stretch(kTemplate, kFound);
  const auto from = kTemplate.heights(), to = kFound.heights();
  for (size_t k = 0; k < from.size(); ++k) CHECK(stretch.apply(from[k]) == Approx(to[k]).margin(1e-6));
}

TEST_CASE("within a band the stretch is constant; above the crown and below the chin it is 1") {
  const VerticalStretch stretch(kTemplate, kFound);
  const auto from = kTemplate.heights(), to = kFound.heights();
  for (int band = 0; band < 4; ++band) {
    const float expected = (to[size_t(band)] - to[size_t(band) + 1]) / (from[size_t(band)] - from[size_t(band) + 1]);
    CHECK(stretch.stretch(band) == Approx(expected));
    const float a = from[size_t(band) + 1] + 0.2f * (from[size_t(band)] - from[size_t(band) + 1]);
    const float b = from[size_t(band) + 1] + 0.7f * (from[size_t(band)] - from[size_t(band) + 1]);
    CHECK((stretch.apply(b) - stretch.apply(a)) / (b - a) == Approx(expected));
  }
  CHECK(stretch.apply(14.f) - stretch.apply(12.f) == Approx(2.f));
  CHECK(stretch.apply(-15.f) - stretch.apply(-17.f) == Approx(2.f));
}

TEST_CASE("the stretch is continuous and increasing") {
  const VerticalStretch stretch(kTemplate, kFound);
  float previous = stretch.apply(-20);
  for (float y = -19.99f; y < 15; y += 0.01f) {
    const float value = stretch.apply(y);
    CHECK(value > previous);
    CHECK(value - previous < 0.02f);
    previous = value;
  }
}

TEST_CASE("the identity stretch leaves heights alone, and disordered bands are refused") {
  CHECK(VerticalStretch().apply(3.25f) == 3.25f);
  CHECK(VerticalStretch(kTemplate, kTemplate).apply(-6.5f) == Approx(-6.5f));
  FaceBands swapped = kFound;
  std::swap(swapped.eyes, swapped.noseBase);
  CHECK_THROWS_AS(VerticalStretch(kTemplate, swapped), std::invalid_argument);
}
