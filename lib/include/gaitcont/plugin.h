// Loading model plugins: shared libraries that define the entry point of register_model.h
// (GAITCONT_PLUGIN) and add their models to the process's registry (models.h).
#pragma once

#include <string>
#include <vector>

#include "gaitcont/models.h"

namespace gaitcont {

// Loads the plugin at `path` (dlopen; a path without '/' is taken in the current directory,
// never searched for) and adds its models to `registry`, all or none. Returns the names it
// added; loading the same file again adds nothing. Throws std::invalid_argument naming the
// file: no such file, not loadable (dlerror()), no entry point, built against other headers
// (its GAITCONT_PLUGIN_ABI against ours), or a model name already taken.
std::vector<std::string> LoadPlugin(const std::string& path, ModelRegistry& registry = Models());

// The GAITCONT_PLUGIN_ABI string of this build of the library.
const char* PluginAbi();

}  // namespace gaitcont
