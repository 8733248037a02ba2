#include "experiments/suite_runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"
#include "environments/range_sensor.h"
#include "experiments/atomic_file.h"
#include "experiments/episode_report.h"
#include "experiments/episode_runner.h"
#include "experiments/scene_geometry_json.h"
#include "experiments/suite_results.h"
#include "experiments/suite_timings.h"
#include "experiments/trace_writer.h"
#include "metrics/episode_trace.h"

namespace oabench {

namespace {

using Clock = std::chrono::steady_clock;

// A file name for the key: readable, and unique through a hash suffix.
// A file name for `key` (an episode key or a scene id): its characters kept where safe, '_'
// elsewhere, and a hash of the whole key so different keys never share a name.
// experiments/plots/plot_suite.py computes the same name for scene files (SafeFileName there).
std::string SafeFileName(const std::string& key, const char* extension) {
  std::string name;
  for (const char c : key) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.' || c == '=';
    name += ok ? c : '_';
  }
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : key) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  char suffix[20];
  std::snprintf(suffix, sizeof(suffix), "-%08llx", static_cast<unsigned long long>(hash >> 32));
  return name + suffix + extension;
}

std::string TraceFileName(const std::string& key) { return SafeFileName(key, ".csv"); }

// The scene with the sensor settings a suite's variant overrides (its motion law and d_obs go to
// the episode's options: MotionLawOverride, DObsOverride).
Scene WithSensorVariant(const Scene& scene, const SuiteVariant& variant) {
  Scene out = scene;
  if (variant.noise_stddev_m) out.sensor.noise_stddev_m = *variant.noise_stddev_m;
  if (variant.dropout_probability) out.sensor.dropout_probability = *variant.dropout_probability;
  if (variant.resolution_deg) out.sensor.resolution_deg = *variant.resolution_deg;
  if (variant.range_m) out.sensor.range_m = *variant.range_m;
  return out;
}

// The identity columns of an episode, with every other cell empty.
CsvRow IdentityRow(const Suite& suite, const SuiteEpisode& episode, const Scene* scene) {
  CsvRow row(EpisodeColumns().size());
  const auto set = [&](std::string_view column, std::string value) {
    row[ColumnIndex(column)] = std::move(value);
  };
  const SuiteScene& s = suite.scenes[episode.scene];
  const SuiteAvoider& a = suite.avoiders[episode.avoider];
  set("episode", std::to_string(episode.index));
  set("key", episode.key);
  set("scene", s.id);
  set("family", s.family);
  set("scene_name", scene != nullptr ? scene->name : "");
  set("avoider", a.id);
  set("avoider_type", a.type);
  set("parameters", FormatAssignments(a.parameters));
  set("variant", suite.variants[episode.variant].name);
  set("repetition", std::to_string(episode.repetition));
  set("seed", std::to_string(episode.seed));
  if (scene != nullptr) {
    const SuiteVariant& variant = suite.variants[episode.variant];
    set("motion_law",
        std::string(ToString(MotionLawOverride(suite, variant).value_or(scene->motion.kind))));
    set("d_obs",
        std::string(ToString(DObsOverride(suite, variant).value_or(scene->motion.d_obs_from))));
  }
  return row;
}

// The episode's metrics into its row, and the avoider's compute times into its timings row.
void FillMetrics(const EpisodeTrace& trace, const Scene& scene, const EpisodeReference& reference,
                 CsvRow* row, CsvRow* timing) {
  const auto set = [&](std::string_view column, std::string value) {
    (*row)[ColumnIndex(column)] = std::move(value);
  };
  const EpisodeMetrics m = ComputeEpisodeMetrics(trace, reference.context);
  set("outcome", std::string(ToString(trace.outcome)));
  set("reference_status", reference.path.solved ? "solved" : "unsolvable");
  set("time_s", NumberCell(m.time_s));
  set("steps", std::to_string(m.steps));
  set("path_length_m", NumberCell(m.path_length_m));
  set("mean_speed_mps", NumberCell(m.mean_speed_mps));
  set("min_clearance_m", NumberCell(m.min_clearance_m));
  set("final_goal_distance_m", NumberCell((trace.end_position_W - scene.goal_position_W).norm()));
  set("reference_length_m", NumberCell(reference.context.reference_length_m));
  set("path_length_ratio", NumberCell(m.efficiency.path_length_ratio));
  set("oscillation", NumberCell(m.oscillation_headline()));
  set("goal_deviation_max_deg", NumberCell(m.goal_deviation_max_deg));
  set("toward_obstacle_fraction", NumberCell(m.safety.toward_obstacle_fraction));
  set("time_to_goal_s", NumberCell(m.efficiency.time_to_goal_s));
  set("barn_score", NumberCell(m.efficiency.barn_score));
  set("inside_security_distance_fraction", NumberCell(m.safety.inside_security_distance_fraction));
  set("azimuth_reversals", std::to_string(m.oscillation.azimuth_reversals));
  set("elevation_reversals", std::to_string(m.oscillation.elevation_reversals));
  set("direction_change_deg_per_step", NumberCell(m.oscillation.direction_change_deg_per_step));
  set("direction_change_deg_per_m", NumberCell(m.oscillation.direction_change_deg_per_m));
  set("high_frequency_turn_fraction", NumberCell(m.oscillation.high_frequency_turn_fraction));
  set("goal_deviation_mean_deg", NumberCell(m.goal.deviation_mean_deg));
  set("goal_deviation_beyond_45_fraction", NumberCell(m.goal.beyond_45_deg_fraction));
  set("goal_deviation_beyond_90_fraction", NumberCell(m.goal.beyond_90_deg_fraction));
  set("progress_after_detour_m", NumberCell(m.goal.progress_after_detour_m));
  SetTiming(timing, "step_time_us_mean", m.step_time_us_mean);
  SetTiming(timing, "step_time_us_p50", m.compute.p50_us);
  SetTiming(timing, "step_time_us_p99", m.step_time_us_p99);
  SetTiming(timing, "step_time_us_max", m.compute.max_us);
  if (trace.outcome == EpisodeOutcome::kError) set("error", trace.error);
}

// Progress on stderr: a redrawn bar with ETA on a terminal, a plain line every 5% otherwise.
class Progress {
 public:
  Progress(std::ostream& out, std::size_t total, bool enabled, bool terminal)
      : out_(out),
        total_(total),
        enabled_(enabled && total > 0),
        terminal_(terminal),
        start_(Clock::now()) {}

  void Done(std::size_t done, std::size_t errors) {
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double eta = done > 0 ? elapsed * static_cast<double>(total_ - done) / done : 0.0;
    const int percent = static_cast<int>(100 * done / total_);
    char line[160];
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(kWidth * done / total_);
      std::snprintf(line, sizeof(line), "\r[%-*s] %zu/%zu %3d%%  %zu errors  elapsed %s  ETA %s ",
                    kWidth, std::string(filled, '#').c_str(), done, total_, percent, errors,
                    Duration(elapsed).c_str(), Duration(eta).c_str());
      out_ << line << (done == total_ ? "\n" : "") << std::flush;
      return;
    }
    const std::size_t step = std::max<std::size_t>(1, total_ / 20);
    if (done % step != 0 && done != total_) return;
    std::snprintf(line, sizeof(line), "%zu/%zu episodes (%d%%), %zu errors, elapsed %s, ETA %s\n",
                  done, total_, percent, errors, Duration(elapsed).c_str(), Duration(eta).c_str());
    out_ << line << std::flush;
  }

 private:
  static std::string Duration(double s) {
    char text[32];
    const long total = std::lround(s);
    if (total >= 3600) {
      std::snprintf(text, sizeof(text), "%ldh%02ldm", total / 3600, total / 60 % 60);
    } else {
      std::snprintf(text, sizeof(text), "%ldm%02lds", total / 60, total % 60);
    }
    return text;
  }
  std::ostream& out_;
  std::size_t total_;
  bool enabled_;
  bool terminal_;
  Clock::time_point start_;
};

// What the workers share: the suite, the scenes, the output and the per-scene reference paths.
class SharedRun {
 public:
  SharedRun(const Suite& suite, const std::vector<SuiteEpisode>& episodes,
            const std::vector<std::size_t>& todo, std::vector<std::optional<Scene>> scenes,
            std::ofstream& csv, std::ofstream& timings_csv, std::string out_dir, bool traces,
            const AvoiderFactory& factory, Progress& progress, std::size_t already_done)
      : suite_(suite),
        episodes_(episodes),
        todo_(todo),
        scenes_(std::move(scenes)),
        csv_(csv),
        timings_csv_(timings_csv),
        out_dir_(std::move(out_dir)),
        traces_(traces),
        factory_(factory),
        progress_(progress),
        done_(already_done),
        already_done_(already_done) {}

  void Work() {
    std::optional<std::pair<std::size_t, std::size_t>> world_key;
    std::unique_ptr<SimulatedWorld> world;
    while (true) {
      const std::size_t next = next_.fetch_add(1);
      if (next >= todo_.size()) return;
      const SuiteEpisode& episode = episodes_[todo_[next]];
      const Scene& scene = *scenes_[episode.scene];
      CsvRow row = IdentityRow(suite_, episode, &scene);
      CsvRow timing = NewTimingRow(Cell(row, "episode"), episode.key);
      double simulated_s = 0.0;
      const auto started = Clock::now();
      bool error = false;
      try {
        const std::pair key{episode.scene, episode.variant};
        if (!world || world_key != key) {
          world.reset();
          world = std::make_unique<SimulatedWorld>(
              WithSensorVariant(scene, suite_.variants[episode.variant]));
          world_key = key;
        }
        const EpisodeReference reference = Reference(episode.scene, *world);
        std::unique_ptr<Avoider> avoider = factory_(suite_.avoiders[episode.avoider]);
        EpisodeOptions options;
        options.seed = episode.seed;
        options.motion_law = MotionLawOverride(suite_, suite_.variants[episode.variant]);
        options.d_obs_from = DObsOverride(suite_, suite_.variants[episode.variant]);
        std::optional<double> reference_time_s;
        if (reference.path.solved && reference.context.reference_length_m &&
            scene.motion.max_speed_mps > 0.0) {
          reference_time_s = *reference.context.reference_length_m / scene.motion.max_speed_mps;
        }
        options.time_limit_s =
            EpisodeTimeLimit(suite_, suite_.scenes[episode.scene], reference_time_s);
        row[ColumnIndex("time_limit_s")] =
            NumberCell(options.time_limit_s.value_or(scene.time_limit_s));
        const EpisodeTrace trace = RunEpisode(*world, *avoider, options);
        simulated_s = trace.end_time_s;
        FillMetrics(trace, scene, reference, &row, &timing);
        error = trace.outcome == EpisodeOutcome::kError;
        if (traces_) {
          const std::string name = TraceFileName(episode.key);
          WriteFileAtomically(out_dir_ + "/traces/" + name, [&](std::ostream& out) {
            WriteTraceCsv(trace, out, ComputeTimeColumn::kLeftOut);
          });
          WriteFileAtomically(TimingsFolder(out_dir_) + "/traces/" + name,
                              [&](std::ostream& out) { WriteStepTimesCsv(trace, out); });
          row[ColumnIndex("trace_file")] = "traces/" + name;
        }
      } catch (const std::exception& e) {
        // The episode failed outside the avoider's step (its construction, the world, the
        // planner): recorded, and the suite goes on.
        row = IdentityRow(suite_, episode, &scene);
        row[ColumnIndex("outcome")] = "error";
        row[ColumnIndex("error")] = e.what();
        timing = NewTimingRow(Cell(row, "episode"), episode.key);
        error = true;
      }
      FinishTimingRow(&timing, std::chrono::duration<double>(Clock::now() - started).count());
      Append(row, timing, error, simulated_s);
    }
  }

  std::size_t ran() const { return done_ - already_done_; }
  std::size_t errors() const { return errors_; }
  double simulated_s() const { return simulated_s_; }

 private:
  // The scene's reference path: planned by the first worker that needs it, waited for by others.
  EpisodeReference Reference(std::size_t scene, const SimulatedWorld& world) {
    std::shared_future<EpisodeReference> future;
    std::optional<std::promise<EpisodeReference>> mine;
    {
      std::lock_guard<std::mutex> lock(reference_mutex_);
      const auto it = references_.find(scene);
      if (it == references_.end()) {
        mine.emplace();
        future = mine->get_future().share();
        references_.emplace(scene, future);
      } else {
        future = it->second;
      }
    }
    if (mine) {
      try {
        mine->set_value(PrepareEpisodeReference(world));
      } catch (...) {
        mine->set_exception(std::current_exception());
      }
    }
    return future.get();
  }

  void Append(const CsvRow& row, const CsvRow& timing, bool error, double simulated_s) {
    const std::string line = FormatCsvLine(row);
    const std::string timing_line = FormatCsvLine(timing);
    std::lock_guard<std::mutex> lock(output_mutex_);
    // One write of a whole line, flushed: a kill leaves at most a truncated last line. The
    // timings first: a kill between the two leaves a timings row without its episode, which
    // --resume drops as it runs the episode again.
    timings_csv_.write(timing_line.data(), static_cast<std::streamsize>(timing_line.size()));
    timings_csv_.flush();
    csv_.write(line.data(), static_cast<std::streamsize>(line.size()));
    csv_.flush();
    ++done_;
    if (error) ++errors_;
    simulated_s_ += simulated_s;
    progress_.Done(done_, errors_);
  }

  const Suite& suite_;
  const std::vector<SuiteEpisode>& episodes_;
  const std::vector<std::size_t>& todo_;
  const std::vector<std::optional<Scene>> scenes_;
  std::ofstream& csv_;
  std::ofstream& timings_csv_;
  std::string out_dir_;
  bool traces_;
  const AvoiderFactory& factory_;
  Progress& progress_;
  std::atomic<std::size_t> next_{0};
  std::mutex output_mutex_;
  std::size_t done_;
  std::size_t already_done_;
  std::size_t errors_ = 0;
  double simulated_s_ = 0.0;
  std::mutex reference_mutex_;
  std::map<std::size_t, std::shared_future<EpisodeReference>> references_;
};

std::string ShardText(const SuiteRunOptions& options) {
  if (options.shard_count == 1) return "all";
  return std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count);
}

}  // namespace

std::string FormatAssignments(const ParameterAssignments& assignments) {
  std::string text;
  for (const auto& [key, value] : assignments) {
    text += (text.empty() ? "" : ";") + key + "=" + value;
  }
  return text;
}

std::vector<std::size_t> ShardIndices(std::size_t episodes, int shard_index, int shard_count) {
  std::vector<std::size_t> indices;
  for (std::size_t i = static_cast<std::size_t>(shard_index); i < episodes;
       i += static_cast<std::size_t>(shard_count)) {
    indices.push_back(i);
  }
  return indices;
}

SuiteRunResult RunSuite(const Suite& suite, const SuiteRunOptions& options,
                        const AvoiderFactory& factory_in) {
  namespace fs = std::filesystem;
  std::ostream& log = options.log != nullptr ? *options.log : std::cerr;
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw InputError("--shard: expected I/N with 0 <= I < N");
  }
  const AvoiderFactory factory = factory_in ? factory_in : [](const SuiteAvoider& entry) {
    return CreateAvoider(entry.type, entry.parameters);
  };
  const auto started = Clock::now();
  const std::vector<SuiteEpisode> episodes = ExpandSuite(suite);
  const std::vector<std::size_t> shard =
      ShardIndices(episodes.size(), options.shard_index, options.shard_count);

  std::error_code error;
  const std::string csv_path = options.out_dir + "/episodes.csv";
  EpisodesHeader header =
      MakeEpisodesHeader(suite.name, suite.file, episodes.size(), ShardText(options));
  header.suite_digest = SuiteDigest(suite);

  // The rows already there (--resume): kept, and their keys not run again.
  std::map<std::string, std::size_t> index_of_key;
  for (const SuiteEpisode& e : episodes) index_of_key.emplace(e.key, e.index);
  std::vector<CsvRow> kept;
  const std::string timings_path = TimingsFolder(options.out_dir) + "/episodes.csv";
  std::vector<CsvRow> kept_timings;
  if (options.resume && fs::exists(csv_path, error)) {
    EpisodesFile existing = ReadEpisodesFile(csv_path);
    if (!existing.header.suite.empty() && existing.header.suite != suite.name) {
      throw InputError(csv_path + ": holds suite '" + existing.header.suite + "', not '" +
                       suite.name + "'; choose another --out");
    }
    // Rows of another definition of the suite (an edited seed, parameter, scene file, sensor
    // variant or time limit) have the same keys but are other episodes.
    if (!existing.header.suite_digest.empty() &&
        existing.header.suite_digest != header.suite_digest) {
      throw InputError(
          csv_path + ": --resume: expected the suite that wrote these rows (suite_digest " +
          existing.header.suite_digest + "), got one that differs (" + header.suite_digest +
          "): its seed, scenes, avoiders, parameters, sensor variants or time limits "
          "changed; run without --resume (the earlier results are moved aside) or "
          "choose another --out");
    }
    if (!existing.header.shard.empty() && existing.header.shard != header.shard) {
      throw InputError(csv_path + ": --resume: expected the shard of the run being resumed (" +
                       existing.header.shard + "), got " + header.shard +
                       "; join shards with `oabench merge`");
    }
    for (CsvRow& row : existing.rows) {
      const auto it = index_of_key.find(Cell(row, "key"));
      if (it == index_of_key.end() || std::to_string(it->second) != Cell(row, "episode")) {
        throw InputError(csv_path + ": holds episode '" + Cell(row, "key") +
                         "', which this suite does not have (was the suite edited?); choose "
                         "another --out");
      }
      // A row edited by hand (or by another tool) must still be a row this program writes: its
      // outcome decides every rate in the summary.
      const std::string& outcome = Cell(row, "outcome");
      bool known = false;
      for (const EpisodeOutcome o : {EpisodeOutcome::kSuccess, EpisodeOutcome::kCollision,
                                     EpisodeOutcome::kTimeout, EpisodeOutcome::kError}) {
        known = known || outcome == ToString(o);
      }
      if (!known) {
        throw InputError(csv_path + ": holds episode '" + Cell(row, "key") + "' with outcome '" +
                         outcome +
                         "', expected success, collision, timeout or error; choose another --out");
      }
      kept.push_back(std::move(row));
    }
    kept = CanonicalRows(std::move(kept));
    // Their wall-clock times, where the folder has them (it need not: timings/ is not committed).
    kept_timings = TimingsOfEpisodes(ReadTimingRows(timings_path), kept);
    if (existing.dropped_truncated) log << "resume: dropped a truncated last line\n";
    if (existing.dropped_malformed > 0) {
      log << "resume: dropped " << existing.dropped_malformed << " malformed rows\n";
    }
  }
  std::vector<bool> have(episodes.size(), false);
  for (const CsvRow& row : kept) have[index_of_key.at(Cell(row, "key"))] = true;
  std::vector<std::size_t> todo;
  std::size_t already_done = 0;
  for (const std::size_t i : shard) {
    if (have[i]) {
      ++already_done;
    } else {
      todo.push_back(i);
    }
  }

  // Every scene that will run is built now, so that a bad one stops the run before it starts.
  std::vector<std::optional<Scene>> scenes(suite.scenes.size());
  for (const std::size_t i : todo) {
    const std::size_t s = episodes[i].scene;
    if (scenes[s]) continue;
    const SuiteScene& entry = suite.scenes[s];
    try {
      scenes[s] = BuildScene(entry.source);
    } catch (const InputError& e) {
      // A scene file's errors name their place in it; a generator's or BARN world's name only
      // the scene, so they get the suite entry's place.
      if (entry.source.kind == SceneSource::Kind::kFile || entry.place.empty()) throw;
      throw InputError(entry.place + ": " + e.what());
    }
  }
  // Every sensor variant must give each of its scenes a sensor with rays.
  for (const std::size_t i : todo) {
    const SuiteEpisode& episode = episodes[i];
    try {
      ValidateSensorGrid(
          WithSensorVariant(*scenes[episode.scene], suite.variants[episode.variant]).sensor);
    } catch (const InputError& e) {
      throw InputError((suite.file.empty() ? std::string("suite") : suite.file) +
                       ": sensor_variants[" + std::to_string(episode.variant) + "] ('" +
                       suite.variants[episode.variant].name + "') on scene '" +
                       suite.scenes[episode.scene].id + "': " + e.what());
    }
  }

  // Repetitions differ only by the seed of the sensor's noise, dropout and faults; the rest of an
  // episode is deterministic. A variant that draws none of them on a scene repeats one episode,
  // which adds nothing to the rates and would narrow their intervals falsely: say so, once per
  // variant.
  for (std::size_t v = 0; suite.repetitions > 1 && v < suite.variants.size(); ++v) {
    int noiseless_scenes = 0;
    for (const std::optional<Scene>& scene : scenes) {
      noiseless_scenes +=
          scene && !WithSensorVariant(*scene, suite.variants[v]).sensor.DrawsAtRandom();
    }
    if (noiseless_scenes > 0) {
      log << "warning: sensor variant '" << suite.variants[v].name << "' has no noise, dropout or "
          << "faults on " << noiseless_scenes << " scene(s): its " << suite.repetitions
          << " repetitions there are one episode run " << suite.repetitions
          << " times, and the summary counts each (use repetitions: 1, or give the variant "
             "noise)\n";
    }
  }

  // Only now, with the suite's every scene and variant known to be good, is the folder touched.
  // Nothing a user ran is lost: a complete or partial earlier result set in the folder is moved
  // aside whole (DIR.previous-N) unless --resume asks to complete it.
  if (!options.resume) {
    MoveEarlierResultsAside(options.out_dir, "oabench run", "--out",
                            "pass --resume or choose another --out");
  }
  CreateResultsFolder(options.out_dir, "--out");
  CreateResultsFolder(TimingsFolder(options.out_dir), "--out");
  // Temporaries of a killed earlier run (the folder is being resumed or was just created).
  for (const std::string& sub :
       {options.out_dir, options.out_dir + "/traces", options.out_dir + "/scenes",
        TimingsFolder(options.out_dir), TimingsFolder(options.out_dir) + "/traces"}) {
    RemoveStaleTemporaries(sub);
  }
  // The files are rewritten with the kept rows (dropping a truncated line), then appended to.
  WriteEpisodesFile(csv_path, header, kept);
  WriteTimingsFile(timings_path, kept_timings);
  std::ofstream csv(csv_path, std::ios::binary | std::ios::app);
  if (!csv) throw InputError(csv_path + ": cannot open for appending");
  std::ofstream timings_csv(timings_path, std::ios::binary | std::ios::app);
  if (!timings_csv) throw InputError(timings_path + ": cannot open for appending");
  if (suite.keep_traces) {
    fs::create_directories(options.out_dir + "/traces", error);
    fs::create_directories(TimingsFolder(options.out_dir) + "/traces", error);
    // The scenes' geometry beside the traces, so the plots can draw the obstacles under the
    // trajectories (experiments/plots/plot_suite.py). Small: the suites' scenes are primitives.
    const std::string scenes_dir = options.out_dir + "/scenes";
    fs::create_directories(scenes_dir, error);
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      if (!scenes[s]) continue;
      WriteFileAtomically(scenes_dir + "/" + SafeFileName(suite.scenes[s].id, ".json"),
                          [&](std::ostream& out) { WriteSceneGeometryJson(*scenes[s], out); });
    }
  }

  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs =
      std::max(1, std::min<int>(options.jobs > 0 ? options.jobs : cores,
                                static_cast<int>(std::max<std::size_t>(1, todo.size()))));
  Progress progress(log, shard.size(), options.progress, options.log == nullptr && ::isatty(2));
  SharedRun run(suite, episodes, todo, std::move(scenes), csv, timings_csv, options.out_dir,
                suite.keep_traces, factory, progress, already_done);
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) workers.emplace_back([&run] { run.Work(); });
  for (std::thread& worker : workers) worker.join();
  csv.close();
  timings_csv.close();

  // The canonical order, whatever order the workers finished in.
  EpisodesFile finished = ReadEpisodesFile(csv_path);
  const std::vector<CsvRow> rows = CanonicalRows(std::move(finished.rows));
  WriteEpisodesFile(csv_path, header, rows);
  WriteTimingsFile(timings_path, TimingsOfEpisodes(ReadTimingRows(timings_path), rows));

  SuiteRunResult result;
  result.in_shard = shard.size();
  result.already_done = already_done;
  result.ran = run.ran();
  result.errors = run.errors();
  result.simulated_time_s = run.simulated_s();
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace oabench
