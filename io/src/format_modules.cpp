// Loading the format modules (format_modules.hpp) with dlopen, once each.
#include "format_modules.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace hsig::io::detail {

namespace {

// The folders a module is looked for in, in order: $HSIG_MODULE_DIR alone when it is set; else the build tree
// before the installed folders, so that a development build never picks up an older installed module (the ABI
// number guards the other way round).
std::vector<std::string> module_dirs() {
  if (const char* env = std::getenv("HSIG_MODULE_DIR"); env && *env) return {env};
  std::vector<std::string> dirs;
#ifdef HSIG_BUILD_MODULE_DIR
  dirs.emplace_back(HSIG_BUILD_MODULE_DIR);
#endif
  // Relative to the running program, for an installed tree moved elsewhere: <prefix>/bin/hsig, <prefix>/lib/hsig.
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string p(exe, static_cast<std::size_t>(n));
    if (const auto slash = p.rfind('/'); slash != std::string::npos) {
      p.resize(slash);
      dirs.push_back(p + "/../" HSIG_INSTALL_LIBDIR "/hsig");
    }
  }
#ifdef HSIG_INSTALL_MODULE_DIR
  dirs.emplace_back(HSIG_INSTALL_MODULE_DIR);
#endif
  return dirs;
}

// Opens lib<name>.so from the first folder that has one of this build's ABI and returns its table.
const void* load(const char* name, const char* entry) {
  std::string tried, last_error;
  for (const auto& dir : module_dirs()) {
    const std::string file = dir + "/lib" + name + ".so";
    if (::access(file.c_str(), R_OK) != 0) {
      tried += "\n  " + file + " (absent)";
      continue;
    }
    void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = ::dlerror();
      tried += "\n  " + file + " (" + (e ? e : "cannot be loaded") + ")";
      continue;
    }
    using Entry = const void* (*)();
    auto* get = reinterpret_cast<Entry>(::dlsym(handle, entry));
    const void* table = get ? get() : nullptr;
    // Every table starts with its ABI number.
    if (table && *static_cast<const int*>(table) == kFormatModuleAbi) return table;
    tried += "\n  " + file + " (from another hsig build: ABI " +
             (table ? std::to_string(*static_cast<const int*>(table)) : std::string("unknown")) + ", this is " +
             std::to_string(kFormatModuleAbi) + ")";
    ::dlclose(handle);
  }
  throw std::runtime_error(std::string("the ") + name +
                           " module, which reads this kind of file, is not installed where hsig looks for it "
                           "(set HSIG_MODULE_DIR to its folder); tried:" +
                           tried);
}

template <class Table>
const Table& load_once(const char* name, const char* entry) {
  static std::once_flag once;
  static const Table* table = nullptr;
  std::call_once(once, [&] { table = static_cast<const Table*>(load(name, entry)); });
  // call_once leaves the flag unset when load() throws, so a later call tries again and reports again.
  return *table;
}

}  // namespace

const MeshModule& mesh_module() { return load_once<MeshModule>("hsig_io_assimp", "hsig_io_assimp_module"); }
const OctoMapModule& octomap_module() { return load_once<OctoMapModule>("hsig_io_octomap", "hsig_io_octomap_module"); }
const GraphModule& graph_module() { return load_once<GraphModule>("hsig_io_graph", "hsig_io_graph_module"); }

}  // namespace hsig::io::detail
