#pragma once
// The Face Space the CLI designs, projects and renders faces in (§IV-A, §IV-C): the PCA of a
// synthetic population (rig/face/population.h) of a given seed and size, its attribute sliders
// and its ten reference faces. The default one (seed 1, 48 people) is the Face Space of
// designFace and of every shot.
#include <cstdint>
#include <optional>
#include <string>

#include "face/attribute_sliders.h"
#include "face/face_space.h"
#include "face/population.h"
#include "face/reference_projection.h"
#include "face/face_design_spec.h"

namespace orator::rig {

inline constexpr std::uint64_t kDefaultPopulationSeed = 1;
inline constexpr int kDefaultPopulationSize = 48;

// What a face file records so that it is never read against another Face Space.
struct FaceSpaceIdentity {
  std::uint64_t population_seed = kDefaultPopulationSeed;
  int population_size = kDefaultPopulationSize;
  int components = 0;

  bool operator==(const FaceSpaceIdentity& o) const {
    return population_seed == o.population_seed && population_size == o.population_size && components == o.components;
  }
  // "the synthetic population of seed 1 (48 people, 47 components)"
  std::string describe() const;
};

class FaceModel {
 public:
  // size >= kReferenceFaceCount.
  FaceModel(std::uint64_t population_seed, int population_size);

  const Population& population() const { return population_; }
  const FaceSpace& space() const { return space_; }
  const AttributeSliders& sliders() const { return sliders_; }
  const std::vector<int>& referenceIds() const { return population_.referenceIds; }
  FaceSpaceIdentity identity() const;

  Eigen::VectorXd personCoordinates(int id) const;
  // The coordinates `design` asks for (face_design_spec.h). Throws std::invalid_argument when
  // it gives more coordinates than there are components.
  Eigen::VectorXd coordinatesFor(const FaceDesignSpec& design) const;
  // Eq. 1: the weights of the reference faces, in the order of referenceIds().
  ReferenceProjection project(const Eigen::VectorXd& coordinates) const {
    return references_.project(coordinates);
  }

  // Coordinates a user gives (a shot, --coordinates): at most one per component, each within
  // kMaxCoordinateDeviations of the average face. The first problem, or nothing.
  struct CoordinateProblem {
    Eigen::Index index = -1;  // the offending coordinate (0-based); -1: too many coordinates
    std::string message;      // counts components from 1, as users do
  };
  std::optional<CoordinateProblem> checkGivenCoordinates(const Eigen::VectorXd& coordinates) const;

 private:
  std::uint64_t seed_;
  // Declared, hence built, in this order: each member uses the ones before.
  Population population_;
  FaceSpace space_;
  AttributeSliders sliders_;
  ReferenceFaces references_;
};

// The default Face Space, learned once per process.
const FaceModel& defaultFaceModel();

}  // namespace orator::rig
