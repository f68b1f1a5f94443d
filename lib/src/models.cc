// The model registry (models.h) and the built-in models registered into it.
#include "gaitcont/models.h"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "gaitcont/model/kneed_walker.h"
#include "gaitcont/model/rimless_wheel.h"
#include "gaitcont/model/simplest_walker.h"
#include "gaitcont/model/torso_biped_model.h"
#include "gaitcont/register_model.h"

namespace gaitcont {

namespace {

void RegisterBuiltInModels(ModelRegistry& r) {
  RegisterModel<TorsoBiped>(r,
                            "planar biped with semicircular feet and a torso on a bisecting "
                            "hip mechanism, UVPDW control [UVPDW] (the seed model)");
  RegisterModel<RimlessWheel>(r,
                              "rimless spoked wheel rolling down a slope, point mass at the "
                              "hub or hub inertia m r^2 [Tedrake, The Rimless Wheel; McGeer "
                              "1990]");
  RegisterModel<SimplestWalker>(r,
                                "simplest walking model: point-mass hip, massless legs and "
                                "feet, nondimensional (tau = t sqrt(g/l)) [Garcia et al. 1998]");
  RegisterModel<KneedWalker>(r,
                             "passive walker with knees, point feet: free-knee swing, knee "
                             "strike, locked-knee swing, heel strike [McGeer 1990; Hsu Chen "
                             "2007]");
}

}  // namespace

void ModelRegistry::Add(ModelInfo info, ReturnMapFactory make) {
  if (info.name.empty()) throw std::invalid_argument("model name must not be empty");
  if (!make) {
    throw std::invalid_argument(fmt::format("model '{}' has no return map factory", info.name));
  }
  std::lock_guard lock(mutex_);
  for (const auto& e : entries_) {
    if (e.info.name == info.name) {
      throw std::invalid_argument(
          fmt::format("model '{}' is already registered ({})", info.name, e.info.origin));
    }
  }
  entries_.push_back({std::move(info), std::move(make)});
}

void ModelRegistry::Merge(ModelRegistry& other, const std::string& origin) {
  if (&other == this) return;
  std::scoped_lock lock(mutex_, other.mutex_);
  for (std::size_t i = 0; i < other.entries_.size(); ++i) {
    const std::string& name = other.entries_[i].info.name;
    for (const auto& e : entries_) {
      if (e.info.name == name) {
        throw std::invalid_argument(
            fmt::format("model '{}' is already registered ({})", name, e.info.origin));
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (other.entries_[j].info.name == name) {
        throw std::invalid_argument(fmt::format("model '{}' is registered twice", name));
      }
    }
  }
  for (auto& e : other.entries_) {
    if (!origin.empty()) e.info.origin = origin;
    entries_.push_back(std::move(e));
  }
  other.entries_.clear();
}

bool ModelRegistry::Contains(std::string_view name) const {
  std::lock_guard lock(mutex_);
  for (const auto& e : entries_) {
    if (e.info.name == name) return true;
  }
  return false;
}

std::vector<ModelInfo> ModelRegistry::List() const {
  std::lock_guard lock(mutex_);
  std::vector<ModelInfo> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.info);
  return out;
}

std::vector<std::string> ModelRegistry::Names() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.info.name);
  return out;
}

void ModelRegistry::Unknown(std::string_view name) const {
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.info.name;
  if (known.empty()) known = "none";
  throw std::invalid_argument(fmt::format("unknown model '{}': known models are {}", name, known));
}

ModelInfo ModelRegistry::Find(std::string_view name) const {
  std::lock_guard lock(mutex_);
  for (const auto& e : entries_) {
    if (e.info.name == name) return e.info;
  }
  Unknown(name);
}

std::unique_ptr<ReturnMap> ModelRegistry::Make(std::string_view name) const {
  ReturnMapFactory make;
  {
    std::lock_guard lock(mutex_);
    for (const auto& e : entries_) {
      if (e.info.name == name) make = e.make;
    }
    if (!make) Unknown(name);
  }
  return make();
}

ModelRegistry& Models() {
  static ModelRegistry* const registry = [] {
    auto* r = new ModelRegistry;  // never destroyed: plugins' factories may outlive statics
    RegisterBuiltInModels(*r);
    return r;
  }();
  return *registry;
}

std::vector<ModelInfo> ListModels() { return Models().List(); }

ModelInfo FindModel(std::string_view name) { return Models().Find(name); }

std::unique_ptr<ReturnMap> MakeReturnMap(std::string_view model) { return Models().Make(model); }

}  // namespace gaitcont
