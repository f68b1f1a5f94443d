// A model's parameters as a parameter file (io/parameter_document.h).
#include "gaitcont/io/parameter_document.h"

#include <fmt/format.h>

#include <algorithm>

namespace gaitcont {

std::string ParameterDocumentText(const ReturnMap& map, std::string_view comment) {
  std::string out;
  std::size_t begin = 0;
  while (begin < comment.size()) {
    const std::size_t end = std::min(comment.find('\n', begin), comment.size());
    out += fmt::format("# {}\n", comment.substr(begin, end - begin));
    begin = end + 1;
  }
  out += fmt::format("model: {}\n", map.model_name());
  const auto infos = map.parameter_info();
  std::size_t width = 0;
  for (const auto& i : infos) width = std::max(width, i.name.size());
  for (const auto& i : infos) {
    const std::string value = FormatDouble(map.GetParameter(i.name));
    const std::string unit = i.unit == "-" || i.unit.empty() ? "" : fmt::format(" ({})", i.unit);
    out +=
        fmt::format("{:<{}} {:<22} # {}{}\n", i.name + ":", width + 1, value, i.description, unit);
  }
  for (const auto& c : map.choice_info()) {
    out += fmt::format("{:<{}} {}\n", c.name + ":", width + 1, map.GetChoice(c.name));
  }
  return out;
}

}  // namespace gaitcont
