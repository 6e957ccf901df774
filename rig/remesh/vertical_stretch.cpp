#include "remesh/vertical_stretch.h"

#include <stdexcept>

namespace orator::rig {

bool FaceBands::ordered() const {
  const std::array<float, 5> h = heights();
  for (int k = 0; k + 1 < 5; ++k)
    if (!(h[k] > h[k + 1])) return false;
  return true;
}

VerticalStretch::VerticalStretch(const FaceBands& from, const FaceBands& to)
    : from_(from.heights()), to_(to.heights()) {
  if (!from.ordered() || !to.ordered())
    throw std::invalid_argument("face bands must run crown > brows > eyes > nose base > chin");
  for (int k = 0; k < 4; ++k) stretch_[k] = (to_[k] - to_[k + 1]) / (from_[k] - from_[k + 1]);
}

float VerticalStretch::apply(float y) const {
  if (y >= from_[0]) return to_[0] + (y - from_[0]);
  for (int k = 0; k < 4; ++k)
    if (y >= from_[k + 1]) return to_[k + 1] + stretch_[k] * (y - from_[k + 1]);
  return to_[4] + (y - from_[4]);
}

}  // namespace orator::rig
