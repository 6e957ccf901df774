// The parameters of the articulatory ground-truth model that drives the synthetic speech
// capture (§V-A; docs/viseme-space.md, "Capture corpus (synthetic)"). Each is a dimensionless
// amount, 0 at the neutral face and about 1 at a full, typical articulation; each has its own
// deformation of the face (articulation_model.h) and its own viseme targets
// (articulation_targets.h).
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace orator::rig {

enum class ArticulationParameter {
  jaw_opening,      // the jaw turns open: about 15 mm at the incisors at 1 (vowel /ɑ/)
  lip_rounding,     // the corners draw in and the lips protrude (/u/, /w/)
  lip_spreading,    // the corners draw out, up and back (/i/)
  lip_closure,      // the lips meet and press (/p b m/); 1 is full contact
  lower_lip_tuck,   // the lower lip rises and draws back under the upper incisors (/f v/)
  upper_lip_raise,  // the upper lip lifts and flares (/ʃ ʒ/, /θ ð/)
};
inline constexpr int kArticulationParameterCount = 6;

// Values indexed by int(ArticulationParameter).
using Articulation = std::array<double, kArticulationParameterCount>;

inline constexpr Articulation kNeutralArticulation{};

// "jaw_opening", ...: the names used in files and reports.
std::string_view articulationParameterName(ArticulationParameter parameter);
std::optional<ArticulationParameter> articulationParameterFromName(std::string_view name);

}  // namespace orator::rig
