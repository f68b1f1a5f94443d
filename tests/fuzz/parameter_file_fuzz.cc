// Fuzzes the YAML parameter-file parser (io/parameter_settings.h) and the validation of what
// it returns on each model.
#include <stdexcept>
#include <string_view>

#include "fuzz_targets.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/models.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const gaitcont::ParameterSettings s = gaitcont::ParseParameterDocument(text, "fuzz.yaml");
    auto map = gaitcont::MakeReturnMap(s.model);
    gaitcont::ApplySettings(s, map.get());
  } catch (const std::invalid_argument&) {
    // Refused with a message: the expected outcome for bad input.
  }
  return 0;
}
