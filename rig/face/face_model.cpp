#include "face/face_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace orator::rig {
namespace {

std::vector<Shape> skins(const Population& population) {
  std::vector<Shape> result;
  for (const SyntheticPerson& person : population.people) result.push_back(person.skin.positions);
  return result;
}

std::vector<Eigen::VectorXd> coordinatesOf(const Population& population, const FaceSpace& space,
                                           const std::vector<int>& ids) {
  std::vector<Eigen::VectorXd> result;
  for (int id : ids) result.push_back(space.coordinates(population.people[size_t(id)].skin.positions));
  return result;
}

std::vector<int> everyone(const Population& population) {
  std::vector<int> ids;
  for (const SyntheticPerson& person : population.people) ids.push_back(person.id);
  return ids;
}

std::vector<FaceAttributes> labelsOf(const Population& population) {
  std::vector<FaceAttributes> result;
  for (const SyntheticPerson& person : population.people) result.push_back(person.attributes);
  return result;
}

}  // namespace

std::string FaceSpaceIdentity::describe() const {
  return "the synthetic population of seed " + std::to_string(population_seed) + " (" +
         std::to_string(population_size) + " people, " + std::to_string(components) + " components)";
}

FaceModel::FaceModel(std::uint64_t population_seed, int population_size)
    : seed_(population_seed),
      population_(makeSyntheticPopulation(population_seed, population_size)),
      space_(skins(population_)),
      sliders_(coordinatesOf(population_, space_, everyone(population_)), labelsOf(population_)),
      references_(coordinatesOf(population_, space_, population_.referenceIds)) {}

FaceSpaceIdentity FaceModel::identity() const {
  return {seed_, int(population_.people.size()), space_.componentCount()};
}

Eigen::VectorXd FaceModel::personCoordinates(int id) const {
  return space_.coordinates(population_.people.at(size_t(id)).skin.positions);
}

Eigen::VectorXd FaceModel::coordinatesFor(const FaceDesignSpec& design) const {
  const int n = space_.componentCount();
  Eigen::VectorXd start = Eigen::VectorXd::Zero(n);
  if (design.coordinates) {
    if (design.coordinates->size() > n)
      throw std::invalid_argument(std::to_string(design.coordinates->size()) + " coordinates given; Face Space has " +
                                  std::to_string(n) + " components");
    start.head(design.coordinates->size()) = *design.coordinates;
    if (!design.givesAttributes()) return start;
  }
  FaceAttributes target = design.coordinates ? sliders_.predict(start) : FaceAttributes{};
  if (design.sex) target.sex = *design.sex;
  if (design.age) target.age = *design.age;
  if (design.weight) target.weight = *design.weight;
  return sliders_.applyAttributes(start, target);
}

std::optional<FaceModel::CoordinateProblem> FaceModel::checkGivenCoordinates(const Eigen::VectorXd& coordinates) const {
  if (coordinates.size() > space_.componentCount())
    return CoordinateProblem{-1, std::to_string(coordinates.size()) + " coordinates given; Face Space has " +
                                     std::to_string(space_.componentCount()) + " components"};
  for (Eigen::Index k = 0; k < coordinates.size(); ++k) {
    const double sigma = std::sqrt(space_.variance()(k));
    if (!std::isfinite(coordinates(k)) || std::abs(coordinates(k)) > kMaxCoordinateDeviations * sigma) {
      std::ostringstream why;
      why << "coordinate " << k + 1 << " is " << coordinates(k) << " cm, beyond " << kMaxCoordinateDeviations
          << " standard deviations of the population along component " << k + 1 << " (+-"
          << kMaxCoordinateDeviations * sigma << " cm)";
      return CoordinateProblem{k, why.str()};
    }
  }
  return std::nullopt;
}

const FaceModel& defaultFaceModel() {
  static const FaceModel model(kDefaultPopulationSeed, kDefaultPopulationSize);
  return model;
}

}  // namespace orator::rig
