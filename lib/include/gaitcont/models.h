// The registry of hybrid models by name: their descriptions, parameters and return maps. The
// built-in models are registered on first use (lib/src/models.cc); plugins add theirs
// (plugin.h, register_model.h). ListModels, FindModel and MakeReturnMap ask the process's
// registry.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "gaitcont/model/parameter.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont {

struct ModelInfo {
  std::string name;
  std::string description;
  std::string section;  // what the section coordinates are
  std::vector<std::string> section_names;
  std::vector<ParameterInfo> parameters;
  std::vector<ChoiceInfo> choices;
  MonitorInfo monitor;                           // the monitor's name, unit and threshold
  std::vector<StepOutcome> failures;             // the outcomes of its failure functions
  std::vector<DesignVariable> design_variables;  // what the optimiser varies by default
  std::string origin = "built-in";  // "built-in", or the path of the plugin that added it
};

// Makes a model's return map at its default parameters.
using ReturnMapFactory = std::function<std::unique_ptr<ReturnMap>()>;

// Models by name, in the order they were added. Thread-safe.
class ModelRegistry {
 public:
  ModelRegistry() = default;
  ModelRegistry(const ModelRegistry&) = delete;
  ModelRegistry& operator=(const ModelRegistry&) = delete;

  // Adds a model; throws std::invalid_argument when the name is empty or already taken.
  void Add(ModelInfo info, ReturnMapFactory make);
  // Adds every model of `other` (their origin set to `origin` when not empty), all or none:
  // throws std::invalid_argument, adding nothing, when a name is taken. Empties `other`.
  void Merge(ModelRegistry& other, const std::string& origin);

  bool Contains(std::string_view name) const;
  std::vector<ModelInfo> List() const;
  std::vector<std::string> Names() const;
  // Both throw std::invalid_argument naming the known models for an unknown name.
  ModelInfo Find(std::string_view name) const;
  std::unique_ptr<ReturnMap> Make(std::string_view name) const;

 private:
  struct Entry {
    ModelInfo info;
    ReturnMapFactory make;
  };
  [[noreturn]] void Unknown(std::string_view name) const;  // mutex_ held

  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

// The process's registry, with the built-in models.
ModelRegistry& Models();

inline constexpr std::string_view kDefaultModel = "torso_biped";

std::vector<ModelInfo> ListModels();
// Throws std::invalid_argument naming the known models for an unknown name.
ModelInfo FindModel(std::string_view name);
// The model's return map at its default parameters; throws std::invalid_argument naming the
// known models for an unknown name.
std::unique_ptr<ReturnMap> MakeReturnMap(std::string_view model);

}  // namespace gaitcont
