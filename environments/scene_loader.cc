#include "environments/scene_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "algorithms/input_error.h"
#include "environments/collision_world.h"
#include "environments/file_problem.h"
#include "environments/mesh_loader.h"
#include "environments/range_sensor.h"
#include "environments/yaml_fields.h"

namespace oabench {
namespace {

// A goal point is "inside" an obstacle when a sphere this small around it touches one.
constexpr double kGoalProbeRadius_m = 1e-6;

// Parses one file. Every value carries its key path (obstacles[2].box.size) and its mark, so a
// message can say where the value is and which key it belongs to.
class Parser : public YamlReader {
 public:
  using YamlReader::YamlReader;

  Eigen::Vector3d Vector(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) {
      Fail(node, key, "expected a sequence of 3 numbers [x, y, z], got " + Describe(node));
    }
    if (node.size() != 3) {
      Fail(node, key,
           "expected a sequence of 3 numbers [x, y, z], got " + std::to_string(node.size()) +
               (node.size() == 1 ? " element" : " elements"));
    }
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      v[i] = Number(node[i], key + "[" + std::to_string(i) + "]");
      if (!(std::abs(v[i]) <= kMaxSceneLengthM)) {
        Fail(node[i], key + "[" + std::to_string(i) + "]",
             "expected a number in [-1e6, 1e6] (scenes are bounded), got " + Describe(node[i]));
      }
    }
    return v;
  }
  Eigen::Vector3d PositiveVector(const YAML::Node& node, const std::string& key) const {
    const Eigen::Vector3d v = Vector(node, key);
    for (int i = 0; i < 3; ++i) {
      if (!(v[i] > 0.0)) {
        Fail(node[i], key + "[" + std::to_string(i) + "]",
             "expected a number > 0, got " + Describe(node[i]));
      }
    }
    return v;
  }
  // R = Rz(yaw) Ry(pitch) Rx(roll), the angles in degrees.
  Eigen::Matrix3d Rotation(const Fields& fields) const {
    const YAML::Node* node = fields.Find("rpy_deg");
    if (node == nullptr) return Eigen::Matrix3d::Identity();
    const Eigen::Vector3d rpy = Vector(*node, fields.Child("rpy_deg")) * std::numbers::pi / 180.0;
    return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }

  Scene Parse(const YAML::Node& root) const;

 private:
  void ParseRobot(const YAML::Node& node, Scene* scene) const;
  void ParseControl(const YAML::Node& node, Scene* scene) const;
  void ParseSensor(const YAML::Node& node, Scene* scene) const;
  void ParseSensorFaults(const YAML::Node& node, SensorFaultSpec* faults) const;
  void CheckSensorGrid(const Fields& fields, const SensorSpec& spec) const;
  void ParseStart(const Fields& root, Scene* scene, std::optional<Eigen::Vector3d>* heading) const;
  void ParseGoal(const Fields& root, Scene* scene, bool* has_tolerance) const;
  void ParseBounds(const Fields& root, Scene* scene) const;
  Obstacle ParseObstacle(const YAML::Node& node, const std::string& key) const;
};

void Parser::ParseRobot(const YAML::Node& node, Scene* scene) const {
  const Fields fields(*this, node, "robot", {"radius", "max_speed", "max_turn_rate"});
  if (const YAML::Node* n = fields.Find("radius")) {
    scene->robot_radius_m = InRange(*n, "robot.radius", kLengthRange_m);
  }
  if (const YAML::Node* n = fields.Find("max_speed")) {
    scene->motion.max_speed_mps = InRange(*n, "robot.max_speed", kSpeedRange_mps);
  }
  if (const YAML::Node* n = fields.Find("max_turn_rate")) {
    scene->motion.max_turn_rate_radps = InRange(*n, "robot.max_turn_rate", kTurnRateRange_radps);
  }
}

void Parser::ParseControl(const YAML::Node& node, Scene* scene) const {
  const Fields fields(*this, node, "control",
                      {"period", "security_distance", "motion_law", "d_obs", "slow_down"});
  if (const YAML::Node* n = fields.Find("period")) {
    scene->control_period_s = InRange(*n, "control.period", kControlPeriodRange_s);
  }
  if (const YAML::Node* n = fields.Find("security_distance")) {
    scene->motion.security_distance_m = InRange(*n, "control.security_distance", kLengthRange_m);
  }
  if (const YAML::Node* n = fields.Find("motion_law")) {
    try {
      scene->motion.kind = ParseMotionLawKind(n->IsScalar() ? n->Scalar() : "");
    } catch (const InputError&) {
      Fail(*n, "control.motion_law",
           "expected " + std::string(MotionLawNames()) + ", got " + Describe(*n));
    }
  }
  if (const YAML::Node* n = fields.Find("d_obs")) {
    try {
      scene->motion.d_obs_from = ParseObstacleDistanceFrom(n->IsScalar() ? n->Scalar() : "");
    } catch (const InputError&) {
      Fail(*n, "control.d_obs", "expected 'surface' or 'centre', got " + Describe(*n));
    }
  }
  if (const YAML::Node* n = fields.Find("slow_down")) {
    scene->motion.slow_down_inside_security_distance = Boolean(*n, "control.slow_down");
  }
}

void Parser::ParseSensor(const YAML::Node& node, Scene* scene) const {
  const Fields fields(*this, node, "sensor",
                      {"resolution_deg", "range", "azimuth_fov_deg", "elevation_fov_deg",
                       "noise_stddev", "dropout", "faults"});
  SensorSpec& s = scene->sensor;
  if (const YAML::Node* n = fields.Find("resolution_deg")) {
    s.resolution_deg = InRange(*n, "sensor.resolution_deg", SensorSpecRanges::kResolutionDeg);
  }
  if (const YAML::Node* n = fields.Find("range")) {
    s.range_m = InRange(*n, "sensor.range", SensorSpecRanges::kRange);
  }
  if (const YAML::Node* n = fields.Find("azimuth_fov_deg")) {
    s.azimuth_fov_deg = InRange(*n, "sensor.azimuth_fov_deg", SensorSpecRanges::kAzimuthFovDeg);
  }
  if (const YAML::Node* n = fields.Find("elevation_fov_deg")) {
    s.elevation_fov_deg =
        InRange(*n, "sensor.elevation_fov_deg", SensorSpecRanges::kElevationFovDeg);
  }
  if (const YAML::Node* n = fields.Find("noise_stddev")) {
    s.noise_stddev_m = InRange(*n, "sensor.noise_stddev", SensorSpecRanges::kNoiseStddev);
  }
  if (const YAML::Node* n = fields.Find("dropout")) {
    s.dropout_probability = InRange(*n, "sensor.dropout", SensorSpecRanges::kDropout);
  }
  if (const YAML::Node* n = fields.Find("faults")) ParseSensorFaults(*n, &s.faults);
  CheckSensorGrid(fields, s);
}

void Parser::CheckSensorGrid(const Fields& fields, const SensorSpec& spec) const {
  // The ray grid is RangeSensor's (ValidateSensorGrid), so fields of view that fall between the
  // grid's rays fail here, at their place in the file, not when an episode starts.
  const auto holds_a_ray = [](const SensorSpec& probe, std::string* message) {
    try {
      ValidateSensorGrid(probe);
      return true;
    } catch (const InputError& e) {
      *message = e.what();
      return false;
    }
  };
  std::string message;
  if (holds_a_ray(spec, &message)) return;
  // Blame the field of view that holds no ray: the azimuth one when even the full elevation
  // range would not help.
  SensorSpec full_elevation = spec;
  full_elevation.elevation_fov_deg = 180.0;
  std::string unused;
  const char* key = holds_a_ray(full_elevation, &unused) ? "elevation_fov_deg" : "azimuth_fov_deg";
  const YAML::Node* node = fields.Find(key);
  // RangeSensor's message starts "sensor: "; the key path replaces it.
  const std::string prefix = "sensor: ";
  if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
  Fail(node != nullptr ? *node : fields.map(), fields.Child(key), message);
}

void Parser::ParseSensorFaults(const YAML::Node& node, SensorFaultSpec* faults) const {
  constexpr NumberRange kProbability{0.0, false, 1.0, false};
  const Fields fields(*this, node, "sensor.faults",
                      {"nan", "inf", "spike", "spike_range", "empty_scan"});
  if (const YAML::Node* n = fields.Find("nan")) {
    faults->nan_probability = InRange(*n, "sensor.faults.nan", kProbability);
  }
  if (const YAML::Node* n = fields.Find("inf")) {
    faults->inf_probability = InRange(*n, "sensor.faults.inf", kProbability);
  }
  if (const YAML::Node* n = fields.Find("spike")) {
    faults->spike_probability = InRange(*n, "sensor.faults.spike", kProbability);
  }
  if (const YAML::Node* n = fields.Find("empty_scan")) {
    faults->empty_scan_probability = InRange(*n, "sensor.faults.empty_scan", kProbability);
  }
  if (const YAML::Node* n = fields.Find("spike_range")) {
    if (!n->IsSequence() || n->size() != 2) {
      Fail(*n, "sensor.faults.spike_range", "expected [min, max] in metres, got " + Describe(*n));
    }
    const double low = Number((*n)[0], "sensor.faults.spike_range[0]");
    const double high = Number((*n)[1], "sensor.faults.spike_range[1]");
    if (!(low >= 0.0 && high >= low)) {
      Fail(*n, "sensor.faults.spike_range",
           "expected [min, max] with 0 <= min <= max, got " + Describe(*n));
    }
    faults->spike_min_range_m = low;
    faults->spike_max_range_m = high;
  }
}

void Parser::ParseStart(const Fields& root, Scene* scene,
                        std::optional<Eigen::Vector3d>* heading) const {
  const Fields fields(*this, root.Required("start"), "start", {"position", "heading"});
  const YAML::Node& position = fields.Required("position");
  scene->start_position_W = Vector(position, "start.position");
  scene->start_mark = MarkOf(position);
  if (const YAML::Node* n = fields.Find("heading")) {
    const Eigen::Vector3d h = Vector(*n, "start.heading");
    if (!(h.norm() > 0.0)) {
      Fail(*n, "start.heading",
           "expected a non-zero direction, got [" + (*n)[0].Scalar() + ", " + (*n)[1].Scalar() +
               ", " + (*n)[2].Scalar() + "]");
    }
    *heading = h.normalized();
  }
}

void Parser::ParseGoal(const Fields& root, Scene* scene, bool* has_tolerance) const {
  const Fields fields(*this, root.Required("goal"), "goal", {"position", "tolerance"});
  const YAML::Node& position = fields.Required("position");
  scene->goal_position_W = Vector(position, "goal.position");
  scene->goal_mark = MarkOf(position);
  *has_tolerance = false;
  if (const YAML::Node* n = fields.Find("tolerance")) {
    scene->goal_tolerance_m = InRange(*n, "goal.tolerance", kLengthRange_m);
    *has_tolerance = true;
  }
}

void Parser::ParseBounds(const Fields& root, Scene* scene) const {
  const Fields fields(*this, root.Required("bounds"), "bounds", {"min", "max"});
  const YAML::Node& min_node = fields.Required("min");
  const YAML::Node& max_node = fields.Required("max");
  const Eigen::Vector3d min = Vector(min_node, "bounds.min");
  const Eigen::Vector3d max = Vector(max_node, "bounds.max");
  for (int i = 0; i < 3; ++i) {
    if (!(min[i] < max[i])) {
      Fail(max_node[i], "bounds.max[" + std::to_string(i) + "]",
           "expected a number > bounds.min[" + std::to_string(i) + "] = " + min_node[i].Scalar() +
               ", got " + Describe(max_node[i]));
    }
  }
  scene->bounds_W = Eigen::AlignedBox3d(min, max);
}

Obstacle Parser::ParseObstacle(const YAML::Node& node, const std::string& key) const {
  const Fields outer(*this, node, key, {"box", "sphere", "cylinder", "points", "mesh"});
  if (outer.entries().size() != 1) {
    Fail(node, key,
         "expected exactly one of box, sphere, cylinder, points, mesh, got " +
             std::to_string(outer.entries().size()) + " of them");
  }
  const auto& [kind, body] = outer.entries().front();
  const std::string path = key + "." + kind;
  Obstacle obstacle;
  obstacle.mark = MarkOf(node);
  if (kind == "points") {
    if (!body.IsSequence() || body.size() == 0) {
      Fail(body, path, "expected a non-empty sequence of points [x, y, z], got " + Describe(body));
    }
    PointsShape points;
    for (std::size_t i = 0; i < body.size(); ++i) {
      points.points_W.push_back(Vector(body[i], path + "[" + std::to_string(i) + "]"));
    }
    obstacle.shape = std::move(points);
    return obstacle;
  }
  if (kind == "box") {
    const Fields f(*this, body, path, {"center", "size", "rpy_deg"});
    obstacle.X_WB.translation() = Vector(f.Required("center"), f.Child("center"));
    obstacle.X_WB.linear() = Rotation(f);
    obstacle.shape = BoxShape{PositiveVector(f.Required("size"), f.Child("size"))};
  } else if (kind == "sphere") {
    const Fields f(*this, body, path, {"center", "radius"});
    obstacle.X_WB.translation() = Vector(f.Required("center"), f.Child("center"));
    obstacle.shape = SphereShape{InRange(f.Required("radius"), f.Child("radius"), kLengthRange_m)};
  } else if (kind == "cylinder") {
    const Fields f(*this, body, path, {"center", "radius", "height", "rpy_deg"});
    obstacle.X_WB.translation() = Vector(f.Required("center"), f.Child("center"));
    obstacle.X_WB.linear() = Rotation(f);
    const double radius = InRange(f.Required("radius"), f.Child("radius"), kLengthRange_m);
    const double height = InRange(f.Required("height"), f.Child("height"), kLengthRange_m);
    obstacle.shape = CylinderShape{radius, height};
  } else {  // mesh
    const Fields f(*this, body, path, {"file", "scale", "position", "rpy_deg"});
    const YAML::Node& file_node = f.Required("file");
    const std::string name = Text(file_node, f.Child("file"));
    double scale = 1.0;
    if (const YAML::Node* n = f.Find("scale"))
      scale = InRange(*n, f.Child("scale"), kLengthRange_m);
    if (const YAML::Node* n = f.Find("position")) {
      obstacle.X_WB.translation() = Vector(*n, f.Child("position"));
    }
    obstacle.X_WB.linear() = Rotation(f);
    // Mesh paths are relative to the scene file's folder, so a scene moves with its meshes.
    std::filesystem::path resolved(name);
    if (resolved.is_relative()) {
      resolved = std::filesystem::path(file()).parent_path() / resolved;
    }
    const SourceMark where = MarkOf(file_node);
    if (const std::string problem = FileProblem(resolved); !problem.empty()) {
      Fail(where, f.Child("file"),
           "expected a readable mesh file, got '" + resolved.string() + "' (" + problem + ")");
    }
    try {
      obstacle.shape = LoadMesh(resolved.string(), scale, where);
    } catch (const InputError& e) {
      // LoadMesh names the place but not the key: put the key in.
      std::string message = e.what();
      const std::string prefix = ToString(where) + ": ";
      if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
      Fail(where, f.Child("file"), message);
    }
  }
  return obstacle;
}

Scene Parser::Parse(const YAML::Node& root) const {
  if (!root.IsDefined() || root.IsNull()) {
    Fail(SourceMark{file(), 1, 1}, "(document)",
         "expected a map with name, start, goal and bounds, got an empty document");
  }
  const Fields fields(
      *this, root, "",
      {"name", "robot", "control", "sensor", "start", "goal", "bounds", "time_limit", "obstacles"});
  Scene scene;
  scene.file = file();
  scene.name = Text(fields.Required("name"), "name");
  if (const YAML::Node* n = fields.Find("robot")) ParseRobot(*n, &scene);
  if (const YAML::Node* n = fields.Find("control")) ParseControl(*n, &scene);
  if (const YAML::Node* n = fields.Find("sensor")) ParseSensor(*n, &scene);
  std::optional<Eigen::Vector3d> heading;
  ParseStart(fields, &scene, &heading);
  bool has_tolerance = false;
  ParseGoal(fields, &scene, &has_tolerance);
  ParseBounds(fields, &scene);
  if (const YAML::Node* n = fields.Find("time_limit")) {
    scene.time_limit_s = InRange(*n, "time_limit", kTimeLimitRange_s);
  }
  if (const YAML::Node* n = fields.Find("obstacles")) {
    // `obstacles:` with nothing after it is an empty list, not an error.
    if (!n->IsNull()) {
      if (!n->IsSequence()) {
        Fail(*n, "obstacles", "expected a sequence of obstacles, got " + Describe(*n));
      }
      for (std::size_t i = 0; i < n->size(); ++i) {
        scene.obstacles.push_back(ParseObstacle((*n)[i], "obstacles[" + std::to_string(i) + "]"));
      }
    }
  }

  if (!has_tolerance) scene.goal_tolerance_m = scene.robot_radius_m;
  if (heading) {
    scene.start_heading_W = *heading;
  } else {
    const Eigen::Vector3d to_goal = scene.goal_position_W - scene.start_position_W;
    scene.start_heading_W = to_goal.norm() > 0.0 ? to_goal.normalized() : Eigen::Vector3d::UnitX();
  }

  const auto number = [](double x) {
    std::ostringstream out;
    out << x;
    return out.str();
  };
  const auto where = [](const Eigen::Vector3d& p) {
    std::ostringstream out;
    out << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
    return out.str();
  };
  const std::string box =
      "the bounds " + where(scene.bounds_W.min()) + " .. " + where(scene.bounds_W.max());
  if (!scene.bounds_W.contains(scene.start_position_W)) {
    Fail(scene.start_mark, "start.position",
         "expected a point inside " + box + ", got " + where(scene.start_position_W));
  }
  if (!scene.bounds_W.contains(scene.goal_position_W)) {
    Fail(scene.goal_mark, "goal.position",
         "expected a point inside " + box + ", got " + where(scene.goal_position_W));
  }
  if (!scene.obstacles.empty()) {
    const CollisionWorld world(scene);
    if (world.SphereCollides(scene.start_position_W, scene.robot_radius_m)) {
      Fail(scene.start_mark, "start.position",
           "expected a start where the robot (radius " + number(scene.robot_radius_m) +
               " m) is clear of every obstacle, got " + where(scene.start_position_W) +
               " overlapping an obstacle");
    }
    if (world.SphereCollides(scene.goal_position_W, kGoalProbeRadius_m)) {
      Fail(scene.goal_mark, "goal.position",
           "expected a goal outside every obstacle, got " + where(scene.goal_position_W) +
               " inside an obstacle");
    }
  }
  return scene;
}

}  // namespace

Scene ParseScene(const std::string& text, const std::string& file) {
  const Parser parser(file);
  const YAML::Node root = parser.Load(text);
  try {
    return parser.Parse(root);
  } catch (const YAML::Exception& e) {
    // Not expected (every access is checked first), but never let a yaml-cpp error escape as
    // anything other than bad input.
    parser.Fail(parser.MarkOf(e.mark), "(yaml)", "expected a readable scene, got " + e.msg);
  }
}

Scene LoadScene(const std::string& path) {
  // A folder opens as a stream on Linux and reads as nothing: say what it is instead.
  if (const std::string problem = FileProblem(path); !problem.empty()) {
    throw InputError(path + ":0:0: (file): expected a readable scene file, but " + problem);
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return ParseScene(text.str(), path);
}

}  // namespace oabench
