#include "environments/scene_source.h"

#include <algorithm>
#include <array>
#include <charconv>

#include "algorithms/input_error.h"
#include "environments/barn_import.h"
#include "environments/generators/bent_tube_generator.h"
#include "environments/generators/doorways_generator.h"
#include "environments/generators/forest_generator.h"
#include "environments/generators/generator_support.h"
#include "environments/generators/pillar_maze_generator.h"
#include "environments/generators/room_generator.h"
#include "environments/generators/u_trap_generator.h"
#include "environments/scene_loader.h"

namespace oabench {

namespace {

using namespace generators;  // NOLINT: the table below names every generator

// Alphabetical by name; `oabench list` prints it in this order.
const std::array kGenerators = {
    SceneGeneratorEntry{"bent_tube", "a capped tube mesh winding in 3D (thesis simulation 1)",
                        &DescribeDefaults<BentTubeParameters>,
                        &GenerateFromAssignments<BentTubeParameters, &GenerateBentTube>},
    SceneGeneratorEntry{"doorways",
                        "walls across a closed corridor, random doorways, some too narrow",
                        &DescribeDefaults<DoorwaysParameters>,
                        &GenerateFromAssignments<DoorwaysParameters, &GenerateDoorways>},
    SceneGeneratorEntry{"forest", "tilted trunks and floating spheres in a closed box",
                        &DescribeDefaults<ForestParameters>,
                        &GenerateFromAssignments<ForestParameters, &GenerateForest>},
    SceneGeneratorEntry{"pillar_maze", "a grid maze of pillars and wall panels, loops opened",
                        &DescribeDefaults<PillarMazeParameters>,
                        &GenerateFromAssignments<PillarMazeParameters, &GeneratePillarMaze>},
    SceneGeneratorEntry{"room", "a closed room cluttered with random boxes",
                        &DescribeDefaults<RoomParameters>,
                        &GenerateFromAssignments<RoomParameters, &GenerateRoom>},
    SceneGeneratorEntry{"u_trap", "a U-shaped trap (or a cup) at a random orientation",
                        &DescribeDefaults<UTrapParameters>,
                        &GenerateFromAssignments<UTrapParameters, &GenerateUTrap>},
};

template <class T>
bool ParseWhole(std::string_view text, T* value) {
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size();
}

[[noreturn]] void Fail(const std::string& text, const std::string& what) {
  throw InputError("scene '" + text + "': " + what);
}

}  // namespace

std::string SceneSource::Id() const {
  switch (kind) {
    case Kind::kFile:
      return file;
    case Kind::kBarn:
      return "barn/" + std::to_string(barn_world);
    case Kind::kGenerator: {
      std::string id = generator + "/seed=" + std::to_string(seed);
      for (const auto& [key, value] : parameters) id += "," + key + "=" + value;
      return id;
    }
  }
  return file;
}

std::string SceneSource::Family() const {
  switch (kind) {
    case Kind::kFile: {
      std::string stem = file;
      if (const size_t slash = stem.find_last_of('/'); slash != std::string::npos) {
        stem = stem.substr(slash + 1);
      }
      if (const size_t dot = stem.find('.'); dot != std::string::npos) stem.resize(dot);
      return "file:" + stem;
    }
    case Kind::kBarn:
      return "barn";
    case Kind::kGenerator:
      return generator;
  }
  return "";
}

SceneSource ParseSceneSource(const std::string& text) {
  SceneSource source;
  if (text.empty())
    Fail(text, "expected a scene file, gen:NAME[:seed=N][:KEY=VALUE,...] or barn:N");
  if (text.rfind("barn:", 0) == 0) {
    source.kind = SceneSource::Kind::kBarn;
    if (!ParseWhole(std::string_view(text).substr(5), &source.barn_world) ||
        source.barn_world < 0 || source.barn_world > 299) {
      Fail(text, "expected barn:N with N a BARN world in 0..299");
    }
    return source;
  }
  if (text.rfind("gen:", 0) != 0) {
    source.kind = SceneSource::Kind::kFile;
    source.file = text;
    return source;
  }
  source.kind = SceneSource::Kind::kGenerator;
  // Fields separated by ':'; the first is the name; "seed=N" sets the seed; every other field
  // is a comma-separated list of KEY=VALUE.
  std::vector<std::string> fields;
  for (size_t at = 4;;) {
    const size_t colon = text.find(':', at);
    fields.push_back(text.substr(at, colon == std::string::npos ? std::string::npos : colon - at));
    if (colon == std::string::npos) break;
    at = colon + 1;
  }
  source.generator = fields[0];
  const SceneGeneratorEntry* entry = FindSceneGenerator(source.generator);
  if (entry == nullptr) {
    Fail(text, "unknown scene generator '" + source.generator +
                   "'; expected one of the generators: " + SceneGeneratorNames());
  }
  const std::vector<GeneratorParameterInfo> infos = entry->parameters();
  bool seed_given = false;
  for (size_t f = 1; f < fields.size(); ++f) {
    if (fields[f].empty())
      Fail(text, "expected NAME or KEY=VALUE between the ':', got an empty field");
    for (size_t at = 0;;) {
      const size_t comma = fields[f].find(',', at);
      const std::string item =
          fields[f].substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      const size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0) Fail(text, "expected KEY=VALUE, got '" + item + "'");
      const std::string key = item.substr(0, eq);
      const std::string value = item.substr(eq + 1);
      if (key == "seed") {
        if (seed_given) Fail(text, "expected seed=N at most once, got it twice");
        if (!ParseWhole(std::string_view(value), &source.seed)) {
          Fail(text, "seed: expected a whole number >= 0, got '" + value + "'");
        }
        seed_given = true;
      } else {
        const bool known = std::any_of(infos.begin(), infos.end(),
                                       [&](const auto& info) { return info.name == key; });
        if (!known) {
          std::string valid;
          for (const auto& info : infos) valid += (valid.empty() ? "" : ", ") + info.name;
          Fail(text, "unknown parameter '" + key + "' of generator '" + source.generator +
                         "'; expected one of its parameters: seed, " + valid);
        }
        if (value.empty()) Fail(text, "parameter '" + key + "': expected a value");
        // Twice would leave the last value in force under an id that names both.
        for (const auto& [given, unused] : source.parameters) {
          if (given == key)
            Fail(text, "parameter '" + key + "': expected it at most once, got it twice");
        }
        source.parameters.emplace_back(key, value);
      }
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
  }
  return source;
}

Scene BuildScene(const SceneSource& source) {
  switch (source.kind) {
    case SceneSource::Kind::kFile:
      return LoadScene(source.file);
    case SceneSource::Kind::kBarn:
      return ImportBarnWorld(source.barn_world, BarnFolder());
    case SceneSource::Kind::kGenerator: {
      const SceneGeneratorEntry* entry = FindSceneGenerator(source.generator);
      if (entry == nullptr) {
        throw InputError("scene generator '" + source.generator +
                         "': unknown; valid generators: " + SceneGeneratorNames());
      }
      Scene scene;
      try {
        scene = entry->generate(source.seed, source.parameters);
      } catch (const InputError& e) {
        throw InputError("scene '" + source.Id() + "': " + e.what());
      }
      scene.name = source.Id();
      return scene;
    }
  }
  throw InputError("scene source of unknown kind");
}

std::span<const SceneGeneratorEntry> SceneGenerators() { return kGenerators; }

std::string SceneGeneratorNames() {
  std::string names;
  for (const SceneGeneratorEntry& entry : kGenerators) {
    names += (names.empty() ? "" : ", ") + std::string(entry.name);
  }
  return names;
}

const SceneGeneratorEntry* FindSceneGenerator(std::string_view name) {
  for (const SceneGeneratorEntry& entry : kGenerators) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

}  // namespace oabench
