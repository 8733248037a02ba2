#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"
#include "environments/scene.h"
#include "environments/scene_source.h"
#include "experiments/atomic_file.h"
#include "experiments/command_line.h"
#include "experiments/commands.h"
#include "experiments/episode_recording.h"
#include "experiments/episode_report.h"
#include "experiments/episode_runner.h"
#include "experiments/trace_writer.h"

namespace oabench {

namespace {

constexpr const char* kEpisodeHelp = R"(usage: oabench episode SCENE --avoider NAME [options]

Runs one closed-loop episode of avoider NAME in scene SCENE: a scene file (YAML; see
scenes/README.md), a generated scene gen:NAME[:seed=N][:KEY=VALUE,...] (`oabench list`), or a
BARN world barn:N (N in 0..299):
sense (Bullet ray casting) -> avoid -> motion law -> integrate -> collision check (FCL), until
success, collision, timeout or error. Exit 0 whatever the outcome; exit 2 for bad input.

options:
  --avoider NAME          the avoider (required; `oabench list` shows them)
  --set KEY=VALUE         set an avoider parameter (repeatable; `oabench list --parameters`)
  --seed N                seed of the sensor's noise and dropout (default 0)
  --motion-law LAW        thesis (the thesis' holonomic robot: it translates along the chosen
                          direction while its front turns toward it; the default), heading (a
                          non-holonomic robot translating along its front) or holonomic (ideal:
                          along the chosen direction at once), overriding control.motion_law
  --d-obs FROM            surface (default) or centre: where the motion law's distance to the
                          closest obstacle is measured from, overriding the scene's control.d_obs
  --time-limit S          simulated seconds before a timeout, overriding the scene's time_limit
  --no-slow-down          drop the motion law's speed reduction inside the security distance
                          (control.slow_down: false), e.g. to drive `straight` into a wall
  --json                  print the result as one JSON object on stdout; it includes the
                          reference-path metrics, so the first --json run of a scene plans its
                          OMPL reference (up to a few seconds) and caches it ($OABENCH_PLAN_CACHE,
                          default ~/.cache/oabench/plans)
  --trace FILE.csv        write the per-step trace (written whole at the end, or not at all)
  --record DIR            keep every step's avoider input and answer in
                          DIR/<scene>.<avoider>.seed<N>.oarec (zlib-compressed; written whole at
                          the end, or not at all; DIR is created if its parent exists), for
                          `oabench step --from` and `oabench replay` (experiments/RECORDING.md)
)";

// The folder of --record: an existing writable folder, or one that can be made in an existing
// parent. Checked (and made) before the episode runs.
void PrepareRecordFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error)) {
    throw InputError("--record '" + dir + "': is a file, expected a folder");
  }
  if (!fs::exists(dir, error) && !fs::create_directory(dir, error)) {
    throw InputError("--record '" + dir + "': cannot create the folder (" + error.message() + ")");
  }
}

}  // namespace

int RunEpisodeCommand(std::vector<std::string> arguments) {
  ArgumentReader reader("episode", std::move(arguments));
  std::optional<std::string> scene_path;
  std::optional<std::string> avoider_name;
  std::optional<std::string> trace_path;
  std::optional<std::string> record_dir;
  ParameterAssignments assignments;
  EpisodeOptions options;
  bool json = false;
  while (!reader.done()) {
    const std::string flag = reader.Take();
    if (flag == "--help" || flag == "-h") {
      std::cout << kEpisodeHelp;
      return 0;
    } else if (flag == "--avoider") {
      avoider_name = reader.TakeValue(flag);
    } else if (flag == "--set") {
      reader.TakeAssignment(flag, &assignments);
    } else if (flag == "--seed") {
      options.seed = reader.TakeUnsigned(flag);
    } else if (flag == "--motion-law") {
      const std::string law = reader.TakeValue(flag);
      try {
        options.motion_law = ParseMotionLawKind(law);
      } catch (const InputError&) {
        reader.Fail("--motion-law: expected " + std::string(MotionLawNames()) + ", got '" +
                    law + "'");
      }
    } else if (flag == "--d-obs") {
      const std::string from = reader.TakeValue(flag);
      try {
        options.d_obs_from = ParseObstacleDistanceFrom(from);
      } catch (const InputError&) {
        reader.Fail("--d-obs: expected surface or centre, got '" + from + "'");
      }
    } else if (flag == "--time-limit") {
      options.time_limit_s = reader.TakeDouble(flag);
      if (!kTimeLimitRange_s.Contains(*options.time_limit_s)) {
        reader.Fail("--time-limit: expected a number of seconds in " +
                    kTimeLimitRange_s.ToString());
      }
    } else if (flag == "--no-slow-down") {
      options.slow_down = false;
    } else if (flag == "--json") {
      json = true;
    } else if (flag == "--trace") {
      trace_path = reader.TakeValue(flag);
    } else if (flag == "--record") {
      record_dir = reader.TakeValue(flag);
    } else if (!flag.empty() && flag[0] == '-') {
      reader.FailUnknownOption(flag);
    } else if (scene_path) {
      reader.Fail("one scene file expected, got a second: '" + flag + "'");
    } else {
      scene_path = flag;
    }
  }
  if (!scene_path) reader.FailMissing("a scene (a file, gen:NAME or barn:N)");
  if (!avoider_name) reader.FailMissing("--avoider NAME");
  // Every input is checked before anything runs or is written.
  std::unique_ptr<Avoider> avoider = CreateAvoider(*avoider_name, assignments);
  if (trace_path) CheckWritableFilePath(*trace_path, "--trace");
  const SceneSource source = ParseSceneSource(*scene_path);
  SimulatedWorld world(BuildScene(source));
  MotionLawParameters law = world.scene().motion;
  law.kind = options.motion_law.value_or(law.kind);
  law.d_obs_from = options.d_obs_from.value_or(law.d_obs_from);
  std::unique_ptr<EpisodeRecorder> recorder;
  if (record_dir) {
    PrepareRecordFolder(*record_dir);
    recorder = std::make_unique<EpisodeRecorder>(
        (std::filesystem::path(*record_dir) /
         RecordingFileName(source, *avoider_name, options.seed))
            .string(),
        MakeRecordingHeader(*scene_path, world.scene(), *avoider_name, assignments, options));
    options.observer = recorder.get();
  }

  const EpisodeTrace trace = RunEpisode(world, *avoider, options);
  if (recorder) recorder->Finish(trace);

  if (trace_path) {
    WriteFileAtomically(*trace_path, [&](std::ostream& out) { WriteTraceCsv(trace, out); });
  }
  if (json) {
    // The reference path: planned on first use with the default planner, cached after.
    WriteEpisodeJson(world.scene(), *avoider_name, ResolveParameters(*avoider_name, assignments),
                     options.seed, law, trace, PrepareEpisodeReference(world), std::cout);
  } else {
    WriteEpisodeText(world.scene(), *avoider_name, trace, std::cout);
  }
  if (recorder) std::cerr << "recording: " << recorder->path() << "\n";
  return 0;
}

}  // namespace oabench
