// Loading one of intgrl's optional modules: shared objects holding the parts
// with heavy dependencies, loaded with dlopen when they are first needed so
// that a process that does not need them never maps those libraries
// (docs/performance.md, "Start-up"): intgrl_plot.so (the PLplot renderer,
// runtime/plot/plplot_render.cpp) at the first plot, intgrl_jit.so (the LLVM
// JIT, runtime/eval/jit.cpp) at the first native compile.
//
// A program that links the module's objects itself (the tests, the Python
// module) never loads it: each user of a module looks for the entry point
// linked in first (a weak symbol) and loads the module only without it.
#pragma once

#include <string>
#include <vector>

namespace intgrl::runtime {

// Where a module is looked for, in order:
//   - INTGRL_MODULE_DIR, when it is set and not "": that directory alone
//     (tests; a relocated installation);
//   - the directory of the object that holds intgrl's core: the executable
//     (/proc/self/exe) or the shared object linking it (dladdr), which is
//     where the build puts the modules;
//   - that directory's ../LIBDIR/intgrl, the installed layout seen from
//     PREFIX/bin;
//   - LIBDIR/intgrl under the prefix the build was configured with.
std::vector<std::string> ModuleDirectories();

// An entry point of a loaded module, or why there is none.
struct ModuleSymbol {
  void* address = nullptr;
  // address == nullptr: every path tried, each with dlerror()'s answer, or
  // the symbol the module lacks.
  std::string error;
};

// Loads `file_name` from the first of ModuleDirectories() that has it
// (RTLD_NOW | RTLD_LOCAL: every symbol resolved now, none made visible to
// other objects) and looks up `symbol` in it. The module is never unloaded.
// Each call searches and loads again (dlopen counts a second load of the
// same file, which costs a lookup): callers keep the answer.
ModuleSymbol LoadModuleSymbol(const std::string& file_name, const char* symbol);

}  // namespace intgrl::runtime
