// §III-B, rough alignment: "a piecewise constant vertical stretch for the part above the
// eyebrows, between eyebrows and eyes, between eyes and the base of the nose, and from there to
// the chin". A continuous, piecewise-linear map of heights whose slope is constant within each
// band, taking the template's band boundaries exactly onto the scanned face's. Above the top
// boundary (the crown) and below the chin the slope is 1.
#pragma once

#include <array>

namespace orator::rig {

// Band boundaries, heights in cm from top to bottom; each strictly below the one before.
struct FaceBands {
  float crown = 0;     // the top of the band above the brows
  float brows = 0;     // the brow line (the tops of the brows, 4.3 / 4.4)
  float eyes = 0;      // the pupils (3.5 / 3.6)
  float noseBase = 0;  // the subnasale (9.15)
  float chin = 0;      // the bottom of the chin (2.1)

  std::array<float, 5> heights() const { return {crown, brows, eyes, noseBase, chin}; }
  bool ordered() const;
};

class VerticalStretch {
 public:
  VerticalStretch() = default;  // the identity
  // Throws std::invalid_argument if either set of boundaries is not ordered.
  VerticalStretch(const FaceBands& from, const FaceBands& to);

  float apply(float y) const;
  // The slope in band k: 0 above the brows, 1 brows to eyes, 2 eyes to nose base, 3 to the chin.
  float stretch(int band) const { return stretch_[band]; }

 private:
  std::array<float, 5> from_{4, 3, 2, 1, 0}, to_{4, 3, 2, 1, 0};
  std::array<float, 4> stretch_{1, 1, 1, 1};
};

}  // namespace orator::rig
