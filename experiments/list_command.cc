#include <iomanip>
#include <iostream>

#include "algorithms/parameters.h"
#include "algorithms/registry.h"
#include "environments/scene_source.h"
#include "experiments/command_line.h"
#include "experiments/commands.h"

namespace oabench {

namespace {

constexpr const char* kListHelp = R"(usage: oabench list [--parameters]

Prints the registered avoiders, one name a line with a one-line description, and the built-in
scene generators.

  --parameters   also print each avoider's parameters: name, default, range, meaning
                 (set them with `oabench episode ... --set NAME=VALUE`), and each scene
                 generator's (set them in the scene source: gen:NAME:seed=N:KEY=VALUE,...)
)";

}  // namespace

int RunListCommand(std::vector<std::string> arguments) {
  ArgumentReader reader("list", std::move(arguments));
  bool with_parameters = false;
  while (!reader.done()) {
    const std::string flag = reader.Take();
    if (flag == "--help" || flag == "-h") {
      std::cout << kListHelp;
      return 0;
    } else if (flag == "--parameters") {
      with_parameters = true;
    } else {
      reader.FailUnknownOption(flag);
    }
  }
  std::cout << "avoiders:\n";
  for (const AvoiderEntry& entry : AvoiderRegistry()) {
    std::cout << "  " << std::left << std::setw(18) << entry.name << entry.description << "\n";
    if (!with_parameters) continue;
    for (const ParameterSpec& spec : entry.defaults()) {
      std::cout << "      " << spec.name << " = " << FormatNumber(*spec.value) << "  in ["
                << FormatNumber(spec.min) << ", " << FormatNumber(spec.max) << "]  " << spec.help
                << "\n";
    }
  }
  std::cout << "scene generators:  (use as gen:NAME[:seed=N][:KEY=VALUE,...])\n";
  for (const SceneGeneratorEntry& entry : SceneGenerators()) {
    std::cout << "  " << std::left << std::setw(18) << entry.name << entry.description << "\n";
    if (!with_parameters) continue;
    for (const GeneratorParameterInfo& info : entry.parameters()) {
      std::cout << "      " << info.name << " = " << FormatNumber(info.default_value) << "  in ["
                << FormatNumber(info.min) << ", " << FormatNumber(info.max) << "]  " << info.help
                << "\n";
    }
  }
  return 0;
}

}  // namespace oabench
