#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/parameters.h"
#include "environments/scene.h"

namespace oabench {

// Where a scene comes from: a YAML file, a seeded generator with parameters, or a BARN world.
// Suites list scenes as sources so that a generated family is one line, not a folder of files.
struct SceneSource {
  enum class Kind { kFile, kGenerator, kBarn };
  Kind kind = Kind::kFile;
  std::string file;                 // kFile: the path as given
  std::string generator;            // kGenerator: its registered name
  std::uint64_t seed = 0;           // kGenerator: seeds its std::mt19937_64
  ParameterAssignments parameters;  // kGenerator: KEY=VALUE overrides of its defaults, in order
  int barn_world = -1;              // kBarn: 0..299

  // Stable and human-readable, for tables and file names: the file path, "barn/17", or
  // "forest/seed=3" and "forest/seed=3,density=0.2" (overrides in the order given).
  std::string Id() const;
  // The group a scene belongs to in tables: "file:<stem of the file name>", the generator name,
  // or "barn".
  std::string Family() const;
};

// Parses "path.yaml" | "gen:NAME[:seed=N][:KEY=VALUE,...]" | "barn:N". A generator's name and its
// parameter keys are checked here (not the values' ranges: BuildScene does). Throws InputError
// naming the text and what was expected.
SceneSource ParseSceneSource(const std::string& text);

// Builds the scene: loads the file, runs the generator (seeded, defaults overridden, ranges
// checked) or imports the BARN world. Throws InputError for bad input (a file error, a parameter
// out of range naming its key, a missing BARN folder).
Scene BuildScene(const SceneSource& source);

// One parameter of a generator, with its default, as `oabench list --parameters` prints it.
struct GeneratorParameterInfo {
  std::string name;
  double default_value = 0.0;
  double min = 0.0;
  double max = 0.0;
  bool integer = false;
  std::string help;  // meaning and unit
};

struct SceneGeneratorEntry {
  std::string_view name;
  std::string_view description;  // one line
  // The parameter table of a default-constructed parameter struct.
  std::vector<GeneratorParameterInfo> (*parameters)();
  // Builds a scene from the seed and the overrides; throws InputError naming a bad key or value.
  Scene (*generate)(std::uint64_t seed, const ParameterAssignments& overrides);
};

// Every registered generator, alphabetical by name.
std::span<const SceneGeneratorEntry> SceneGenerators();

// Their names, comma-separated, as an unknown name's message lists them.
std::string SceneGeneratorNames();

// The entry called `name`, or nullptr.
const SceneGeneratorEntry* FindSceneGenerator(std::string_view name);

}  // namespace oabench
