#include "gaitcont/models.h"

#include <fmt/format.h>

#include <stdexcept>

#include "gaitcont/model/kneed_walker.h"
#include "gaitcont/model/rimless_wheel.h"
#include "gaitcont/model/simplest_walker.h"
#include "gaitcont/model/torso_biped_model.h"
#include "gaitcont/poincare/model_return_map.h"

namespace gaitcont {

namespace {

template <class M>
ModelInfo InfoOf(std::string description) {
  return {M::kName, std::move(description), M::SectionDescription(), M::SectionNames(),
          M::Params::Info(), M::Params::Choices()};
}

}  // namespace

std::vector<ModelInfo> ListModels() {
  return {
      InfoOf<TorsoBiped>("planar biped with semicircular feet and a torso on a bisecting hip "
                         "mechanism, UVPDW control [UVPDW] (the seed model)"),
      InfoOf<RimlessWheel>("rimless spoked wheel rolling down a slope, point mass at the hub "
                           "or hub inertia m r^2 [Tedrake, The Rimless Wheel; McGeer 1990]"),
      InfoOf<SimplestWalker>("simplest walking model: point-mass hip, massless legs and feet, "
                             "nondimensional (tau = t sqrt(g/l)) [Garcia et al. 1998]"),
      InfoOf<KneedWalker>("passive walker with knees, point feet: free-knee swing, knee strike, "
                          "locked-knee swing, heel strike [McGeer 1990; Hsu Chen 2007]"),
  };
}

namespace {

[[noreturn]] void UnknownModel(std::string_view model) {
  std::string known;
  for (const auto& m : ListModels()) known += (known.empty() ? "" : ", ") + m.name;
  throw std::invalid_argument(
      fmt::format("unknown model '{}': known models are {}", model, known));
}

}  // namespace

ModelInfo FindModel(std::string_view name) {
  for (auto& m : ListModels()) {
    if (m.name == name) return m;
  }
  UnknownModel(name);
}

std::unique_ptr<ReturnMap> MakeReturnMap(std::string_view model) {
  if (model == TorsoBiped::kName) {
    return std::make_unique<ModelReturnMap<TorsoBiped>>(TorsoBipedParams{});
  }
  if (model == RimlessWheel::kName) {
    return std::make_unique<ModelReturnMap<RimlessWheel>>(RimlessWheelParams{});
  }
  if (model == SimplestWalker::kName) {
    return std::make_unique<ModelReturnMap<SimplestWalker>>(SimplestWalkerParams{});
  }
  if (model == KneedWalker::kName) {
    return std::make_unique<ModelReturnMap<KneedWalker>>(KneedWalkerParams{});
  }
  UnknownModel(model);
}

}  // namespace gaitcont
