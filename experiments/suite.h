#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/motion_law.h"
#include "algorithms/parameters.h"
#include "environments/scene_source.h"
#include "experiments/suite_claims.h"

namespace YAML {
class Node;
}

namespace oabench {

class YamlReader;

// One scene of a suite: where it comes from, and what tables call it.
struct SuiteScene {
  SceneSource source;  // for files, `source.file` is the resolved path that is loaded
  std::string id;      // stable episode-key part: the path as written, "barn/17", "forest/seed=3"
  std::string family;  // SceneSource::Family()
  // "file:line:column: key" of the entry that named it ("" when built in code): a generator's
  // or BARN world's build errors (a parameter conflict, a missing BARN folder) get this place.
  std::string place;
  std::optional<double> time_limit_s;  // this entry's `time_limit`, over the suite's
  // This entry's `time_limit_factor` k: time limit = k x reference time (see TimeLimitRule).
  std::optional<double> time_limit_factor;
  // Figures published for this scene (the thesis' Chapter 4), shown beside ours in summary.md.
  std::optional<double> published_time_s;
  std::optional<double> published_mean_speed_mps;
  std::string published_source;
};

// One avoider entry: a registered type with a parameter set, under an id of its own, so that one
// type can appear with two settings.
struct SuiteAvoider {
  std::string id;
  std::string type;
  ParameterAssignments parameters;
};

// A named variant of every scene (a suite's `sensor_variants` entry): it overrides the scene's
// sensor noise and dropout (and, to trade fidelity for speed in large suites, its grid resolution
// and range), and may run the robot under another motion law or d_obs, so that one suite compares
// laws row by row.
struct SuiteVariant {
  std::string name;
  std::optional<double> noise_stddev_m;
  std::optional<double> dropout_probability;
  std::optional<double> resolution_deg;
  std::optional<double> range_m;
  std::optional<MotionLawKind> motion_law;         // over the suite's and the scene's
  std::optional<ObstacleDistanceFrom> d_obs_from;  // over the suite's and the scene's
};

// An experiment suite, as experiments/suites/README.md documents its YAML.
struct Suite {
  std::string name;
  std::string file;  // where it was read from ("" when built in code)
  std::uint64_t seed = 0;
  std::vector<SuiteScene> scenes;
  std::vector<SuiteAvoider> avoiders;
  int repetitions = 1;
  std::vector<SuiteVariant> variants;   // never empty: {"default"} when the file names none
  std::optional<double> time_limit_s;   // overrides every scene's time_limit
  // time limit = max(time_limit_min_s, k x reference path length / robot.max_speed) when the
  // scene's reference path is solved (an entry's own time_limit or factor comes first).
  std::optional<double> time_limit_factor;
  double time_limit_min_s = 0.0;  // floor of a factor-based limit
  std::optional<MotionLawKind> motion_law;         // overrides every scene's control.motion_law
  std::optional<ObstacleDistanceFrom> d_obs_from;  // overrides every scene's control.d_obs
  std::string output_dir;   // "" -> results/<name>
  bool keep_traces = true;  // write DIR/traces/<key>.csv per episode
  // The claims measured over the episodes (DIR/claims.md); like published figures, they decide
  // no episode, so they are not in the suite's digest.
  std::vector<SuiteClaim> claims;
};

// The text of `node`, which must be an id of letters, digits, '_', '-' and '.', not only dots
// (the form of avoider ids and variant and claim names: they end up in episode keys, CSV cells
// and file names); else an InputError "file:line:column: key: expected ...".
std::string ReadPlainId(const YamlReader& reader, const YAML::Node& node, const std::string& key);

// Reads a suite file. Scene file paths are resolved against the suite file's folder first, then
// the current folder. Every error is an InputError starting "file:line:column: key: ".
Suite LoadSuite(const std::string& path);
Suite ParseSuite(const std::string& text, const std::string& file);

// One episode of the expanded suite.
struct SuiteEpisode {
  std::size_t index = 0;  // position in the canonical order
  std::string key;        // "<scene id>|<avoider id>|<variant>|<repetition>", unique
  std::size_t scene = 0;  // indices into Suite::scenes, avoiders, variants
  std::size_t avoider = 0;
  std::size_t variant = 0;
  int repetition = 0;
  std::uint64_t seed = 0;  // EpisodeSeed(suite.seed, key)
};

// The canonical order: scene, then variant, then avoider, then repetition, so that consecutive
// episodes share a world. The same suite always expands to the same list.
std::vector<SuiteEpisode> ExpandSuite(const Suite& suite);

// A fingerprint of everything in the suite that decides its episodes' rows: the seed, the
// repetitions, the time-limit rules, the motion law and d_obs, every scene entry (a scene file's
// bytes included), every avoider with its parameters and every variant (its motion law and d_obs
// included); not its name, output folder, traces flag, published figures or claims. 16 hex digits
// (FNV-1a 64). `oabench run --resume` and `oabench merge` refuse to join rows of suites whose
// fingerprints differ.
std::string SuiteDigest(const Suite& suite);

// The episode's seed from the suite seed and the episode key (a stable 64-bit hash: FNV-1a of
// the key mixed with the suite seed by splitmix64), so that it depends on neither the thread nor
// the order nor which other episodes run.
std::uint64_t EpisodeSeed(std::uint64_t suite_seed, std::string_view key);

// The time limit (s) of an episode of `scene`, overriding the scene file's own, or nullopt to
// keep the scene's: the entry's `time_limit`, else its `time_limit_factor`, else the suite's
// `time_limit`, else the suite's `time_limit_factor`. A factor k gives
// max(time_limit_min, k * reference_time_s) and needs a reference time (the reference path's
// length over the robot's max speed); without one (an unsolvable scene) a factor falls through to
// the next rule. So that the limit fits the scene: a flat limit over scenes of different sizes
// cuts long paths short and lets hopeless runs on short ones go on for long.
std::optional<double> EpisodeTimeLimit(const Suite& suite, const SuiteScene& scene,
                                       std::optional<double> reference_time_s);

// What an episode of `variant` overrides of its scene's control.motion_law and control.d_obs:
// the variant's setting, else the suite's; nullopt keeps the scene's. The runner passes it to
// the episode and writes the law it gives into episodes.csv, so the two cannot disagree.
std::optional<MotionLawKind> MotionLawOverride(const Suite& suite, const SuiteVariant& variant);
std::optional<ObstacleDistanceFrom> DObsOverride(const Suite& suite, const SuiteVariant& variant);

// The output folder: the override, else the suite's `output`, else results/<name>.
std::string SuiteOutputDir(const Suite& suite, const std::string& override_dir);

}  // namespace oabench
