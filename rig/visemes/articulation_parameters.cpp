#include "visemes/articulation_parameters.h"

namespace orator::rig {

std::string_view articulationParameterName(ArticulationParameter parameter) {
  switch (parameter) {
    case ArticulationParameter::jaw_opening:
      return "jaw_opening";
    case ArticulationParameter::lip_rounding:
      return "lip_rounding";
    case ArticulationParameter::lip_spreading:
      return "lip_spreading";
    case ArticulationParameter::lip_closure:
      return "lip_closure";
    case ArticulationParameter::lower_lip_tuck:
      return "lower_lip_tuck";
    case ArticulationParameter::upper_lip_raise:
      return "upper_lip_raise";
  }
  return "";
}

std::optional<ArticulationParameter> articulationParameterFromName(std::string_view name) {
  for (int p = 0; p < kArticulationParameterCount; ++p)
    if (articulationParameterName(ArticulationParameter(p)) == name) return ArticulationParameter(p);
  return std::nullopt;
}

}  // namespace orator::rig
