// The H-function against values nobody here computed: Chandrasekhar's own table (Radiative
// Transfer, 1950, table XI: H(1) = 2.9078 for conservative isotropic scattering) and the exact
// moment identities h0 = 2 / (1 + sqrt(1 - omega)) (ch. V, eq. 48) and, for omega = 1,
// h1 = 2 / sqrt(3) (ch. V, eq. 51).
#include <catch2/catch.hpp>
#include <cmath>

#include "materials/chandrasekhar_h.h"

using orator::render::ChandrasekharH;
using orator::render::singleScatteringAlbedoFor;

TEST_CASE("Chandrasekhar's H for conservative scattering matches his table", "[materials][subsurface]") {
  const ChandrasekharH h(1.0);
  CHECK(h(1.0) == Approx(2.9078).margin(1e-4));
  CHECK(h(0.0) == Approx(1.0).margin(1e-12));
  CHECK(h.moment1() == Approx(2 / std::sqrt(3.0)).epsilon(1e-9));
  CHECK(h.sphericalAlbedo() == Approx(1.0).margin(1e-9));
}

TEST_CASE("H's zeroth moment is 2 / (1 + sqrt(1 - omega)) for every albedo", "[materials][subsurface]") {
  for (double omega : {0.1, 0.5, 0.9, 0.99, 0.999}) {
    INFO("omega " << omega);
    CHECK(ChandrasekharH(omega).moment0() == Approx(2 / (1 + std::sqrt(1 - omega))).epsilon(1e-9));
  }
}

TEST_CASE("Reflectances fall with the albedo and the diffuse one lies between the planar ones",
          "[materials][subsurface]") {
  double previous = 1;
  for (double omega : {0.999, 0.99, 0.9, 0.5, 0.1}) {
    const ChandrasekharH h(omega);
    const double diffuse = h.sphericalAlbedo();
    CHECK(diffuse < previous);
    CHECK(h.planarAlbedo(1.0) < diffuse);   // light along the normal goes deepest
    CHECK(h.planarAlbedo(0.05) > diffuse);  // grazing light comes back soonest
    previous = diffuse;
  }
}

TEST_CASE("The single-scattering albedo for a surface albedo inverts the spherical albedo", "[materials][subsurface]") {
  for (double albedo : {0.02, 0.2, 0.45, 0.8, 0.95}) {
    INFO("albedo " << albedo);
    const double omega = singleScatteringAlbedoFor(albedo);
    CHECK(omega > albedo);  // multiple scattering darkens: omega must exceed what the surface shows
    CHECK(ChandrasekharH(omega).sphericalAlbedo() == Approx(albedo).margin(5e-5));
  }
  CHECK(singleScatteringAlbedoFor(0.0) == Approx(0.0).margin(1e-9));
  CHECK(singleScatteringAlbedoFor(1.0) == Approx(1.0).margin(1e-9));
}
