// Fuzzes the `--set KEY=VALUE` parser (io/parameter_settings.h): each input line is one
// assignment; the accumulated settings are applied to the seed model.
#include <stdexcept>
#include <string_view>

#include "fuzz_targets.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/models.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  gaitcont::ParameterSettings s;
  s.model = std::string(gaitcont::kDefaultModel);
  try {
    while (!text.empty()) {
      const std::size_t nl = text.find('\n');
      gaitcont::ParseAssignment(text.substr(0, nl), &s);
      text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    }
    auto map = gaitcont::MakeReturnMap(s.model);
    gaitcont::ApplySettings(s, map.get());
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
