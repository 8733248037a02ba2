// `oabench replay`: a recorded episode drawn step by step (video, GIF or PNG frames).
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include "algorithms/input_error.h"
#include "experiments/atomic_file.h"
#include "experiments/command_line.h"
#include "experiments/commands.h"
#include "experiments/decision_data.h"
#include "experiments/episode_recording.h"
#include "experiments/json_values.h"
#include "experiments/json_writer.h"
#include "experiments/python_plot.h"
#include "experiments/recording_replay.h"
#include "experiments/scene_geometry_json.h"

namespace oabench {

namespace {

constexpr const char* kReplayHelp =
    R"(usage: oabench replay RECORDING --out FILE.mp4|FILE.gif|FOLDER [options]

Replays a recorded episode (`oabench episode ... --record DIR`; RECORDING is the .oarec file, or
DIR when it holds one) and draws every N-th step: the scene from above and from the side with
the trajectory so far, beside the avoider's own picture of its decision (the ORM's angular map,
VFH's histogram, the potential field's forces). The avoider is run again on every recorded
step, so its memory is what it was; the command says whether every answer matched the
recording.

options:
  --out PATH        FILE.mp4 (H.264) or FILE.gif, encoded with ffmpeg; without ffmpeg the PNG
                    frames go to FILE_frames/ instead (with a warning). Any other PATH is a
                    folder (made if missing) that receives frame_00000.png, ...
  --every N         draw every N-th step (and the last); default: the smallest N that keeps
                    the frame count at 60 or less (a 200-step episode: every 4th step, about
                    half a minute)
  --fps F           frames per second of the video (default 10)
  --avoider NAME    replay another avoider on the recorded inputs (default: the recorded one)
  --set KEY=VALUE   an avoider parameter (repeatable), over the recorded values
Frames are 1280 x 720 pixels. Exit 0 when done; 2 for bad input; 1 when drawing failed.
)";

constexpr int kDefaultMaxFrames = 60;
// The ORM map of a frame: 3 degree cells (the thesis' sector size), half the work of --plot's.
constexpr double kFrameMapCellRad = 3.0 * std::numbers::pi / 180.0;

void WriteStartLine(const RecordingHeader& header, const Scene* scene,
                    const std::vector<Eigen::Vector3d>& trajectory_W, int frames,
                    std::ostream& out) {
  out << "{\"header\": {\"scene_source\": " << JsonQuote(header.scene_source)
      << ", \"scene_name\": " << JsonQuote(header.scene_name)
      << ", \"avoider\": " << JsonQuote(header.avoider) << ", \"seed\": " << header.seed
      << ", \"motion_law\": " << JsonQuote(header.motion_law)
      << ", \"control_period_s\": " << JsonNumber(header.control_period_s) << "}, \"scene\": ";
  if (scene) {
    WriteSceneGeometryJson(*scene, out);
  } else {
    out << "null";
  }
  out << ", \"trajectory_W\": [";
  for (size_t k = 0; k < trajectory_W.size(); ++k) {
    if (k) out << ", ";
    WriteJsonVector(out, trajectory_W[k], 6);
  }
  out << "], \"frames\": " << frames << "}\n";
}

}  // namespace

int RunReplayCommand(std::vector<std::string> arguments) {
  ArgumentReader reader("replay", std::move(arguments));
  std::optional<std::string> from, out_path, avoider_name;
  std::optional<std::uint64_t> every;
  double fps = 10.0;
  ParameterAssignments overrides;
  while (!reader.done()) {
    const std::string flag = reader.Take();
    if (flag == "--help" || flag == "-h") {
      std::cout << kReplayHelp;
      return 0;
    } else if (flag == "--out") {
      out_path = reader.TakeValue(flag);
    } else if (flag == "--every") {
      every = reader.TakeUnsigned(flag, 1, 1000000000);  // an episode's most steps (1e6 s / 1 ms)
    } else if (flag == "--fps") {
      fps = reader.TakeDouble(flag);
      if (!(fps > 0.0 && fps <= 120.0)) reader.Fail("--fps: expected a number in (0, 120]");
    } else if (flag == "--avoider") {
      avoider_name = reader.TakeValue(flag);
    } else if (flag == "--set") {
      reader.TakeAssignment(flag, &overrides);
    } else if (!flag.empty() && flag[0] == '-') {
      reader.FailUnknownOption(flag);
    } else if (from) {
      reader.Fail("one recording expected, got a second: '" + flag + "'");
    } else {
      from = flag;
    }
  }
  if (!from) reader.FailMissing("a recording folder (oabench episode --record DIR)");
  if (!out_path) reader.FailMissing("--out FILE.mp4|FILE.gif|FOLDER");
  namespace fs = std::filesystem;
  const std::string extension = fs::path(*out_path).extension().string();
  const bool video = extension == ".mp4" || extension == ".gif";
  std::error_code error;
  if (video) {
    CheckWritableFilePath(*out_path, "--out");
  } else if (fs::exists(*out_path, error) && !fs::is_directory(*out_path, error)) {
    reader.Fail("--out '" + *out_path +
                "': expected FILE.mp4, FILE.gif or a folder for the PNG "
                "frames; it is a file");
  } else if (!fs::exists(*out_path, error)) {
    // replay.py makes the folder once every frame is drawn (so that bad input or an interrupted
    // replay leaves none): its parent must be there to hold it.
    CheckWritableFilePath(*out_path, "--out", "a folder for the PNG frames");
  }

  const std::string path = ResolveRecordingPath(*from);
  // First pass: the step count and the whole trajectory (for the frames' faint full path).
  std::vector<Eigen::Vector3d> trajectory_W;
  RecordingHeader header;
  {
    RecordingReader counting(path);
    header = counting.header();
    RecordedStep step;
    while (counting.Next(&step)) trajectory_W.push_back(step.position_W);
  }
  const int steps = static_cast<int>(trajectory_W.size());
  if (steps == 0) throw InputError("recording '" + path + "' holds no step");
  const int stride = every ? static_cast<int>(std::min<std::uint64_t>(*every, steps))
                           : (steps + kDefaultMaxFrames - 1) / kDefaultMaxFrames;
  const int frames = (steps - 1) / stride + 1 + ((steps - 1) % stride != 0 ? 1 : 0);

  ReplayAvoider replay = MakeReplayAvoider(header, avoider_name, overrides);
  std::string warning;
  const std::optional<Scene> scene = RebuildRecordedScene(header, &warning);
  if (!scene) std::cerr << "warning: " << warning << "\n";

  const std::string command =
      PlotScriptCommand("replay.py", {"-", *out_path, "--fps", JsonNumber(fps)});
  // A python that dies mid-stream must give an error message, not a silent SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  FILE* pipe = popen(command.c_str(), "w");
  if (!pipe) throw std::runtime_error("cannot start " + command);
  // The frames are streamed to python as they are computed, so both run at once.
  auto send = [&](const std::string& text) {
    return std::fwrite(text.data(), 1, text.size(), pipe) == text.size();
  };
  std::ostringstream line;
  WriteStartLine(header, scene ? &*scene : nullptr, trajectory_W, frames, line);
  bool sent = send(line.str());

  RecordingReader recording(path);
  RecordedStep step;
  AvoiderOutput output;
  std::string step_error;
  int differing = 0;
  int first_differing = -1;
  replay.avoider->Reset();
  while (sent && recording.Next(&step)) {
    const bool answered = StepOnRecordedInput(*replay.avoider, step, &output, &step_error);
    if (!CompareWithRecording(step, answered ? &output : nullptr, step_error).empty()) {
      if (differing++ == 0) first_differing = step.index;
    }
    const bool drawn = step.index % stride == 0 || step.index == steps - 1;
    if (!drawn || !answered) continue;
    const AvoiderInput input = step.Input();
    DecisionContext context;
    context.avoider = replay.avoider.get();
    context.parameters = &replay.parameters;
    context.input = &input;
    context.output = &output;
    context.step = step.index;
    context.source = path;
    context.map_cell_size_rad = kFrameMapCellRad;
    line.str("");
    WriteDecisionJson(context, line);
    sent = send(line.str());
  }
  const int status = pclose(pipe);
  if (!sent || status != 0) {
    throw std::runtime_error("replay.py failed (" + command + ", status " + std::to_string(status) +
                             ")");
  }
  std::cout << "replayed " << steps << " steps of " << path << " with " << replay.name << ", "
            << frames << " frames (every " << stride << ") -> " << *out_path << "\n";
  if (differing == 0) {
    std::cout << "every answer is identical to the recording\n";
  } else {
    std::cout << differing << " answers differ from the recording (first at step "
              << first_differing << ")" << (replay.as_recorded ? ": NOT reproduced" : "") << "\n";
  }
  return 0;
}

}  // namespace oabench
