// Registering a hybrid model by name: RegisterModel<M>(registry, description) for the
// built-in models and for plugins, and GAITCONT_PLUGIN, the one entry point of a model plugin
// (docs/plugins.md):
//
//   #include <gaitcont/register_model.h>
//   GAITCONT_PLUGIN(registry) {
//     gaitcont::RegisterModel<MyWalker>(registry, "my walker, one line");
//   }
//
// built as a shared library (CMake: add_library(my_walker MODULE ...) linking
// gaitcont::gaitcont) and loaded with `gaitcont --plugin libmy_walker.so ...` or
// gaitcont.load_plugin(path). The macro defines two C functions: gaitcont_plugin_abi(),
// which the loader compares with its own GAITCONT_PLUGIN_ABI before anything else, and
// gaitcont_register_models(registry).
#pragma once

#include <fmt/format.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "gaitcont/model/hybrid_model.h"
#include "gaitcont/models.h"
#include "gaitcont/poincare/model_return_map.h"
#include "gaitcont/version.h"

// Bumped when ModelRegistry, ModelInfo, ReturnMap, the records a ReturnMap returns
// (StepRecord) or takes (IntegratorOptions, StepExtras) or the entry point change in a way
// that an older plugin cannot follow. A plugin is loaded only when its string equals the
// host's: the same plugin interface, the same gaitcont major.minor, the same C++ ABI (a
// std::string or a std::function crosses the boundary), and the same sizes of the types that
// cross it (PluginLayout below), which a member added without a bump still changes.
#define GAITCONT_PLUGIN_INTERFACE 4
#define GAITCONT_PLUGIN_STRINGIFY_(x) #x
#define GAITCONT_PLUGIN_STRINGIFY(x) GAITCONT_PLUGIN_STRINGIFY_(x)
#define GAITCONT_PLUGIN_ABI \
  "gaitcont " GAITCONT_PLUGIN_STRINGIFY(GAITCONT_VERSION_MAJOR) "." GAITCONT_PLUGIN_STRINGIFY( \
      GAITCONT_VERSION_MINOR) " plugin-interface " GAITCONT_PLUGIN_STRINGIFY(                  \
      GAITCONT_PLUGIN_INTERFACE) " gxx-abi " GAITCONT_PLUGIN_STRINGIFY(__GXX_ABI_VERSION)   \
      " cxx11-abi " GAITCONT_PLUGIN_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)

#define GAITCONT_PLUGIN_EXPORT __attribute__((visibility("default")))

// The entry point of a plugin; the body that follows registers its models into `registry`.
#define GAITCONT_PLUGIN(registry)                                         \
  extern "C" GAITCONT_PLUGIN_EXPORT const char* gaitcont_plugin_abi() {   \
    static const std::string abi = ::gaitcont::internal::PluginAbiText(); \
    return abi.c_str();                                                   \
  }                                                                       \
  extern "C" GAITCONT_PLUGIN_EXPORT void gaitcont_register_models(        \
      ::gaitcont::ModelRegistry& registry)

namespace gaitcont {

namespace internal {

// The sizes of the types a plugin and its host pass each other, in the headers it is
// compiled with.
inline std::string PluginLayout() {
  return "layout " + std::to_string(sizeof(ModelInfo)) + "." + std::to_string(sizeof(StepRecord)) +
         "." + std::to_string(sizeof(IntegratorOptions)) + "." +
         std::to_string(sizeof(StepExtras)) + "." + std::to_string(sizeof(StepFigures)) + "." +
         std::to_string(sizeof(SectionVector)) + "." + std::to_string(sizeof(StateVector));
}

// What gaitcont_plugin_abi() returns, and what the host requires of it.
inline std::string PluginAbiText() { return GAITCONT_PLUGIN_ABI " " + PluginLayout(); }

}  // namespace internal

// The ModelInfo of a hybrid model M (model/hybrid_model.h) whose Params offer Info() and
// Choices(). Throws std::invalid_argument when its names do not match its dimensions (one
// section name per section coordinate, one trajectory column per value of a trajectory row)
// or its parameters' stated defaults are not those of Params{}.
template <HybridModel M>
ModelInfo InfoOf(std::string description) {
  auto refuse = [](const std::string& why) {
    throw std::invalid_argument(fmt::format("model {}: {}", M::kName, why));
  };
  std::vector<std::string> names = M::SectionNames();
  if (names.size() != static_cast<std::size_t>(M::kSectionDim)) {
    refuse(fmt::format("SectionNames() has {} names; kSectionDim is {}", names.size(),
                       M::kSectionDim));
  }
  const typename M::Params defaults{};
  for (const ParameterInfo& p : M::Params::Info()) {
    if (!(defaults.Get(p.name) == p.default_value)) {
      refuse(fmt::format("parameter {}: Info() states the default {}, Params{{}} has {}", p.name,
                         p.default_value, defaults.Get(p.name)));
    }
  }
  const M model{defaults};
  const std::size_t columns = M::TrajectoryColumns().size();
  const std::size_t values = model.TrajectoryRow(model.Embed(model.DefaultStart()), 0.0).size();
  if (columns != values) {
    refuse(fmt::format("TrajectoryColumns() has {} names; TrajectoryRow() returns {} values",
                       columns, values));
  }
  ModelInfo info;
  info.name = M::kName;
  info.description = std::move(description);
  info.section = M::SectionDescription();
  info.section_names = std::move(names);
  info.parameters = M::Params::Info();
  info.choices = M::Params::Choices();
  info.monitor = MonitorOf<M>();
  for (int k = 0; k < M::kNumFailures; ++k) info.failures.push_back(model.FailureOutcome(k));
  info.design_variables = DesignVariablesOf<M>();
  return info;
}

// Adds M by its kName; its return map is ModelReturnMap<M> at default Params. Throws
// std::invalid_argument when the name is taken.
template <HybridModel M>
void RegisterModel(ModelRegistry& registry, std::string description) {
  registry.Add(InfoOf<M>(std::move(description)), []() -> std::unique_ptr<ReturnMap> {
    return std::make_unique<ModelReturnMap<M>>(typename M::Params{});
  });
}

// Adds M to the process's registry (Models()).
template <HybridModel M>
void RegisterModel(std::string description) {
  RegisterModel<M>(Models(), std::move(description));
}

}  // namespace gaitcont
