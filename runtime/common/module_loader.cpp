// The search for an optional module and its dlopen (module_loader.h).
#include "runtime/common/module_loader.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

// The installed layout (CMakeLists.txt sets both for this file alone):
// LIBDIR/intgrl under the configured prefix, and the same relative to
// PREFIX/bin.
#ifndef INTGRL_MODULE_INSTALL_DIR
#define INTGRL_MODULE_INSTALL_DIR "/usr/local/lib/intgrl"
#endif
#ifndef INTGRL_MODULE_RELATIVE_DIR
#define INTGRL_MODULE_RELATIVE_DIR "../lib/intgrl"
#endif

namespace intgrl::runtime {
namespace {

namespace fs = std::filesystem;

// The file that holds this code: the executable when intgrl's core is
// linked into it (its link map has no name, and /proc/self/exe is its
// real path whatever argv[0] was), else the shared object that links it.
fs::path CoreObjectPath() {
  Dl_info info{};
  link_map* map = nullptr;
  void* here = reinterpret_cast<void*>(&ModuleDirectories);
  if (dladdr1(here, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) != 0 && map != nullptr &&
      map->l_name != nullptr && map->l_name[0] != '\0') {
    return fs::path(map->l_name);
  }
  std::error_code error;
  fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe;
}

}  // namespace

std::vector<std::string> ModuleDirectories() {
  const char* override_dir = std::getenv("INTGRL_MODULE_DIR");
  if (override_dir != nullptr && override_dir[0] != '\0') return {override_dir};
  std::vector<std::string> dirs;
  fs::path core = CoreObjectPath();
  if (!core.empty()) {
    fs::path beside = core.parent_path();
    dirs.push_back(beside.string());
    dirs.push_back((beside / INTGRL_MODULE_RELATIVE_DIR).lexically_normal().string());
  }
  dirs.push_back(INTGRL_MODULE_INSTALL_DIR);
  return dirs;
}

ModuleSymbol LoadModuleSymbol(const std::string& file_name, const char* symbol) {
  ModuleSymbol result;
  std::string tried;
  for (const std::string& dir : ModuleDirectories()) {
    std::string path = (fs::path(dir) / file_name).string();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      tried += "\n  " + (why != nullptr ? std::string(why) : path + ": cannot be loaded");
      continue;
    }
    dlerror();
    result.address = dlsym(handle, symbol);
    if (result.address == nullptr) result.error = path + " has no entry point " + symbol;
    return result;
  }
  result.error = "cannot load the module " + file_name + "; tried:" + tried;
  return result;
}

}  // namespace intgrl::runtime
