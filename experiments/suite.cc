#include "experiments/suite.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"
#include "environments/file_problem.h"
#include "environments/fnv1a.h"
#include "environments/yaml_fields.h"
#include "experiments/json_values.h"

namespace oabench {

namespace {

// The most values one seed or BARN range expands to, and the most episodes a suite may hold:
// far beyond what 2 cores run in a year, and a typo (a seed range to 1e8) is caught before the
// scenes fill the memory.
constexpr long long kMaxRangeValues = 1000000;
constexpr double kMaxSuiteEpisodes = 1e7;

// A factor on the reference time; its floor, like every time limit, within kTimeLimitRange_s.
constexpr NumberRange kTimeLimitFactorRange{0.0, true, 1e3, false};
constexpr NumberRange kTimeLimitMinRange_s{0.0, false, kTimeLimitRange_s.high, false};

using Fields = YamlReader::Fields;

// Ids end up in episode keys, CSV cells and file and folder names: "." and ".." (any id of dots
// only) would name the folder itself or its parent.
bool IsPlainId(const std::string& id) {
  if (id.find_first_not_of('.') == std::string::npos) return false;
  for (const char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

ParameterAssignments ParseAssignmentsMap(const YamlReader& reader, const YAML::Node& node,
                                         const std::string& key) {
  ParameterAssignments assignments;
  if (node.IsNull()) return assignments;
  const Fields fields(reader, node, key, {});
  for (const auto& [name, value] : fields.entries()) {
    // Quoted scalars are strings, as in scene files (YamlReader::Number): "0.01" is refused there
    // and here alike.
    if (!value.IsScalar() || value.Scalar().empty() || value.Tag() == "!") {
      reader.Fail(value, fields.Child(name),
                  "expected a value (a number), got " + YamlReader::Describe(value));
    }
    assignments.emplace_back(name, value.Scalar());
  }
  return assignments;
}

std::string Resolve(const std::string& written, const std::string& suite_file) {
  namespace fs = std::filesystem;
  const fs::path path(written);
  if (path.is_absolute()) return written;
  std::error_code error;
  const fs::path beside = fs::path(suite_file).parent_path() / path;
  if (!suite_file.empty() && fs::is_regular_file(beside, error)) {
    return beside.lexically_normal().string();
  }
  return written;
}

// Parses "gen:..." text through ParseSceneSource, so that generator names and parameter keys
// are checked by their owner; its message gets this node's place and key.
SceneSource CheckedSource(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                          const std::string& text) {
  try {
    return ParseSceneSource(text);
  } catch (const InputError& e) {
    reader.Fail(node, key, e.what());
  }
}

// "unknown THING 'X'; valid THINGs: A, B" (the registries' form) as "expected one of A, B, got
// unknown THING 'X'", so that every suite message says what was expected first.
std::string ExpectedForm(const std::string& message) {
  if (message.rfind("unknown ", 0) != 0) return message;
  const std::size_t semicolon = message.find("; ");
  if (semicolon == std::string::npos) return message;
  const std::size_t colon = message.find(": ", semicolon);
  if (colon == std::string::npos) return message;
  return "expected one of " + message.substr(colon + 2) + ", got " + message.substr(0, semicolon);
}

// ParameterTable's messages, "parameter 'NAME': expected ..." or "unknown parameter 'NAME'; ...":
// {NAME, the rest} (the rest keeps "unknown parameter"), or {"", message} for any other.
std::pair<std::string, std::string> SplitParameterMessage(const std::string& message) {
  const std::string known = "parameter '";
  const std::string unknown = "unknown parameter '";
  const bool is_unknown = message.rfind(unknown, 0) == 0;
  if (!is_unknown && message.rfind(known, 0) != 0) return {"", message};
  const std::size_t start = (is_unknown ? unknown : known).size();
  const std::size_t end = message.find('\'', start);
  if (end == std::string::npos) return {"", message};
  std::string name = message.substr(start, end - start);
  if (is_unknown) return {name, ExpectedForm(message)};
  const std::size_t rest = message.find(": ", end);
  return {name, rest == std::string::npos ? message : message.substr(rest + 2)};
}

// Each generator parameter's value against its range, now, so that a bad one is named at its
// place in the suite; rules that tie parameters together are checked when the scene is built.
void CheckGeneratorValues(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                          const std::string& generator) {
  const SceneGeneratorEntry* entry = FindSceneGenerator(generator);
  if (entry == nullptr || node.IsNull()) return;  // CheckedSource names the unknown generator
  const std::vector<GeneratorParameterInfo> infos = entry->parameters();
  std::vector<double> values(infos.size());
  ParameterTable table;
  for (std::size_t i = 0; i < infos.size(); ++i) {
    const GeneratorParameterInfo& info = infos[i];
    if (info.integer) {
      table.Integer(info.name, &values[i], info.min, info.max, info.help);
    } else {
      table.Real(info.name, &values[i], info.min, info.max, info.help);
    }
  }
  const Fields fields(reader, node, key, {});
  for (const auto& [name, value] : fields.entries()) {
    try {
      table.Set(name, value.Scalar());
    } catch (const InputError& e) {
      // The key path says which parameter.
      reader.Fail(value, fields.Child(name),
                  SplitParameterMessage(e.what()).second + " (generator '" + generator + "')");
    }
  }
}

void AddScene(const YamlReader& reader, const YAML::Node& node, const std::string& key,
              SuiteScene scene, std::vector<SuiteScene>* scenes, std::set<std::string>* seen) {
  scene.place = ToString(reader.MarkOf(node)) + ": " + key;
  if (!seen->insert(scene.id).second) {
    reader.Fail(node, key, "expected each scene once, got '" + scene.id + "' twice");
  }
  if (scene.id.find('|') != std::string::npos || scene.id.find('\n') != std::string::npos) {
    reader.Fail(node, key,
                "expected a scene id without '|' or line breaks, got '" + scene.id + "'");
  }
  scenes->push_back(std::move(scene));
}

void ParseFileScene(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                    const std::string& written, SuiteScene scene, std::vector<SuiteScene>* scenes,
                    std::set<std::string>* seen) {
  const std::string resolved = Resolve(written, reader.file());
  if (const std::string problem = FileProblem(resolved); !problem.empty()) {
    reader.Fail(node, key,
                "expected a readable scene file (relative to the suite's folder or the current "
                "one), got '" +
                    written + "' (" + problem + ")");
  }
  // "a.yaml", "./a.yaml" and its absolute path are one scene: run under three ids, its episodes
  // would count three times in the tables.
  std::error_code error;
  // (The key cannot be an id: ids hold no line break.)
  const std::string same_file =
      "\nfile " + std::filesystem::weakly_canonical(resolved, error).string();
  if (!seen->insert(same_file).second) {
    reader.Fail(node, key,
                "expected each scene once, got '" + written + "', a file an earlier entry names");
  }
  scene.source.kind = SceneSource::Kind::kFile;
  scene.source.file = resolved;
  scene.id = written;
  scene.family = scene.source.Family();
  AddScene(reader, node, key, std::move(scene), scenes, seen);
}

// A scene given by its text ("gen:...", "barn:N"), on top of `scene` (the entry's time limits and
// published figures).
void AddTextScene(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                  const std::string& text, SuiteScene scene, std::vector<SuiteScene>* scenes,
                  std::set<std::string>* seen) {
  scene.source = CheckedSource(reader, node, key, text);
  scene.id = scene.source.Id();
  scene.family = scene.source.Family();
  AddScene(reader, node, key, std::move(scene), scenes, seen);
}

// [first, last] or [first, last, step], or one number.
std::vector<long long> ParseRange(const YamlReader& reader, const YAML::Node& node,
                                  const std::string& key, long long low, long long high) {
  if (node.IsScalar()) return {reader.Integer(node, key, low, high)};
  if (!node.IsSequence() || node.size() < 2 || node.size() > 3) {
    reader.Fail(node, key,
                "expected a number, [first, last] or [first, last, step], got " +
                    YamlReader::Describe(node));
  }
  const long long first = reader.Integer(node[0], key + "[0]", low, high);
  const long long last = reader.Integer(node[1], key + "[1]", first, high);
  const long long step =
      node.size() == 3 ? reader.Integer(node[2], key + "[2]", 1, high - low + 1) : 1;
  // A range of 1e8 seeds would fill the memory with scenes before anything ran.
  const long long count = (last - first) / step + 1;
  if (count > kMaxRangeValues) {
    reader.Fail(node, key,
                "expected at most " + std::to_string(kMaxRangeValues) + " values, got " +
                    std::to_string(count));
  }
  std::vector<long long> values;
  for (long long v = first; v <= last; v += step) values.push_back(v);
  return values;
}

void ParseSceneEntry(const YamlReader& reader, const YAML::Node& node, const std::string& key,
                     std::vector<SuiteScene>* scenes, std::set<std::string>* seen) {
  if (node.IsScalar()) {
    const std::string text = reader.Text(node, key);
    // "gen:..." and "barn:N" stand for a scene here as everywhere (scenes/README.md).
    if (text.rfind("gen:", 0) == 0 || text.rfind("barn:", 0) == 0) {
      AddTextScene(reader, node, key, text, SuiteScene{}, scenes, seen);
    } else {
      ParseFileScene(reader, node, key, text, SuiteScene{}, scenes, seen);
    }
    return;
  }
  const Fields fields(reader, node, key,
                      {"file", "generator", "seed", "seeds", "parameters", "barn", "published",
                       "time_limit", "time_limit_factor"});
  SuiteScene base;
  if (const YAML::Node* n = fields.Find("time_limit")) {
    base.time_limit_s = reader.InRange(*n, fields.Child("time_limit"), kTimeLimitRange_s);
  }
  if (const YAML::Node* n = fields.Find("time_limit_factor")) {
    if (base.time_limit_s) {
      reader.Fail(*n, fields.Child("time_limit_factor"), "expected time_limit or it, not both");
    }
    base.time_limit_factor =
        reader.InRange(*n, fields.Child("time_limit_factor"), kTimeLimitFactorRange);
  }
  if (const YAML::Node* n = fields.Find("published")) {
    const Fields published(reader, *n, fields.Child("published"),
                           {"time_s", "mean_speed_mps", "source"});
    if (const YAML::Node* v = published.Find("time_s")) {
      base.published_time_s = reader.Positive(*v, published.Child("time_s"));
    }
    if (const YAML::Node* v = published.Find("mean_speed_mps")) {
      base.published_mean_speed_mps = reader.Positive(*v, published.Child("mean_speed_mps"));
    }
    if (const YAML::Node* v = published.Find("source")) {
      base.published_source = reader.Text(*v, published.Child("source"));
    }
  }
  const int kinds = fields.Has("file") + fields.Has("generator") + fields.Has("barn");
  if (kinds != 1) {
    reader.Fail(node, key,
                "expected exactly one of file, generator, barn, got " + std::to_string(kinds));
  }
  const bool generator = fields.Has("generator");
  for (const char* only : {"seed", "seeds", "parameters"}) {
    if (!generator && fields.Has(only)) {
      reader.Fail(*fields.Find(only), fields.Child(only), "expected only with generator");
    }
  }
  if (const YAML::Node* n = fields.Find("file")) {
    ParseFileScene(reader, *n, fields.Child("file"), reader.Text(*n, fields.Child("file")), base,
                   scenes, seen);
    return;
  }
  if (const YAML::Node* n = fields.Find("barn")) {
    for (const long long world : ParseRange(reader, *n, fields.Child("barn"), 0, 299)) {
      AddTextScene(reader, *n, fields.Child("barn"), "barn:" + std::to_string(world), base, scenes,
                   seen);
    }
    return;
  }
  const YAML::Node& name_node = fields.Required("generator");
  const std::string name = reader.Text(name_node, fields.Child("generator"));
  if (fields.Has("seed") && fields.Has("seeds")) {
    reader.Fail(*fields.Find("seeds"), fields.Child("seeds"), "expected seed or seeds, not both");
  }
  std::vector<long long> seeds = {0};
  if (const YAML::Node* n = fields.Find("seed")) {
    seeds = {reader.Integer(*n, fields.Child("seed"), 0, 1LL << 53)};
  } else if (const YAML::Node* n = fields.Find("seeds")) {
    seeds = ParseRange(reader, *n, fields.Child("seeds"), 0, 1LL << 53);
  }
  std::string overrides;
  if (const YAML::Node* n = fields.Find("parameters")) {
    for (const auto& [k, v] : ParseAssignmentsMap(reader, *n, fields.Child("parameters"))) {
      overrides += (overrides.empty() ? "" : ",") + k + "=" + v;
    }
    CheckGeneratorValues(reader, *n, fields.Child("parameters"), name);
  }
  for (const long long seed : seeds) {
    std::string text = "gen:" + name + ":seed=" + std::to_string(seed);
    if (!overrides.empty()) text += ":" + overrides;
    AddTextScene(reader, name_node, fields.Child("generator"), text, base, scenes, seen);
  }
}

SuiteAvoider ParseAvoider(const YamlReader& reader, const YAML::Node& node,
                          const std::string& key) {
  SuiteAvoider avoider;
  // A copy of the node (a handle), not a pointer: `fields` and what it holds end with the else
  // branch below (a use after scope the suite_parser fuzz target found). Copy construction only:
  // yaml-cpp's Node assignment would overwrite the document's node.
  std::optional<YAML::Node> type_node;
  if (node.IsScalar()) {
    type_node.emplace(node);
    avoider.type = reader.Text(node, key);
    avoider.id = avoider.type;
  } else {
    const Fields fields(reader, node, key, {"id", "type", "parameters"});
    type_node.emplace(fields.Required("type"));
    avoider.type = reader.Text(*type_node, fields.Child("type"));
    avoider.id = avoider.type;
    if (const YAML::Node* n = fields.Find("id")) {
      avoider.id = ReadPlainId(reader, *n, fields.Child("id"));
    }
    if (const YAML::Node* n = fields.Find("parameters")) {
      avoider.parameters = ParseAssignmentsMap(reader, *n, fields.Child("parameters"));
    }
  }
  // Every type and parameter is checked now, before anything runs.
  try {
    CreateAvoider(avoider.type, avoider.parameters);
  } catch (const InputError& e) {
    reader.Fail(*type_node, key, e.what());
  }
  return avoider;
}

MotionLawKind ParseMotionLaw(const YamlReader& reader, const YAML::Node& node,
                             const std::string& key) {
  try {
    return ParseMotionLawKind(node.IsScalar() ? node.Scalar() : "");
  } catch (const InputError&) {
    reader.Fail(
        node, key,
        "expected " + std::string(MotionLawNames()) + ", got " + YamlReader::Describe(node));
  }
}

ObstacleDistanceFrom ParseDObs(const YamlReader& reader, const YAML::Node& node,
                               const std::string& key) {
  try {
    return ParseObstacleDistanceFrom(node.IsScalar() ? node.Scalar() : "");
  } catch (const InputError&) {
    reader.Fail(node, key, "expected 'surface' or 'centre', got " + YamlReader::Describe(node));
  }
}

SuiteVariant ParseVariant(const YamlReader& reader, const YAML::Node& node,
                          const std::string& key) {
  const Fields fields(
      reader, node, key,
      {"name", "noise_stddev", "dropout", "resolution_deg", "range", "motion_law", "d_obs"});
  SuiteVariant variant;
  variant.name = ReadPlainId(reader, fields.Required("name"), fields.Child("name"));
  if (const YAML::Node* n = fields.Find("noise_stddev")) {
    variant.noise_stddev_m =
        reader.InRange(*n, fields.Child("noise_stddev"), SensorSpecRanges::kNoiseStddev);
  }
  if (const YAML::Node* n = fields.Find("dropout")) {
    variant.dropout_probability =
        reader.InRange(*n, fields.Child("dropout"), SensorSpecRanges::kDropout);
  }
  if (const YAML::Node* n = fields.Find("resolution_deg")) {
    variant.resolution_deg =
        reader.InRange(*n, fields.Child("resolution_deg"), SensorSpecRanges::kResolutionDeg);
  }
  if (const YAML::Node* n = fields.Find("range")) {
    variant.range_m = reader.InRange(*n, fields.Child("range"), SensorSpecRanges::kRange);
  }
  if (const YAML::Node* n = fields.Find("motion_law")) {
    variant.motion_law = ParseMotionLaw(reader, *n, fields.Child("motion_law"));
  }
  if (const YAML::Node* n = fields.Find("d_obs")) {
    variant.d_obs_from = ParseDObs(reader, *n, fields.Child("d_obs"));
  }
  return variant;
}

// The scenes' families in order of first appearance.
std::vector<std::string> Families(const std::vector<SuiteScene>& scenes) {
  std::vector<std::string> families;
  for (const SuiteScene& scene : scenes) {
    if (std::find(families.begin(), families.end(), scene.family) == families.end()) {
      families.push_back(scene.family);
    }
  }
  return families;
}

const YAML::Node& Sequence(const YamlReader& reader, const Fields& fields, std::string_view key) {
  const YAML::Node& node = fields.Required(key);
  if (!node.IsSequence() || node.size() == 0) {
    reader.Fail(node, std::string(key),
                "expected a non-empty sequence, got " + YamlReader::Describe(node));
  }
  return node;
}

Suite Parse(const YamlReader& reader, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) {
    reader.Fail(SourceMark{reader.file(), 1, 1}, "(document)",
                "expected a map with name, scenes and avoiders, got an empty document");
  }
  const Fields fields(
      reader, root, "",
      {"name", "seed", "scenes", "avoiders", "repetitions", "sensor_variants", "time_limit",
       "time_limit_factor", "time_limit_min", "motion_law", "d_obs", "output", "traces", "claims"});
  Suite suite;
  suite.file = reader.file();
  const YAML::Node& name = fields.Required("name");
  suite.name = reader.Text(name, "name");
  if (!IsPlainId(suite.name)) {
    reader.Fail(name, "name",
                "expected letters, digits, '_', '-' or '.' (not only dots: it names the "
                "output folder), got " +
                    YamlReader::Describe(name));
  }
  if (const YAML::Node* n = fields.Find("seed")) {
    suite.seed = static_cast<std::uint64_t>(reader.Integer(*n, "seed", 0, 1LL << 53));
  }
  std::set<std::string> seen;
  const YAML::Node& scenes = Sequence(reader, fields, "scenes");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    ParseSceneEntry(reader, scenes[i], "scenes[" + std::to_string(i) + "]", &suite.scenes, &seen);
  }
  const YAML::Node& avoiders = Sequence(reader, fields, "avoiders");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < avoiders.size(); ++i) {
    const std::string key = "avoiders[" + std::to_string(i) + "]";
    SuiteAvoider avoider = ParseAvoider(reader, avoiders[i], key);
    if (!ids.insert(avoider.id).second) {
      reader.Fail(avoiders[i], key + ".id",
                  "expected a unique id (one type with two settings needs two ids), got '" +
                      avoider.id + "' twice");
    }
    suite.avoiders.push_back(std::move(avoider));
  }
  if (const YAML::Node* n = fields.Find("repetitions")) {
    suite.repetitions = static_cast<int>(reader.Integer(*n, "repetitions", 1, 1000000));
  }
  if (const YAML::Node* n = fields.Find("sensor_variants")) {
    const YAML::Node& list = Sequence(reader, fields, "sensor_variants");
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = "sensor_variants[" + std::to_string(i) + "]";
      SuiteVariant variant = ParseVariant(reader, list[i], key);
      if (!names.insert(variant.name).second) {
        reader.Fail(list[i], key + ".name",
                    "expected a unique name, got '" + variant.name + "' twice");
      }
      suite.variants.push_back(std::move(variant));
    }
    (void)n;
  } else {
    suite.variants.push_back(SuiteVariant{"default", {}, {}, {}, {}, {}, {}});
  }
  if (const YAML::Node* n = fields.Find("time_limit")) {
    suite.time_limit_s = reader.InRange(*n, "time_limit", kTimeLimitRange_s);
  }
  if (const YAML::Node* n = fields.Find("time_limit_factor")) {
    if (suite.time_limit_s)
      reader.Fail(*n, "time_limit_factor", "expected time_limit or it, not both");
    suite.time_limit_factor = reader.InRange(*n, "time_limit_factor", kTimeLimitFactorRange);
  }
  if (const YAML::Node* n = fields.Find("time_limit_min")) {
    suite.time_limit_min_s = reader.InRange(*n, "time_limit_min", kTimeLimitMinRange_s);
  }
  if (const YAML::Node* n = fields.Find("motion_law")) {
    suite.motion_law = ParseMotionLaw(reader, *n, "motion_law");
  }
  if (const YAML::Node* n = fields.Find("d_obs")) suite.d_obs_from = ParseDObs(reader, *n, "d_obs");
  if (const YAML::Node* n = fields.Find("output")) suite.output_dir = reader.Text(*n, "output");
  if (const YAML::Node* n = fields.Find("traces")) suite.keep_traces = reader.Boolean(*n, "traces");
  if (const YAML::Node* n = fields.Find("claims")) {
    suite.claims = ParseSuiteClaims(reader, *n, "claims", Families(suite.scenes));
  }
  const double episodes = static_cast<double>(suite.scenes.size()) * suite.avoiders.size() *
                          suite.variants.size() * suite.repetitions;
  if (episodes > kMaxSuiteEpisodes) {
    reader.Fail(fields.Required("scenes"), "scenes",
                "expected a suite of at most 1e7 episodes (scenes x avoiders x sensor variants x "
                "repetitions), got " +
                    std::to_string(suite.scenes.size()) + " x " +
                    std::to_string(suite.avoiders.size()) + " x " +
                    std::to_string(suite.variants.size()) + " x " +
                    std::to_string(suite.repetitions));
  }
  return suite;
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Numbers exactly (17 significant digits), absent ones as "-".
std::string Exact(std::optional<double> value) { return value ? JsonNumber(*value) : "-"; }

std::string Assignments(const ParameterAssignments& assignments) {
  std::string text;
  for (const auto& [key, value] : assignments) text += key + "=" + value + ";";
  return text;
}

}  // namespace

std::string ReadPlainId(const YamlReader& reader, const YAML::Node& node, const std::string& key) {
  const std::string id = reader.Text(node, key);
  if (!IsPlainId(id)) {
    reader.Fail(node, key,
                "expected letters, digits, '_', '-' or '.' (not only dots), got " +
                    YamlReader::Describe(node));
  }
  return id;
}

Suite ParseSuite(const std::string& text, const std::string& file) {
  const YamlReader reader(file);
  const YAML::Node root = reader.Load(text);
  try {
    return Parse(reader, root);
  } catch (const YAML::Exception& e) {
    reader.Fail(reader.MarkOf(e.mark), "(yaml)", "expected a readable suite, got " + e.msg);
  }
}

Suite LoadSuite(const std::string& path) {
  if (const std::string problem = FileProblem(path); !problem.empty()) {
    throw InputError(path + ":0:0: (file): expected a readable suite file, but " + problem);
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSuite(text.str(), path);
}

std::vector<SuiteEpisode> ExpandSuite(const Suite& suite) {
  std::vector<SuiteEpisode> episodes;
  episodes.reserve(suite.scenes.size() * suite.variants.size() * suite.avoiders.size() *
                   static_cast<std::size_t>(suite.repetitions));
  for (std::size_t s = 0; s < suite.scenes.size(); ++s) {
    for (std::size_t v = 0; v < suite.variants.size(); ++v) {
      for (std::size_t a = 0; a < suite.avoiders.size(); ++a) {
        for (int r = 0; r < suite.repetitions; ++r) {
          SuiteEpisode episode;
          episode.index = episodes.size();
          episode.key = suite.scenes[s].id + "|" + suite.avoiders[a].id + "|" +
                        suite.variants[v].name + "|" + std::to_string(r);
          episode.scene = s;
          episode.avoider = a;
          episode.variant = v;
          episode.repetition = r;
          episode.seed = EpisodeSeed(suite.seed, episode.key);
          episodes.push_back(std::move(episode));
        }
      }
    }
  }
  return episodes;
}

std::string SuiteDigest(const Suite& suite) {
  // One line per item, fields separated by '|', so that no two suites give the same text.
  std::string text = "seed " + std::to_string(suite.seed) + "|repetitions " +
                     std::to_string(suite.repetitions) + "|time_limit " +
                     Exact(suite.time_limit_s) + "|factor " + Exact(suite.time_limit_factor) +
                     "|min " + Exact(suite.time_limit_min_s) + "|motion_law " +
                     std::string(suite.motion_law ? ToString(*suite.motion_law) : "-") +
                     (suite.d_obs_from ? "|d_obs " + std::string(ToString(*suite.d_obs_from)) : "") +
                     "\n";
  std::uint64_t file_bytes = kFnv1aOffsetBasis;
  for (const SuiteScene& scene : suite.scenes) {
    const SceneSource& source = scene.source;
    text += "scene " + scene.id + "|" + std::to_string(static_cast<int>(source.kind)) + "|" +
            source.generator + "|" + std::to_string(source.seed) + "|" +
            Assignments(source.parameters) + "|" + std::to_string(source.barn_world) + "|" +
            Exact(scene.time_limit_s) + "|" + Exact(scene.time_limit_factor) + "\n";
    if (source.kind == SceneSource::Kind::kFile) {
      // An edited scene file gives other episodes under the same key. An unreadable one adds
      // nothing here: building the scene reports it.
      std::ifstream in(source.file, std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      file_bytes = Fnv1a(bytes.str(), file_bytes);
    }
  }
  for (const SuiteAvoider& avoider : suite.avoiders) {
    text +=
        "avoider " + avoider.id + "|" + avoider.type + "|" + Assignments(avoider.parameters) + "\n";
  }
  for (const SuiteVariant& variant : suite.variants) {
    // The law and d_obs only when set, as the suite's d_obs above: a suite that sets neither
    // keeps the digest it had before variants could.
    text +=
        "variant " + variant.name + "|" + Exact(variant.noise_stddev_m) + "|" +
        Exact(variant.dropout_probability) + "|" + Exact(variant.resolution_deg) + "|" +
        Exact(variant.range_m) +
        (variant.motion_law ? "|motion_law " + std::string(ToString(*variant.motion_law)) : "") +
        (variant.d_obs_from ? "|d_obs " + std::string(ToString(*variant.d_obs_from)) : "") + "\n";
  }
  char digest[17];
  std::snprintf(digest, sizeof(digest), "%016llx",
                static_cast<unsigned long long>(Fnv1a(text, file_bytes)));
  return digest;
}

std::uint64_t EpisodeSeed(std::uint64_t suite_seed, std::string_view key) {
  const std::uint64_t hash = Fnv1a(key);
  // Kept below 2^53 so that the seed survives a round trip through JSON and spreadsheets.
  return SplitMix64(hash ^ SplitMix64(suite_seed)) >> 11;
}

std::optional<double> EpisodeTimeLimit(const Suite& suite, const SuiteScene& scene,
                                       std::optional<double> reference_time_s) {
  const bool have_reference = reference_time_s && *reference_time_s > 0.0;
  // Within the scenes' own limit of simulated time, however long the reference path.
  const auto from_factor = [&](double factor) {
    return std::min(kTimeLimitRange_s.high,
                    std::max(suite.time_limit_min_s, factor * *reference_time_s));
  };
  if (scene.time_limit_s) return scene.time_limit_s;
  if (scene.time_limit_factor && have_reference) return from_factor(*scene.time_limit_factor);
  if (suite.time_limit_s) return suite.time_limit_s;
  if (suite.time_limit_factor && have_reference) return from_factor(*suite.time_limit_factor);
  return std::nullopt;
}

std::optional<MotionLawKind> MotionLawOverride(const Suite& suite, const SuiteVariant& variant) {
  return variant.motion_law ? variant.motion_law : suite.motion_law;
}

std::optional<ObstacleDistanceFrom> DObsOverride(const Suite& suite, const SuiteVariant& variant) {
  return variant.d_obs_from ? variant.d_obs_from : suite.d_obs_from;
}

std::string SuiteOutputDir(const Suite& suite, const std::string& override_dir) {
  if (!override_dir.empty()) return override_dir;
  if (!suite.output_dir.empty()) return suite.output_dir;
  return "results/" + suite.name;
}

}  // namespace oabench
