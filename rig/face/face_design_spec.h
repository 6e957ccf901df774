#pragma once
// How a face is asked for in Face Space (§IV-A), by the shot's `character.face` or by
// `orator face design`: a starting point and the attribute sliders.
#include <Eigen/Core>
#include <optional>

namespace orator::rig {

// Start at `coordinates` (fewer than the component count are the leading components; none: the
// average face), then move along the attribute sliders to every attribute given. Starting at
// the average face, the sliders always move, to FaceAttributes' defaults for the
// attributes not given (so `{sex: 1}` is designFace({1, 40, 0.5})); starting at given
// coordinates, an attribute not given keeps the value the starting face is predicted to have.
struct FaceDesignSpec {
  std::optional<Eigen::VectorXd> coordinates;  // cm
  std::optional<float> sex, age, weight;       // 0 female … 1 male; years; 0 lean … 1 heavy

  bool givesAttributes() const { return sex || age || weight; }
};

// The attribute ranges of the synthetic population (rig/face/population.h), which the sliders
// were fitted over; outside them the sliders extrapolate.
inline constexpr float kMinAge = 18, kMaxAge = 80;

// A given coordinate further than this many of the population's standard deviations from the
// average face is refused as a likely typo: the population's own faces lie within about 3.
inline constexpr double kMaxCoordinateDeviations = 5;

}  // namespace orator::rig
