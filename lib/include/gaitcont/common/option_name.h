// An options check's reason ("max_step = -1 is out of range: ...") with the name the user
// gave the field in front ("--max-step: max_step = -1 ...", or a Python keyword), from
// (field, name) pairs; the reason as it is when no field leads it. The command line and the
// Python module share it, each with its own names.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gaitcont {

inline std::string NameOption(const std::string& why,
                              const std::vector<std::pair<std::string, std::string>>& names) {
  const std::string lead = why.substr(0, why.find_first_of(" :"));
  for (const auto& [field, name] : names) {
    if (lead == field) return name + ": " + why;
  }
  return why;
}

}  // namespace gaitcont
