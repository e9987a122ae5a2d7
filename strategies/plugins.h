#pragma once
// Plug-ins: shared libraries that add planners, strategies or systems to the registries
// (strategies/registries.h). A plug-in defines its entry point with BBOE_PLUGIN, links no BBoE
// library (the bboe_plugin_api target: headers only) and takes every BBoE symbol from the
// program that loads it, so it extends that program's registries, not copies of them.

#include <string>
#include <vector>

// The entry point a plug-in defines: BBOE_PLUGIN { plannerRegistry().add(...); }
#define BBOE_PLUGIN extern "C" __attribute__((visibility("default"))) void bboe_register_plugin()

namespace bboe {

// Loads the library and calls its bboe_register_plugin(). InputError("--plugin", path, ...)
// when it cannot be loaded, has no entry point, or its registration throws. Call before planning.
void loadPlugin(const std::string& path);

// The absolute paths loaded so far, in order: child processes (`bboe plan` trials, SLURM jobs)
// load them again.
const std::vector<std::string>& loadedPlugins();

}  // namespace bboe
