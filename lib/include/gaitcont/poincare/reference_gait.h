// A model's reference gaits: parameter sets at which the gait is known to be found, from
// which the gait finder follows the fixed point to the parameters a user asks for.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitcont/model/step_record.h"  // SectionVector

namespace gaitcont {

struct ReferenceGait {
  std::string name;  // e.g. "Table I"
  // Every numeric parameter and every choice of the model at the reference.
  std::vector<std::pair<std::string, double>> values;
  std::vector<std::pair<std::string, std::string>> choices;
  // Where the reference's fixed-point solve starts; empty: walk from the model's default
  // start at the reference parameters.
  std::optional<SectionVector> guess;
};

}  // namespace gaitcont
