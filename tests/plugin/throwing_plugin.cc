// A plugin whose registration adds one model, then a second under a taken name: loading it
// must fail and add neither (all or none). Its factories are never called.
#include "gaitcont/register_model.h"

namespace {

gaitcont::ModelInfo Named(const char* name) {
  gaitcont::ModelInfo info;
  info.name = name;
  info.description = "a model the registry must not keep";
  return info;
}

}  // namespace

GAITCONT_PLUGIN(registry) {
  auto none = []() -> std::unique_ptr<gaitcont::ReturnMap> { return nullptr; };
  registry.Add(Named("fresh_model"), none);
  registry.Add(Named("torso_biped"), none);
}
