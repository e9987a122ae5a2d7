#include "strategies/plugins.h"

#include <dlfcn.h>

#include <exception>
#include <filesystem>

#include "framework/core/input_error.h"

namespace bboe {

namespace {
std::vector<std::string>& plugins() {
  static std::vector<std::string> paths;
  return paths;
}
}  // namespace

void loadPlugin(const std::string& path) {
  std::error_code error;
  const std::string absolute = std::filesystem::absolute(path, error).string();
  if (!std::filesystem::is_regular_file(absolute, error)) throw InputError("--plugin", path, "no such file");
  // RTLD_NOW: a symbol the plug-in needs and this program lacks is reported here, not mid-plan.
  void* library = dlopen(absolute.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (library == nullptr) throw InputError("--plugin", path, std::string("cannot load: ") + dlerror());
  using Entry = void (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(library, "bboe_register_plugin"));
  if (entry == nullptr) throw InputError("--plugin", path, "defines no bboe_register_plugin (BBOE_PLUGIN)");
  try {
    entry();
  } catch (const std::exception& e) {
    throw InputError("--plugin", path, std::string("registration failed: ") + e.what());
  }
  plugins().push_back(absolute);
}

const std::vector<std::string>& loadedPlugins() { return plugins(); }

}  // namespace bboe
