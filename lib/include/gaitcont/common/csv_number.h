// A number as the tool's CSV files write it.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace gaitcont {

// The shortest text that reads back to the same double; no text for no value (NaN, inf).
inline std::string CsvNumber(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string();
}

}  // namespace gaitcont
