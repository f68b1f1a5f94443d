// A model's parameters written as a parameter file (the YAML that io/parameter_settings.h
// reads and `--params` takes): `model:`, then one `key: value` per parameter with its unit
// and description as a comment, then the choices. Numbers are written in the shortest form
// that reads back to the same double, so that reading the file gives the same map.
#pragma once

#include <string>
#include <string_view>

#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

// The document of `map`'s current parameters; `comment` (optional, one or more lines) heads
// it as YAML comments.
std::string ParameterDocumentText(const ReturnMap& map, std::string_view comment = {});

}  // namespace gaitcont
