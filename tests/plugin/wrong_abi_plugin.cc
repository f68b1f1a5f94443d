// A plugin that says it was built against other gaitcont headers: refused before its
// registration function is called (which would abort the test if it were).
#include <cstdlib>

namespace gaitcont {
class ModelRegistry;
}

extern "C" __attribute__((visibility("default"))) const char* gaitcont_plugin_abi() {
  return "gaitcont 0.1 plugin-interface 0 gxx-abi 0 cxx11-abi 0";
}
extern "C" __attribute__((visibility("default"))) void gaitcont_register_models(
    gaitcont::ModelRegistry&) {
  std::abort();
}
