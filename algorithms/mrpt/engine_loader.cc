#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "algorithms/mrpt/holonomic_engine.h"

namespace oabench::mrpt_adapter {

namespace {

const EngineModule& Load() {
  // OABENCH_MRPT_ENGINE_PATH: the module's file in this build (algorithms/CMakeLists.txt).
  const std::string path = OABENCH_MRPT_ENGINE_PATH;
  auto fail = [&](const std::string& what) -> const EngineModule& {
    throw std::runtime_error("the MRPT avoiders (mrpt_nd, mrpt_vff) run in " + path +
                             ", built beside this program; " + what +
                             " (rebuild with `cmake --build` in this build folder)");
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
