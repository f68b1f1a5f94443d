// Loading model plugins (plugin.h): dlopen, the ABI check, the entry point, and the plugin's
// models merged into the registry all or none.
#include "gaitcont/plugin.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>

#include "gaitcont/register_model.h"

namespace gaitcont {

namespace {

using AbiFunction = const char* (*)();
using RegisterFunction = void (*)(ModelRegistry&);

std::string DlError() {
  const char* e = ::dlerror();
  return e != nullptr ? e : "no reason given";
}

// The handles of the plugins loaded into each registry, so that loading a file twice is a
// no-op. Plugins are never unloaded: their code backs the registry's factories.
std::mutex loaded_mutex;
std::set<std::pair<const ModelRegistry*, void*>>& Loaded() {
  static auto* loaded = new std::set<std::pair<const ModelRegistry*, void*>>;
  return *loaded;
}

}  // namespace

const char* PluginAbi() {
  static const std::string abi = internal::PluginAbiText();
  return abi.c_str();
}

std::vector<std::string> LoadPlugin(const std::string& path, ModelRegistry& registry) {
  if (path.empty()) throw std::invalid_argument("plugin: the path must not be empty");
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw std::invalid_argument(
        fmt::format("plugin '{}': {}", path,
                    std::filesystem::exists(file, ec) ? "not a regular file" : "no such file"));
  }
  std::lock_guard lock(loaded_mutex);
  ::dlerror();
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw std::invalid_argument(fmt::format("plugin '{}' cannot be loaded: {}", path, DlError()));
  }
  if (Loaded().contains({&registry, handle})) {
    ::dlclose(handle);  // drops the count this dlopen added
    return {};
  }
  auto fail = [&](const std::string& why) {
    ::dlclose(handle);
    throw std::invalid_argument(fmt::format("plugin '{}' {}", path, why));
  };
  ::dlerror();
  auto abi = reinterpret_cast<AbiFunction>(::dlsym(handle, "gaitcont_plugin_abi"));
  if (abi == nullptr) {
    fail(
        fmt::format("is not a gaitcont plugin: it has no entry point gaitcont_plugin_abi "
                    "(define it with GAITCONT_PLUGIN of gaitcont/register_model.h): {}",
                    DlError()));
  }
  const char* theirs = abi();
  if (theirs == nullptr || std::strcmp(theirs, PluginAbi()) != 0) {
    fail(
        fmt::format("was built against other gaitcont headers ('{}'; this program is '{}'): "
                    "rebuild it against gaitcont {}",
                    theirs != nullptr ? theirs : "", PluginAbi(), GAITCONT_VERSION));
  }
  ::dlerror();
  auto register_models =
      reinterpret_cast<RegisterFunction>(::dlsym(handle, "gaitcont_register_models"));
  if (register_models == nullptr) {
    fail(
        fmt::format("is not a gaitcont plugin: it has no entry point gaitcont_register_models "
                    "(define it with GAITCONT_PLUGIN of gaitcont/register_model.h): {}",
                    DlError()));
  }
  std::string error;
  std::vector<std::string> names;
  {
    // Registered into a registry of its own first, merged all or none; destroyed before a
    // failed plugin is closed, since its factories' code lives in the plugin.
    ModelRegistry staged;
    try {
      register_models(staged);
      names = staged.Names();
      if (names.empty()) {
        error = "registers no model";
      } else {
        registry.Merge(staged, path);
      }
    } catch (const std::exception& e) {
      error = fmt::format("could not register its models: {}", e.what());
    }
  }
  if (!error.empty()) fail(error);
  Loaded().insert({&registry, handle});
  return names;
}

}  // namespace gaitcont
