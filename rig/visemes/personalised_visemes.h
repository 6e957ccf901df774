// §V-C: the visemes of a face whose speech was never captured, "composed out of those of the
// reference persons' visemes, using the same linear combination as that of the approximation by
// mixing the reference faces in Face Space": with the weights w of eq. 1
// (face/reference_projection.h), each viseme's point and ellipsoid (viseme_statistics.h) are
// combined from the reference persons' same viseme.
//
// Weights. Eq. 1's weights are unconstrained: they need not sum to 1, nor be positive. Used as
// they are, Σ wᵢ μᵢ would scale every viseme by about Σ wᵢ, and the mean face (Face Space
// coordinates 0, hence w = 0) would get every viseme at the origin of Viseme Space, the mean
// deformation: a face that does not articulate. Face Space coordinates are offsets from the mean
// face, so the combination is read the same way for the visemes: the face's viseme is the
// reference average plus the weighted offsets of the references from it,
//   μ = μ̄ + Σ wᵢ (μᵢ − μ̄) = Σ aᵢ μᵢ,   aᵢ = wᵢ + (1 − Σ w) / n,   μ̄ = (1/n) Σ μᵢ,
// an affine combination (Σ aᵢ = 1; visemeWeights()). Where Σ w = 1 it is exactly the paper's
// Σ wᵢ μᵢ; a reference face (w = e_k) gets exactly person k's visemes, a 50/50 mix the 50/50 mix
// of the points, and the mean face the reference average. Negative aᵢ extrapolate the point
// past the references, as eq. 1 extrapolates the face.
//
// Ellipsoids. The covariance is the convex combination Σ |aᵢ| Σᵢ / Σ |aᵢ|: always a valid
// (positive semi-definite) covariance, person k's own for e_k and the 50/50 mix of the two for
// a 50/50 face. It is not the weighted sum of independent variables (Σ aᵢ² Σᵢ, which would
// shrink a mixed face's ellipsoid), nor the moment-matched mixture (which would add the spread
// between the references' points): the new face is one speaker, whose viseme is the combination,
// and the spread between the references' points is physiognomy, not that speaker's uncertainty.
// A subtracted reference (aᵢ < 0) still adds its spread: uncertainties do not cancel. A
// reference with fewer than two instances of the viseme has no known ellipsoid and is left out
// of it (the others' |aᵢ| renormalised); with none left the covariance is zero.
#pragma once

#include "visemes/viseme_statistics.h"

#include <Eigen/Core>
#include <vector>

namespace orator::rig {

// a = w + (1 − Σ w) / n: eq. 1's weights completed to an affine combination.
Eigen::VectorXd visemeWeights(const Eigen::VectorXd& faceWeights);

// `faceWeights`: eq. 1's wᵢ, one per reference, in the order of `references`. Throws
// std::invalid_argument for a count mismatch, non-finite weights, or references whose tables
// differ in dimension.
VisemeTable personalisedVisemes(const std::vector<PersonVisemes>& references, const Eigen::VectorXd& faceWeights);

}  // namespace orator::rig
