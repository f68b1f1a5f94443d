// A parameter a model proposes for design optimisation, with the bounds a search starts from.
#pragma once

#include <string_view>

namespace gaitcont {

struct DesignVariable {
  std::string_view name;  // one of the model's numeric parameters
  double lower = 0.0;     // bounds inside the parameter's admissible range, lower < upper
  double upper = 0.0;
};

}  // namespace gaitcont
