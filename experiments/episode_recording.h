#pragma once

// `oabench episode --record DIR`: what every control step of an episode showed the avoider and
// what it answered, in one compact file, so that any step can be replayed exactly
// (`oabench step --from`, `oabench replay`). The format is described in
// experiments/RECORDING.md.

#include <Eigen/Core>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "algorithms/avoider.h"
#include "algorithms/parameters.h"
#include "environments/scene.h"
#include "environments/scene_source.h"
#include "experiments/episode_runner.h"
#include "metrics/episode_trace.h"

namespace oabench {

inline constexpr std::uint32_t kRecordingFormatVersion = 1;
inline constexpr std::string_view kRecordingExtension = ".oarec";

// Every parameter of an avoider with the value it was built with, in its table's order.
using ParameterValues = std::vector<std::pair<std::string, double>>;

// The values avoider `name` receives from `assignments` (its defaults, overridden), parsed by the
// same table that --set uses. Throws InputError as CreateAvoider does.
ParameterValues ResolveParameters(std::string_view avoider,
                                  const ParameterAssignments& assignments);
// The values as assignments that rebuild the same doubles (17 significant digits).
ParameterAssignments ToAssignments(const ParameterValues& values);

// The episode's settings, written once at the start of the file.
struct RecordingHeader {
  std::uint32_t format_version = kRecordingFormatVersion;
  std::string oabench_version;
  std::string scene_source;           // as given on the command line
  std::string scene_source_absolute;  // the same with a file's path made absolute
  std::string scene_name;
  std::string avoider;
  ParameterValues parameters;
  std::uint64_t seed = 0;
  std::string motion_law;  // "heading" or "holonomic"
  bool slow_down = true;
  double control_period_s = 0.25;
  double time_limit_s = 0.0;
  double max_speed_mps = 0.0;
  double max_turn_rate_radps = 0.0;
  double security_distance_m = 0.0;  // the motion law's Ds
  double robot_radius_m = 0.0;
  double goal_tolerance_m = 0.0;
  double sensor_range_m = 0.0;
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal_W = Eigen::Vector3d::Zero();
};

// The header of an episode about to run (the avoider's parameters resolved from `assignments`).
RecordingHeader MakeRecordingHeader(const std::string& scene_source, const Scene& scene,
                                    std::string_view avoider,
                                    const ParameterAssignments& assignments,
                                    const EpisodeOptions& options);

// One control step: the avoider's whole input and its answer.
struct RecordedStep {
  int index = 0;
  std::vector<Eigen::Vector3d> points_R;  // bit-exact, NaN and Inf included
  Eigen::Vector3d goal_R = Eigen::Vector3d::Zero();
  double time_s = 0.0;
  RobotLimits robot;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WR = Eigen::Matrix3d::Identity();
  double speed_mps = 0.0;
  // The answer; when the avoider threw, `threw` is set and `error` holds its message.
  bool threw = false;
  std::string error;
  Eigen::Vector3d direction_R = Eigen::Vector3d::UnitX();
  std::optional<double> output_speed_mps;
  AvoiderStatus status = AvoiderStatus::kOk;
  std::vector<std::pair<std::string, double>> debug;

  // The avoider's input; it points into points_R, so the step must outlive it.
  AvoiderInput Input() const;
};

// How the episode ended, written last.
struct RecordingFooter {
  std::string outcome;
  std::string error;
  double end_time_s = 0.0;
  Eigen::Vector3d end_position_W = Eigen::Vector3d::Zero();
  int steps = 0;
};

// The name of an episode's recording inside DIR: <scene id>.<avoider>.seed<N>.oarec, with the
// characters a file name should not hold replaced.
std::string RecordingFileName(const SceneSource& source, std::string_view avoider,
                              std::uint64_t seed);

// Collects the steps of one episode (compressed as they come, in memory) and writes the file at
// the end, atomically: the file is whole or absent (a crash mid-episode leaves nothing).
class EpisodeRecorder final : public StepObserver {
 public:
  // Throws InputError unless `path`'s folder exists and is writable.
  EpisodeRecorder(std::string path, const RecordingHeader& header);
  ~EpisodeRecorder() override;

  void OnStep(const AvoiderInput& input, const AvoiderOutput* output,
              std::string_view error) override;
  // Appends the footer and writes the file.
  void Finish(const EpisodeTrace& trace);

  const std::string& path() const { return path_; }

 private:
  class Encoder;
  std::string path_;
  std::unique_ptr<Encoder> encoder_;
  int steps_ = 0;
};

// Reads a recording step by step (the file is inflated as it is read, never whole in memory).
// Errors (not a recording, a newer format, a truncated or corrupt file) are InputErrors naming
// the file.
class RecordingReader {
 public:
  explicit RecordingReader(const std::string& path);
  ~RecordingReader();

  const RecordingHeader& header() const { return header_; }
  // The next step, or false at the end (then footer() is set).
  bool Next(RecordedStep* step);
  const std::optional<RecordingFooter>& footer() const { return footer_; }
  const std::string& path() const { return path_; }

 private:
  class Decoder;
  std::string path_;
  std::unique_ptr<Decoder> decoder_;
  RecordingHeader header_;
  std::vector<std::string> debug_names_;
  std::optional<RecordingFooter> footer_;
  int next_index_ = 0;
};

// A recording file, or a folder that holds exactly one (*.oarec). Throws InputError naming what
// was found otherwise.
std::string ResolveRecordingPath(const std::string& file_or_folder);

}  // namespace oabench
