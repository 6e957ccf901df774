#pragma once
// Chandrasekhar's H-function of a semi-infinite, isotropically scattering medium with an
// index-matched boundary, and the reflectances that follow from it exactly (S. Chandrasekhar
// 1950, "Radiative Transfer", ch. V §37-40 and ch. VI §47): the one closed-form answer that the
// random walk of subsurface scattering can be checked against, and the mapping from a surface's
// albedo to its medium's single-scattering albedo (materials/subsurface_material.h).
//
// H solves the form of the integral equation that converges for every albedo (ch. V, eq. 39)
//     1 / H(mu) = sqrt(1 - omega) + (omega / 2) ∫0^1 mu' H(mu') / (mu + mu') dmu',
// here by fixed-point iteration on Gauss-Legendre nodes (Nyström's method), H at any other mu
// following from the same quadrature. The reflectances, for single-scattering albedo omega:
//     planar albedo     R(mu0) = 1 - sqrt(1 - omega) H(mu0)        light arriving at cos mu0
//     spherical albedo  R_d    = 1 - 2 sqrt(1 - omega) ∫0^1 H mu dmu   diffuse (cosine) light
#include <vector>

namespace orator::render {

class ChandrasekharH {
 public:
  // omega in [0, 1]. Converges to 1e-12 on kNodes nodes; about 0.5 ms.
  explicit ChandrasekharH(double omega);

  double operator()(double mu) const;
  // The moments ∫0^1 H mu^n dmu, n = 0 and 1.
  double moment0() const;
  double moment1() const;

  double planarAlbedo(double mu0) const;
  double sphericalAlbedo() const;

  static constexpr int kNodes = 48;

 private:
  double omega_;
  std::vector<double> nodes_, weights_, h_;
};

}  // namespace orator::render

namespace orator::render {

// The single-scattering albedo omega whose spherical albedo is `albedo` (clamped to [0, 1]):
// sphericalAlbedo inverted, from a table over sqrt(1 - omega) built once per process (257 solves,
// about 0.15 s), interpolated linearly (error below 1e-5) and inverted by a linear search of the table.
double singleScatteringAlbedoFor(double albedo);

}  // namespace orator::render
