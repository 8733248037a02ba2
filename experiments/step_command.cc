// `oabench step`: one decision of an avoider, on a recorded step or on a point file, printed
// (--json) and drawn (--plot).
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"
#include "environments/scene.h"
#include "experiments/atomic_file.h"
#include "experiments/command_line.h"
#include "experiments/commands.h"
#include "experiments/decision_data.h"
#include "experiments/episode_recording.h"
#include "experiments/json_values.h"
#include "experiments/json_writer.h"
#include "experiments/python_plot.h"
#include "experiments/recording_replay.h"

namespace oabench {

namespace {

constexpr const char* kStepHelp = R"(usage: oabench step --from RECORDING --step K [options]
       oabench step --points FILE --goal X,Y,Z [options]

Runs one decision of an avoider and prints its answer and debug record.

--from: a step of an episode recorded with `oabench episode ... --record DIR` (RECORDING is the
.oarec file, or DIR when it holds one). The avoider is fed the recorded steps 0..K-1 first, so
that its memory (the ORM's kept sub goal, VFH's hysteresis and previous direction) is what it
was, then step K. With the recorded avoider and parameters the answer is the recorded one, bit
for bit; the output says whether it is.
--points: obstacle points in the robot frame (x ahead, y left, z up; metres), one point a line
as three numbers separated by spaces, tabs, commas or semicolons (`x y z`, `x,y,z`); '#' starts
a comment; an optional first line of three column names (each starting with a letter, as
`x,y,z`). NaN and inf are allowed (dirty sensor data). The avoider starts fresh, at the origin,
heading e_x.

options:
  --from RECORDING      a recording (file, or folder that holds one)
  --step K              the step to replay, 0-based (with --from)
  --points FILE         a point file (instead of --from)
  --goal X,Y,Z          the goal in the robot frame, metres (with --points)
  --radius R            the robot radius, metres (with --points; default 0.3)
  --avoider NAME        the avoider (default: the recorded one; with --points: orm)
  --set KEY=VALUE       an avoider parameter (repeatable); with the recorded avoider it
                        overrides the recorded value
  --json                print the answer as one JSON object
  --plot OUT.png|.svg   draw the decision with matplotlib: for orm the angular map (S1, S2,
                        boundaries, sub goals, target, u_dom, u_sol, the case), for vfh3d its
                        histograms, for potential_field its forces, and the scene around the
                        robot from above and from the side. The picture's data is kept beside
                        it as OUT.png.json or OUT.svg.json (experiments/RECORDING.md)
Exit 0 when the decision ran (whether or not it matches the recording); 2 for bad input.
)";

// "X,Y,Z" as a finite vector.
Eigen::Vector3d ParseVector(const ArgumentReader& reader, std::string_view flag,
                            const std::string& text) {
  Eigen::Vector3d v;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int k = 0; k < 3; ++k) {
    const auto [next, ec] = std::from_chars(p, end, v[k]);
    const bool separator_ok = k < 2 ? (next < end && *next == ',') : next == end;
    if (ec != std::errc() || !std::isfinite(v[k]) || !separator_ok) {
      reader.Fail(std::string(flag) + ": expected three numbers X,Y,Z, got '" + text + "'");
    }
    if (!(std::abs(v[k]) <= kMaxSceneLengthM)) {
      reader.Fail(std::string(flag) +
                  ": expected three numbers in [-1e6, 1e6] (metres, as in a "
                  "scene), got '" +
                  text + "'");
    }
    p = next + 1;
  }
  return v;
}

// One token of a point file line, with its 1-based column.
struct Token {
  std::string text;
  int column;
};

std::vector<Token> SplitPointLine(const std::string& line) {
  std::vector<Token> tokens;
  size_t k = 0;
  while (k < line.size()) {
    const char c = line[k];
    if (c == '#') break;
    if (c == ',' || c == ' ' || c == '\t' || c == '\r' || c == ';') {
      ++k;
      continue;
    }
    const size_t start = k;
    while (k < line.size() && line[k] != ',' && line[k] != ' ' && line[k] != '\t' &&
           line[k] != '\r' && line[k] != ';' && line[k] != '#') {
      ++k;
    }
    tokens.push_back({line.substr(start, k - start), static_cast<int>(start) + 1});
  }
  return tokens;
}

bool ParseNumber(const std::string& text, double* value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && ptr == text.data() + text.size();
}

std::vector<Eigen::Vector3d> ReadPointFile(const std::string& path) {
  std::ifstream in(path);
  std::error_code error;
  if (std::filesystem::is_directory(path, error) || !in) {
    throw InputError("--points '" + path +
                     "': expected a readable point file, but it cannot be read");
  }
  std::vector<Eigen::Vector3d> points;
  std::string line;
  int line_number = 0;
  bool seen_data = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<Token> tokens = SplitPointLine(line);
    if (tokens.empty()) continue;
    const std::string where = path + ":" + std::to_string(line_number) + ":";
    // The first line may name the columns (x,y,z): three names, each starting with a letter. A
    // line such as "1|2|3" is a mistyped point, reported below, not a header to skip.
    double scratch = 0.0;
    bool names = tokens.size() == 3;
    for (const Token& t : tokens) {
      names &= std::isalpha(static_cast<unsigned char>(t.text[0])) != 0 &&
               !ParseNumber(t.text, &scratch);
    }
    if (!seen_data && names) {
      seen_data = true;
      continue;
    }
    seen_data = true;
    Eigen::Vector3d p;
    for (size_t k = 0; k < tokens.size() && k < 3; ++k) {
      if (!ParseNumber(tokens[k].text, &p[k])) {
        throw InputError(where + std::to_string(tokens[k].column) + ": expected a number (" +
                         "xyz"[k] + "), got '" + tokens[k].text + "'");
      }
    }
    if (tokens.size() != 3) {
      const int column = tokens.size() > 3
                             ? tokens[3].column
                             : tokens.back().column + static_cast<int>(tokens.back().text.size());
      throw InputError(where + std::to_string(column) + ": expected 3 numbers (x y z), got " +
                       std::to_string(tokens.size()));
    }
    points.push_back(p);
  }
  return points;
}

std::string VectorText(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.6f, %.6f, %.6f)", v.x(), v.y(), v.z());
  return text;
}

void PrintText(const DecisionContext& c, bool threw, const std::string& error,
               const std::optional<std::vector<std::string>>& differences, bool as_recorded,
               std::ostream& out) {
  if (c.step >= 0) {
    out << "step " << c.step << " of " << c.source << " (t = " << c.input->time_s << " s), ";
  } else {
    out << "points of " << c.source << ", ";
  }
  out << "avoider " << c.avoider->name() << (as_recorded ? " (as recorded)" : "") << "\n";
  out << "  input: " << c.input->points_R.size() << " points, goal_R "
      << VectorText(c.input->goal_R) << ", speed " << c.input->speed_mps << " m/s\n";
  if (threw) {
    out << "  the avoider threw: " << error << "\n";
  } else {
    out << "  direction_R " << VectorText(c.output->direction_R) << ", status "
        << ToString(c.output->status) << ", speed request "
        << (c.output->speed_mps ? JsonNumber(*c.output->speed_mps, 6) : std::string("none"))
        << "\n  debug:";
    for (const DebugField& field : c.output->debug) {
      out << " " << field.name << "=" << JsonNumber(field.value, 6);
    }
    out << "\n";
  }
  if (differences) {
    if (differences->empty()) {
      out << "  recorded: identical (direction, speed, status, debug record)\n";
    } else {
      out << "  recorded: differs" << (as_recorded ? " (NOT reproduced)" : "") << ":\n";
      for (const std::string& d : *differences) out << "    " << d << "\n";
    }
  }
}

// Writes the decision data next to the picture and runs the plot script.
void Plot(const DecisionContext& context, const std::string& out_path) {
  // OUT.png.json, not OUT.json: a picture's data never replaces a user's own OUT.json (such as an
  // episode's --json output), nor that of OUT.svg beside it.
  const std::string json_path = out_path + ".json";
  WriteFileAtomically(json_path, [&](std::ostream& out) { WriteDecisionJson(context, out); });
  const int status = RunPlotScript("plot_decision.py", {json_path, out_path});
  if (status != 0) {
    throw std::runtime_error("plot_decision.py failed (exit status " + std::to_string(status) +
                             ") on " + json_path);
  }
  std::cerr << "plot: " << out_path << " (data: " << json_path << ")\n";
}

}  // namespace

int RunStepCommand(std::vector<std::string> arguments) {
  ArgumentReader reader("step", std::move(arguments));
  std::optional<std::string> from, points_path, avoider_name, plot_path;
  std::optional<std::uint64_t> step_index;
  std::optional<Eigen::Vector3d> goal_R;
  std::optional<double> radius_m;
  ParameterAssignments overrides;
  bool json = false;
  while (!reader.done()) {
    const std::string flag = reader.Take();
    if (flag == "--help" || flag == "-h") {
      std::cout << kStepHelp;
      return 0;
    } else if (flag == "--from") {
      from = reader.TakeValue(flag);
    } else if (flag == "--step") {
      step_index = reader.TakeUnsigned(flag);
    } else if (flag == "--points") {
      points_path = reader.TakeValue(flag);
    } else if (flag == "--goal") {
      goal_R = ParseVector(reader, flag, reader.TakeValue(flag));
    } else if (flag == "--radius") {
      radius_m = reader.TakeDouble(flag);
      if (!kLengthRange_m.Contains(*radius_m)) {
        reader.Fail("--radius: expected a number of metres in " + kLengthRange_m.ToString());
      }
    } else if (flag == "--avoider") {
      avoider_name = reader.TakeValue(flag);
    } else if (flag == "--set") {
      reader.TakeAssignment(flag, &overrides);
    } else if (flag == "--json") {
      json = true;
    } else if (flag == "--plot") {
      plot_path = reader.TakeValue(flag);
    } else {
      reader.FailUnknownOption(flag);
    }
  }
  if (from.has_value() == points_path.has_value()) {
    reader.Fail("give either --from RECORDING --step K or --points FILE --goal X,Y,Z");
  }
  if (from && !step_index) reader.Fail("--from needs --step K");
  if (from && (goal_R || radius_m)) reader.Fail("--goal and --radius go with --points only");
  if (points_path && step_index) reader.Fail("--step goes with --from only");
  if (points_path && !goal_R) reader.Fail("--points needs --goal X,Y,Z");
  if (plot_path) {
    const std::string extension = std::filesystem::path(*plot_path).extension().string();
    if (extension != ".png" && extension != ".svg") {
      reader.Fail("--plot: expected a file name ending in .png or .svg, got '" + *plot_path + "'");
    }
    CheckWritableFilePath(*plot_path, "--plot");
  }

  DecisionContext context;
  AvoiderInput input;
  AvoiderOutput output;
  std::unique_ptr<Avoider> avoider;
  ParameterValues parameters;
  bool as_recorded = false;
  bool threw = false;
  std::string error;
  std::optional<std::vector<std::string>> differences;
  std::optional<Scene> scene;
  std::vector<Eigen::Vector3d> trajectory_W;
  std::vector<Eigen::Vector3d> file_points;
  RecordedStep recorded;

  if (from) {
    const std::string path = ResolveRecordingPath(*from);
    RecordingReader recording(path);
    ReplayAvoider replay = MakeReplayAvoider(recording.header(), avoider_name, overrides);
    avoider = std::move(replay.avoider);
    parameters = std::move(replay.parameters);
    as_recorded = replay.as_recorded;
    avoider->Reset();
    bool found = false;
    int steps = 0;
    std::string step_error;
    while (recording.Next(&recorded)) {
      ++steps;
      trajectory_W.push_back(recorded.position_W);
      const bool answered = StepOnRecordedInput(*avoider, recorded, &output, &step_error);
      if (recorded.index == static_cast<int>(*step_index)) {
        found = true;
        threw = !answered;
        error = step_error;
        differences = CompareWithRecording(recorded, answered ? &output : nullptr, step_error);
        break;
      }
    }
    if (!found) {
      throw InputError("--step " + std::to_string(*step_index) + ": recording '" + path + "' has " +
                       std::to_string(steps) + " steps (0.." + std::to_string(steps - 1) + ")");
    }
    // The rest is read too, so that a truncated or corrupt file is reported (as replay does)
    // rather than answered from its intact beginning.
    for (RecordedStep rest; recording.Next(&rest);) {
    }
    input = recorded.Input();
    context.step = recorded.index;
    context.source = path;
    if (plot_path) {
      std::string warning;
      scene = RebuildRecordedScene(recording.header(), &warning);
      if (!scene) std::cerr << "warning: " << warning << "\n";
    }
  } else {
    const std::string name = avoider_name.value_or("orm");
    avoider = CreateAvoider(name, overrides);
    parameters = ResolveParameters(name, overrides);
    file_points = ReadPointFile(*points_path);
    input.points_R = file_points;
    input.goal_R = *goal_R;
    if (radius_m) input.robot.radius_m = *radius_m;
    avoider->Reset();
    try {
      avoider->Step(input, &output);
    } catch (const std::exception& e) {
      threw = true;
      error = e.what();
    }
    context.source = *points_path;
  }

  context.avoider = avoider.get();
  context.parameters = &parameters;
  context.input = &input;
  context.output = &output;
  context.scene = scene ? &*scene : nullptr;
  context.trajectory_W = trajectory_W;

  if (json) {
    JsonObjectWriter writer(std::cout);
    writer.String("avoider", avoider->name());
    writer.String("source", context.source);
    if (context.step >= 0) {
      writer.Integer("step", context.step);
    } else {
      writer.Null("step");
    }
    writer.Number("time_s", input.time_s);
    writer.Integer("points", static_cast<long long>(input.points_R.size()));
    writer.Bool("threw", threw);
    if (threw) writer.String("error", error);
    if (!threw) {
      writer.Number("direction_x", output.direction_R.x());
      writer.Number("direction_y", output.direction_R.y());
      writer.Number("direction_z", output.direction_R.z());
      writer.Number("speed_mps", output.speed_mps);
      writer.String("status", ToString(output.status));
      for (const DebugField& field : output.debug) {
        writer.Number(std::string("debug.") + field.name, field.value);
      }
    }
    for (const auto& [key, value] : parameters) writer.Number("parameter." + key, value);
    writer.Bool("as_recorded", context.step >= 0 ? std::optional<bool>(as_recorded) : std::nullopt);
    if (differences) {
      writer.Bool("matches_recording", differences->empty());
      std::string joined;
      for (const std::string& d : *differences) joined += (joined.empty() ? "" : "; ") + d;
      writer.String("differences", joined);
    } else {
      writer.Null("matches_recording");
    }
  } else {
    PrintText(context, threw, error, differences, as_recorded, std::cout);
  }
  std::cout.flush();
  if (plot_path) {
    if (threw) throw InputError("--plot: the avoider threw, there is no decision to draw");
    Plot(context, *plot_path);
  }
  return 0;
}

}  // namespace oabench
