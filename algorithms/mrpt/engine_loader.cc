#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "algorithms/input_error.h"
#include "algorithms/mrpt/holonomic_engine.h"

namespace oabench::mrpt_adapter {

namespace {

const EngineModule& Load() {
  // The module's file in this build (OABENCH_MRPT_ENGINE_PATH, algorithms/CMakeLists.txt), or
  // the one the environment variable OABENCH_MRPT_ENGINE names (a moved build). A wrong variable
  // is the user's input (exit 2); a module missing from the build is not.
  const char* chosen = std::getenv("OABENCH_MRPT_ENGINE");
  const bool from_environment = chosen != nullptr && *chosen != '\0';
  const std::string path = from_environment ? chosen : OABENCH_MRPT_ENGINE_PATH;
  auto fail = [&](const std::string& what) -> const EngineModule& {
    const std::string message =
        "the MRPT avoiders (mrpt_nd, mrpt_vff) run in " + path + ", " + what;
    if (from_environment) {
      throw InputError("OABENCH_MRPT_ENGINE=" + path + ": " + message +
                       "; expected the liboabench_mrpt_engine.so of an oabench build, or the "
                       "variable unset");
    }
    throw std::runtime_error(message +
                             " (it is built beside this program: rebuild with `cmake "
                             "--build` in this build folder)");
  };
  // Never closed: the engines it makes may live until the program ends.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) return fail(std::string("it could not be loaded: ") + dlerror());
  using Entry = const EngineModule* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, "oabench_mrpt_engine_module"));
  if (entry == nullptr) return fail("it has no oabench_mrpt_engine_module()");
  const EngineModule* module = entry();
  if (module == nullptr || module->version != EngineModule::kVersion) {
    return fail("it was built from another version of holonomic_engine.h");
  }
  return *module;
}

}  // namespace

const EngineModule& LoadEngineModule() {
  static const EngineModule& module = Load();
  return module;
}

}  // namespace oabench::mrpt_adapter
