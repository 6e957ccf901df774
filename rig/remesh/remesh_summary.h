// What `orator face remesh` prints about a fit, before any comparison with ground truth: the
// features used (where each came from, by which cue, how sure), the rough alignment and how
// many vertices were projected.
#pragma once

#include "remesh/remeshing.h"

#include <string>

namespace orator::rig {

std::string formatRemeshSummary(const RemeshResult& result);

}  // namespace orator::rig
