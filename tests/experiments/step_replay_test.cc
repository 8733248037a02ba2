// Recording episodes and replaying their decisions (`oabench episode --record`, `oabench step`,
// `oabench replay`): the replay is exact, the pictures are made, the errors are clear.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/input_error.h"
#include "algorithms/orm/decision_map.h"
#include "algorithms/orm/orm_avoider.h"
#include "algorithms/registry.h"
#include "environments/scene_source.h"
#include "environments/simulated_world.h"
#include "experiments/episode_recording.h"
#include "experiments/episode_runner.h"
#include "experiments/python_plot.h"
#include "experiments/recording_replay.h"
#include "png_size.h"
#include "run_oabench.h"

namespace oabench {
namespace {

using testing::CommandRun;
using testing::PngSize;
using testing::RunOabench;

std::string Source(const std::string& relative) {
  return std::string(OABENCH_SOURCE_DIR) + "/" + relative;
}

std::filesystem::path TempDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("oabench_step_replay_test_" + std::to_string(::getpid()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Records one short episode in-process and returns the recording's path.
std::string RecordEpisode(const std::string& scene_file, const std::string& avoider_name,
                          const std::filesystem::path& dir, double time_limit_s) {
  const std::string scene_source = Source(scene_file);
  SimulatedWorld world(BuildScene(ParseSceneSource(scene_source)));
  std::unique_ptr<Avoider> avoider = CreateAvoider(avoider_name);
  EpisodeOptions options;
  options.seed = 3;
  options.time_limit_s = time_limit_s;
  const std::string path =
      (dir / RecordingFileName(ParseSceneSource(scene_source), avoider_name, options.seed))
          .string();
  EpisodeRecorder recorder(
      path, MakeRecordingHeader(scene_source, world.scene(), avoider_name, {}, options));
  options.observer = &recorder;
  const EpisodeTrace trace = RunEpisode(world, *avoider, options);
  recorder.Finish(trace);
  EXPECT_GT(trace.rows.size(), 10u) << scene_file;
  return path;
}

struct ReplayCounts {
  int steps = 0;
  int identical_with_history = 0;
  int identical_alone = 0;  // the step run on a fresh avoider, without steps 0..K-1
};

// Replays every step twice: in order on one avoider (as `oabench step` does), and alone on a
// fresh avoider (what a replay without the history would give).
ReplayCounts ReplayAll(const std::string& path) {
  RecordingReader recording(path);
  ReplayAvoider replay = MakeReplayAvoider(recording.header(), std::nullopt, {});
  EXPECT_TRUE(replay.as_recorded);
  ReplayAvoider alone = MakeReplayAvoider(recording.header(), std::nullopt, {});
  replay.avoider->Reset();
  ReplayCounts counts;
  RecordedStep step;
  AvoiderOutput output;
  AvoiderOutput alone_output;
  std::string error;
  while (recording.Next(&step)) {
    ++counts.steps;
    const bool answered = StepOnRecordedInput(*replay.avoider, step, &output, &error);
    const std::vector<std::string> differences =
        CompareWithRecording(step, answered ? &output : nullptr, error);
    EXPECT_TRUE(differences.empty()) << path << " step " << step.index << ": " << differences[0];
    counts.identical_with_history += differences.empty();
    alone.avoider->Reset();
    const bool alone_answered = StepOnRecordedInput(*alone.avoider, step, &alone_output, &error);
    counts.identical_alone +=
        CompareWithRecording(step, alone_answered ? &alone_output : nullptr, error).empty();
  }
  EXPECT_TRUE(recording.footer().has_value());
  EXPECT_EQ(recording.footer()->steps, counts.steps);
  return counts;
}

// The avoiders with memory (the ORM's kept sub goal; VFH's hysteresis and previous direction)
// give the recorded answer, bit for bit, on every step of several scenes when fed the steps
// before; and the history matters: fed a step alone, some answers differ, so the equality is
// not trivial.
TEST(StepReplay, ReplayedDecisionsAreBitIdenticalForAvoidersWithMemory) {
  const std::filesystem::path dir = TempDir();
  for (const std::string avoider : {"orm", "vfh3d"}) {
    int differ_alone = 0;
    for (const std::string scene : {"scenes/examples/u_trap.yaml", "scenes/examples/doorway.yaml",
                                    "scenes/thesis/fig3_18_rectangular_doorway.yaml"}) {
      const ReplayCounts counts = ReplayAll(RecordEpisode(scene, avoider, dir, 20.0));
      EXPECT_EQ(counts.identical_with_history, counts.steps) << avoider << " " << scene;
      differ_alone += counts.steps - counts.identical_alone;
    }
    EXPECT_GT(differ_alone, 0) << avoider << ": the history never mattered, the test is weak";
  }
}

// The command-line path: `oabench step --from DIR --step K --json` on several steps says the
// answer matches the recording, and its direction is the recorded one (printed to 10 digits).
TEST(StepReplay, StepCommandReproducesRecordedSteps) {
  const std::filesystem::path dir = TempDir();
  const CommandRun record =
      RunOabench("episode " + Source("scenes/examples/u_trap.yaml") +
                 " --avoider orm --time-limit 15 --record " + (dir / "rec").string());
  ASSERT_EQ(record.exit_code, 0) << record.out;
  ASSERT_NE(record.out.find("recording: "), std::string::npos) << record.out;
  for (const int k : {0, 1, 17, 59}) {
    const CommandRun run = RunOabench("step --from " + (dir / "rec").string() + " --step " +
                                      std::to_string(k) + " --json");
    ASSERT_EQ(run.exit_code, 0) << run.out;
    EXPECT_NE(run.out.find("\"matches_recording\": true"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("\"as_recorded\": true"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("\"step\": " + std::to_string(k)), std::string::npos) << run.out;
  }
  // Another avoider on the same inputs runs, and is not claimed to reproduce anything.
  const CommandRun other =
      RunOabench("step --from " + (dir / "rec").string() + " --step 20 --avoider vfh3d --json");
  ASSERT_EQ(other.exit_code, 0) << other.out;
  EXPECT_NE(other.out.find("\"as_recorded\": false"), std::string::npos) << other.out;
  // A changed parameter is not "as recorded" either.
  const CommandRun changed = RunOabench("step --from " + (dir / "rec").string() +
                                        " --step 20 --set keep_subgoal=0 --json");
  ASSERT_EQ(changed.exit_code, 0) << changed.out;
  EXPECT_NE(changed.out.find("\"as_recorded\": false"), std::string::npos) << changed.out;
  // Out of range: the message names the step count.
  const CommandRun beyond = RunOabench("step --from " + (dir / "rec").string() + " --step 60");
  EXPECT_EQ(beyond.exit_code, 2) << beyond.out;
  EXPECT_NE(beyond.out.find("has 60 steps (0..59)"), std::string::npos) << beyond.out;
}

// Points round-trip bit for bit, dirty values included (NaN payload, infinities, -0, a
// subnormal), and so do the pose, the answer and the debug record.
TEST(StepReplay, RecordingKeepsEveryBit) {
  const std::filesystem::path dir = TempDir();
  const std::string path = (dir / "synthetic.oarec").string();
  RecordingHeader header;
  header.scene_source = "synthetic";
  header.avoider = "orm";
  header.parameters = {{"security_distance", 0.6}};
  std::vector<Eigen::Vector3d> points = {
      {1.0 / 3.0, -2.5, 1e-300},
      {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), -0.0},
      {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min(), 7.0},
  };
  AvoiderInput input;
  input.points_R = points;
  input.goal_R = {4.0, 0.1, -0.2};
  input.time_s = 0.25;
  input.position_W = {1, 2, 3};
  input.R_WR = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  input.speed_mps = 0.123456789;
  AvoiderOutput output;
  output.direction_R = Eigen::Vector3d(0.6, 0.8, 0.0);
  output.speed_mps = 0.2;
  output.status = AvoiderStatus::kNoReachableTarget;
  output.debug = {{"case", 3.0}, {"target_x", 0.1 + 0.2}};
  {
    EpisodeRecorder recorder(path, header);
    recorder.OnStep(input, &output, {});
    recorder.OnStep(input, &output, {});
    recorder.OnStep(input, nullptr, "avoider failed");
    EpisodeTrace trace;
    trace.outcome = EpisodeOutcome::kError;
    recorder.Finish(trace);
  }
  RecordingReader reader(path);
  EXPECT_EQ(reader.header().scene_source, "synthetic");
  ASSERT_EQ(reader.header().parameters.size(), 1u);
  RecordedStep step;
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(reader.Next(&step));
    ASSERT_EQ(step.points_R.size(), points.size());
    EXPECT_EQ(std::memcmp(step.points_R.data(), points.data(), points.size() * 24), 0);
    EXPECT_EQ(std::memcmp(step.R_WR.data(), input.R_WR.data(), 72), 0);
    EXPECT_EQ(step.speed_mps, input.speed_mps);
    EXPECT_TRUE(CompareWithRecording(step, &output, {}).empty());
    ASSERT_EQ(step.debug.size(), 2u);
    EXPECT_EQ(step.debug[1].first, "target_x");
  }
  ASSERT_TRUE(reader.Next(&step));
  EXPECT_TRUE(step.threw);
  EXPECT_EQ(step.error, "avoider failed");
  EXPECT_FALSE(reader.Next(&step));
  ASSERT_TRUE(reader.footer().has_value());
  EXPECT_EQ(reader.footer()->outcome, "error");
  // A changed answer is reported.
  AvoiderOutput other = output;
  other.direction_R.x() = std::nextafter(0.6, 1.0);
  RecordingReader again(path);
  ASSERT_TRUE(again.Next(&step));
  EXPECT_FALSE(CompareWithRecording(step, &other, {}).empty());
}

TEST(StepReplay, BrokenRecordingsAreClearErrors) {
  const std::filesystem::path dir = TempDir();
  const std::string path = RecordEpisode("scenes/examples/wall.yaml", "orm", dir, 5.0);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::copy_file(path, dir / "cut.oarec");
  std::filesystem::resize_file(dir / "cut.oarec", size / 2);
  EXPECT_THROW(
      {
        RecordingReader cut((dir / "cut.oarec").string());
        RecordedStep step;
        while (cut.Next(&step)) {
        }
      },
      InputError);
  // `step --from` on the cut file is an error also for a step before the cut, and for a file
  // that lacks only its last bytes (its end record).
  std::filesystem::copy_file(path, dir / "tail.oarec");
  std::filesystem::resize_file(dir / "tail.oarec", size - 8);
  for (const char* cut_name : {"cut.oarec", "tail.oarec"}) {
    const CommandRun step = RunOabench("step --from " + (dir / cut_name).string() + " --step 0");
    EXPECT_EQ(step.exit_code, 2) << cut_name << "\n" << step.out;
    EXPECT_NE(step.out.find("is truncated"), std::string::npos) << cut_name << "\n" << step.out;
  }
  std::ofstream(dir / "text.oarec") << "not a recording\n";
  try {
    RecordingReader text((dir / "text.oarec").string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not an oabench recording"), std::string::npos);
  }
  // Two recordings in one folder: --from must name one.
  std::filesystem::copy_file(path, dir / "second.oarec");
  EXPECT_THROW(ResolveRecordingPath(dir.string()), InputError);
}

TEST(StepReplay, BadInputExitsWithTwo) {
  const std::filesystem::path dir = TempDir();
  std::ofstream(dir / "file.txt") << "x\n";
  std::ofstream(dir / "bad_number.csv") << "# x y z\n1 2 3\n1, 2.5, abc\n";
  std::ofstream(dir / "two_numbers.txt") << "1 2 3\n\n4 5\n";
  const std::string scene = Source("scenes/examples/wall.yaml");
  struct Case {
    std::string arguments;
    std::string message;
  };
  for (const Case& c : std::vector<Case>{
           {"episode " + scene + " --avoider orm --record " + (dir / "file.txt").string(),
            "is a file, expected a folder"},
           {"episode " + scene + " --avoider orm --record /nonexistent/a/b", "cannot create"},
           {"step", "give either --from"},
           {"step --from " + dir.string(), "--from needs --step"},
           {"step --from " + dir.string() + " --step 0", "holds no recording"},
           {"step --from " + (dir / "file.txt").string() + " --step 0",
            "is not an oabench recording"},
           {"step --points " + (dir / "bad_number.csv").string() + " --goal 1,0,0",
            "bad_number.csv:3:9: expected a number (z), got 'abc'"},
           {"step --points " + (dir / "two_numbers.txt").string() + " --goal 1,0,0",
            "two_numbers.txt:3:4: expected 3 numbers (x y z), got 2"},
           {"step --points " + (dir / "two_numbers.txt").string(), "--points needs --goal"},
           {"step --points " + (dir / "bad_number.csv").string() + " --goal 1,0", "--goal"},
           {"step --points " + (dir / "bad_number.csv").string() + " --goal 1,0,0 --plot a.jpg",
            "ending in .png or .svg"},
           {"step --points " + (dir / "bad_number.csv").string() + " --goal 1,0,0 --avoider nope",
            "unknown avoider 'nope'"},
           {"replay " + dir.string(), "expected --out FILE.mp4|FILE.gif|FOLDER, got none"},
           {"replay " + dir.string() + " --out " + (dir / "file.txt").string(), "it is a file"},
           {"replay " + dir.string() + " --out " + (dir / "f").string() + " --every 0", "--every"},
       }) {
    const CommandRun run = RunOabench(c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << c.arguments << "\n" << run.out;
  }
  for (const std::string help : {"step --help", "replay --help"}) {
    const CommandRun run = RunOabench(help);
    EXPECT_EQ(run.exit_code, 0) << help;
    EXPECT_NE(run.out.find("usage: oabench"), std::string::npos) << help;
  }
}

// The angular map's layout and sets, on cases small enough to know the answer: one obstacle
// point at 1.5 m (beyond R + Ds = 0.9 m, so gamma = atan(0.9 / 1.5) = 0.54 rad) at azimuth a,
// and the goal straight ahead. Its S2 cone is the cells within gamma of the point's direction;
// at a = 0.8 it lies wholly on the left half of the map (azimuth pi..-pi across: positive
// azimuths, to the left, come first) and leaves the goal free (case 1: u_sol = u_t); at a = 0.3
// it covers the goal, so u_sol = u_dom of the point's subspace, on the cone's rim (case 2). The
// boundary is the cone's rim outside S1.
TEST(StepReplay, DecisionMapShowsTheConeOfOnePoint) {
  for (const double azimuth : {0.8, 0.3}) {
    OrmAvoider orm;
    orm.Reset();
    const std::vector<Eigen::Vector3d> points = {
        {1.5 * std::cos(azimuth), 1.5 * std::sin(azimuth), 0.0}};
    AvoiderInput input;
    input.points_R = points;
    input.goal_R = {5.0, 0.0, 0.0};
    AvoiderOutput output;
    orm.Step(input, &output);
    orm::DecisionMap map;
    orm::BuildDecisionMap(orm, input.goal_R, input.robot.radius_m, 0.6, {}, &map);
    ASSERT_EQ(map.rows, 90);
    ASSERT_EQ(map.columns, 180);
    EXPECT_TRUE(map.matches_avoider);
    EXPECT_EQ(map.selection.kind, orm::TargetKind::kGoal);
    const double gamma = std::atan(0.9 / 1.5);
    const Eigen::Vector3d u_o = points[0].normalized();
    int in_cone = 0;
    int boundary = 0;
    for (int r = 0; r < map.rows; ++r) {
      for (int c = 0; c < map.columns; ++c) {
        const double psi = std::numbers::pi / 2 - (r + 0.5) * map.cell_size_rad;
        const double theta = std::numbers::pi - (c + 0.5) * map.cell_size_rad;
        const Eigen::Vector3d v(std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta),
                                std::sin(psi));
        const double angle = std::acos(std::clamp(v.dot(u_o), -1.0, 1.0));
        const int cell = r * map.columns + c;
        // Away from the rim (a cell's size), membership is unambiguous.
        if (std::abs(angle - gamma) > map.cell_size_rad) {
          EXPECT_EQ(map.s2[cell] != 0, angle < gamma) << azimuth << ": " << r << " " << c;
        }
        if (map.s2[cell]) {
          ++in_cone;
          if (azimuth > gamma) {
            EXPECT_LT(c, map.columns / 2) << "a cone on the left is on the map's left";
          }
        }
        if (map.boundary[cell]) {
          ++boundary;
          EXPECT_NEAR(angle, gamma, 1.5 * map.cell_size_rad) << azimuth << ": " << r << " " << c;
          EXPECT_EQ(map.s1[cell] & map.boundary[cell], 0) << "a boundary cell lies in no S1";
        }
      }
    }
    EXPECT_GT(in_cone, 50) << azimuth;
    EXPECT_GT(boundary, 20) << azimuth;
    // The sector that holds the point reports its range.
    const auto [i, j] = orm.sectors().SectorOf(u_o);
    EXPECT_DOUBLE_EQ(orm.sectors().range(i, j), 1.5);
    if (azimuth > gamma) {
      EXPECT_EQ(map.solution.case_number, 1);
      EXPECT_NEAR((map.solution.direction_R - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
    } else {
      EXPECT_EQ(map.solution.case_number, 2);
      EXPECT_NEAR(std::acos(map.solution.direction_R.dot(u_o)), gamma, 1e-6);
    }
  }
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The pictures exist and are valid images of the documented size: 1600 x 900 PNG, 1152 x 648 pt
// SVG, for the ORM (angular map), VFH (histograms), the potential field (forces) and a point file.
// What they show is checked by looking at them (README).
TEST(StepReplay, PlotsAreImagesOfTheExpectedSize) {
  const std::filesystem::path dir = TempDir();
  const std::string rec = (dir / "rec").string();
  ASSERT_EQ(RunOabench("episode " + Source("scenes/examples/u_trap.yaml") +
                       " --avoider orm --time-limit 8 --record " + rec)
                .exit_code,
            0);
  std::ofstream(dir / "points.csv") << "x,y,z\n1,0.5,0\n1.2,-0.4,0.1\n2,0,0.3\n";
  struct Case {
    std::string arguments;
    std::string out;
    std::string data_key;  // the avoider's own picture in the JSON beside the image
  };
  for (const Case& c : std::vector<Case>{
           {"--from " + rec + " --step 10", "orm.png", "\"orm\": {"},
           {"--from " + rec + " --step 10 --avoider vfh3d", "vfh.png", "\"vfh3d\": {"},
           {"--from " + rec + " --step 10 --avoider potential_field", "pf.png",
            "\"potential_field\": {"},
           {"--from " + rec + " --step 3 --avoider straight", "straight.png", "\"generic\""},
           {"--points " + (dir / "points.csv").string() + " --goal 4,0,0", "points.svg",
            "\"orm\": {"},
       }) {
    const std::filesystem::path out = dir / c.out;
    const CommandRun run = RunOabench("step " + c.arguments + " --plot " + out.string());
    ASSERT_EQ(run.exit_code, 0) << c.arguments << "\n" << run.out;
    ASSERT_TRUE(std::filesystem::exists(out)) << c.arguments;
    if (out.extension() == ".png") {
      EXPECT_EQ(PngSize(out), std::make_pair(1600, 900)) << c.arguments;
    } else {
      const std::string svg = ReadFile(out);
      EXPECT_NE(svg.find("<svg"), std::string::npos);
      EXPECT_NE(svg.find("width=\"1152pt\" height=\"648pt\""), std::string::npos);
      EXPECT_NE(svg.find("</svg>"), std::string::npos);
    }
    const std::string data = ReadFile(out.string() + ".json");
    EXPECT_NE(data.find(c.data_key), std::string::npos) << c.arguments;
    if (c.data_key == "\"orm\": {") {
      EXPECT_NE(data.find("\"matches_avoider\": true"), std::string::npos)
          << c.arguments << ": the map shows another decision than the avoider's";
    }
    if (c.arguments.starts_with("--from")) {
      EXPECT_NE(data.find("\"obstacles\": [{"), std::string::npos)
          << c.arguments << ": the scene's obstacles are in the data";
    }
  }
}

// A picture's data goes beside it as OUT.png.json / OUT.svg.json: neither replaces the other, nor
// a file of the user's own named OUT.json (say an episode's --json output).
TEST(StepReplay, PlotDataNeverReplacesAnotherFile) {
  const std::filesystem::path dir = TempDir();
  std::ofstream(dir / "points.csv") << "x,y,z\n1,0.5,0\n2,0,0.3\n";
  std::ofstream(dir / "wall.json") << "mine";
  const std::string step = "step --points " + (dir / "points.csv").string() + " --goal 4,0,0";
  ASSERT_EQ(RunOabench(step + " --plot " + (dir / "wall.png").string()).exit_code, 0);
  ASSERT_EQ(RunOabench(step + " --avoider vfh3d --plot " + (dir / "wall.svg").string()).exit_code,
            0);
  EXPECT_EQ(ReadFile(dir / "wall.json"), "mine");
  EXPECT_NE(ReadFile(dir / "wall.png.json").find("\"avoider\": \"orm\""), std::string::npos);
  EXPECT_NE(ReadFile(dir / "wall.svg.json").find("\"avoider\": \"vfh3d\""), std::string::npos);
}

// `oabench replay` writes one 1280 x 720 PNG frame per drawn step to a folder, and a video
// (GIF and MP4 headers) when ffmpeg is there.
TEST(StepReplay, ReplayWritesFramesAndVideo) {
  const std::filesystem::path dir = TempDir();
  const std::string rec = (dir / "rec").string();
  ASSERT_EQ(RunOabench("episode " + Source("scenes/examples/doorway.yaml") +
                       " --avoider orm --time-limit 6 --record " + rec)
                .exit_code,
            0);
  // 24 steps, every 10th: steps 0, 10, 20 and the last (23).
  const CommandRun frames =
      RunOabench("replay " + rec + " --out " + (dir / "frames").string() + " --every 10");
  ASSERT_EQ(frames.exit_code, 0) << frames.out;
  EXPECT_NE(frames.out.find("every answer is identical to the recording"), std::string::npos)
      << frames.out;
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "frames")) {
    EXPECT_EQ(PngSize(entry.path()), std::make_pair(1280, 720)) << entry.path();
    ++count;
  }
  EXPECT_EQ(count, 4);
  // Bad input leaves no folder behind.
  EXPECT_EQ(RunOabench("replay " + rec + " --out " + (dir / "none").string() + " --avoider warp")
                .exit_code,
            2);
  EXPECT_FALSE(std::filesystem::exists(dir / "none"));
  const CommandRun orphan =
      RunOabench("replay " + rec + " --out " + (dir / "no" / "frames").string());
  EXPECT_EQ(orphan.exit_code, 2);
  EXPECT_NE(orphan.out.find("expected a folder for the PNG frames in an existing folder"),
            std::string::npos)
      << orphan.out;
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "no ffmpeg: videos not checked";
  }
  for (const std::string name : {"episode.gif", "episode.mp4"}) {
    const CommandRun video =
        RunOabench("replay " + rec + " --out " + (dir / name).string() + " --every 12");
    ASSERT_EQ(video.exit_code, 0) << video.out;
    const std::string bytes = ReadFile(dir / name);
    ASSERT_GT(bytes.size(), 1000u) << name;
    if (name.ends_with(".gif")) {
      EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
    } else {
      EXPECT_EQ(bytes.substr(4, 4), "ftyp");
    }
  }
}

// A replay stopped part way (oabench killed, so its stream to replay.py breaks off) writes
// nothing: no frames folder, no video, and no staging folder left beside them.
TEST(StepReplay, AnInterruptedReplayLeavesNothingBehind) {
  const std::filesystem::path dir = TempDir();
  const std::string start = R"({"header": {}, "scene": null, "trajectory_W": [], "frames": 2})";
  for (const auto& [stream, out] : std::vector<std::pair<std::string, std::string>>{
           {start + "\n", "frames"},               // ended before any frame
           {start + "\n{\"output\": ", "frames"},  // broke off inside a frame
           {start + "\n", "clip.gif"},             // a video the same way
       }) {
    std::ofstream(dir / "stream.jsonl") << stream;
    const auto [exit_code, said] = testing::RunCommand(
        PlotScriptCommand("replay.py", {(dir / "stream.jsonl").string(), (dir / out).string()}));
    EXPECT_EQ(exit_code, 1) << said;
    EXPECT_NE(said.find("nothing written"), std::string::npos) << said;
    EXPECT_FALSE(std::filesystem::exists(dir / out)) << out;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      EXPECT_EQ(entry.path().filename().string().find(".oabench-replay-"), std::string::npos)
          << "left behind: " << entry.path();
    }
  }
}

}  // namespace
}  // namespace oabench
