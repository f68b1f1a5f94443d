// Parameter settings from files and the command line, checked against a model's parameters.
//
// A parameter file is YAML: an optional `model:` key and one key per parameter, e.g.
//   model: torso_biped
//   m: 5.0
//   control: uvpdw
// Unknown keys, wrong types, missing required keys and malformed YAML are errors that name
// the key and the file.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitcont/models.h"

namespace gaitcont {

struct ParameterSettings {
  std::string model;  // the model these settings are for
  std::vector<std::pair<std::string, double>> values;
  std::vector<std::pair<std::string, std::string>> choices;
};

// Reads `path`. `model` names the model the caller expects (empty: take the file's `model`
// key, or the default model); a file naming another model is an error.
ParameterSettings ReadParameterFile(const std::string& path, std::string_view model = {});

// Parses the text of a YAML parameter document (`source` names it in messages).
ParameterSettings ParseParameterDocument(std::string_view text, std::string_view source,
                                         std::string_view model = {});

// Adds `KEY=VALUE` (from --set), or several separated by commas (`a=0.6,b=0.4`), to
// *settings, checked against the model's parameters; a bad one leaves *settings unchanged.
void ParseAssignment(std::string_view text, ParameterSettings* settings);

// Applies the settings to the map (validated as a whole).
void ApplySettings(const ParameterSettings& settings, ReturnMap* map);

// Strict number parsing for command-line fields: the whole text must be a finite number.
// Throws std::invalid_argument "FIELD: 'TEXT' is not a finite number".
double ParseNumber(std::string_view text, std::string_view field);
// A comma-separated list of finite numbers, optionally of a required length (0: any).
std::vector<double> ParseNumberList(std::string_view text, std::string_view field,
                                    std::size_t required_length = 0);

}  // namespace gaitcont
