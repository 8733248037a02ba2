#include "environments/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "algorithms/input_error.h"
#include "environments/collision_world.h"
#include "environments/yaml_fields.h"
#include "tests/markdown_blocks.h"

namespace oabench {
namespace {

const std::string kSourceDir = OABENCH_SOURCE_DIR;
// Scenes parsed from text in these tests claim to live here, so their meshes resolve to
// tests/data/meshes/.
const std::string kDataFile = kSourceDir + "/tests/data/test.yaml";

// Four lines every valid scene here starts with; `extra` follows from line 5.
std::string Base(const std::string& extra) {
  return "name: t\n"
         "start: { position: [0, 0, 1.5] }\n"
         "goal: { position: [8, 0, 1.5] }\n"
         "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n" +
         extra;
}

std::string ErrorOf(const std::string& text, const std::string& file = "t.yaml") {
  try {
    ParseScene(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

template <typename T>
const T& ShapeOf(const Scene& scene, std::size_t i) {
  return std::get<T>(scene.obstacles.at(i).shape);
}

// The example at the top of scenes/README.md is a scene that loads (placed in scenes/examples/,
// beside the mesh it names), with every obstacle kind it shows.
TEST(SceneLoaderTest, TheReadmeExampleLoads) {
  const std::string readme = kSourceDir + "/scenes/README.md";
  const std::string yaml = testing::FirstYamlBlock(readme);
  const Scene scene = ParseScene(yaml, kSourceDir + "/scenes/examples/example.yaml");
  EXPECT_EQ(scene.name, "u-trap-example");
  EXPECT_EQ(scene.obstacles.size(), 5u);
}
TEST(SceneLoaderTest, EveryShapeParsesToItsValues) {
  const Scene scene = ParseScene(Base("obstacles:\n"
                                      "  - box: { center: [4, 0, 1.5], size: [0.2, 4, 3], "
                                      "rpy_deg: [0, 0, 90] }\n"
                                      "  - sphere: { center: [3, 2, 1], radius: 0.4 }\n"
                                      "  - cylinder: { center: [2, -2, 1.5], radius: 0.2, "
                                      "height: 3, rpy_deg: [90, 0, 0] }\n"
                                      "  - points: [[4, 1, 1], [4, 1.1, 1]]\n"
                                      "  - mesh: { file: meshes/cube.obj, scale: 2, "
                                      "position: [6, 3, 2], rpy_deg: [0, 90, 0] }\n"),
                                 kDataFile);
  ASSERT_EQ(scene.obstacles.size(), 5u);

  EXPECT_TRUE(ShapeOf<BoxShape>(scene, 0).size_m.isApprox(Eigen::Vector3d(0.2, 4, 3)));
  EXPECT_TRUE(scene.obstacles[0].X_WB.translation().isApprox(Eigen::Vector3d(4, 0, 1.5)));
  // Yaw 90 deg turns body x into world y.
  EXPECT_TRUE((scene.obstacles[0].X_WB.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_EQ(scene.obstacles[0].mark.line, 6);
  EXPECT_EQ(scene.obstacles[0].mark.column, 5);

  EXPECT_DOUBLE_EQ(ShapeOf<SphereShape>(scene, 1).radius_m, 0.4);
  EXPECT_TRUE(scene.obstacles[1].X_WB.translation().isApprox(Eigen::Vector3d(3, 2, 1)));
  EXPECT_TRUE(scene.obstacles[1].X_WB.linear().isIdentity());

  EXPECT_DOUBLE_EQ(ShapeOf<CylinderShape>(scene, 2).radius_m, 0.2);
  EXPECT_DOUBLE_EQ(ShapeOf<CylinderShape>(scene, 2).height_m, 3.0);
  // Roll 90 deg turns body z (the axis) into world -y.
  EXPECT_TRUE((scene.obstacles[2].X_WB.linear() * Eigen::Vector3d::UnitZ())
                  .isApprox(-Eigen::Vector3d::UnitY(), 1e-12));

  const PointsShape& points = ShapeOf<PointsShape>(scene, 3);
  ASSERT_EQ(points.points_W.size(), 2u);
  EXPECT_TRUE(points.points_W[1].isApprox(Eigen::Vector3d(4, 1.1, 1)));

  const MeshShape& mesh = ShapeOf<MeshShape>(scene, 4);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.file, kSourceDir + "/tests/data/meshes/cube.obj");
  for (const Eigen::Vector3d& v : mesh.vertices_B) {
    EXPECT_NEAR(v.cwiseAbs().maxCoeff(), 1.0, 1e-12);  // the unit cube, scaled by 2
  }
  EXPECT_TRUE(scene.obstacles[4].X_WB.translation().isApprox(Eigen::Vector3d(6, 3, 2)));
  // Pitch 90 deg turns body x into world -z.
  EXPECT_TRUE((scene.obstacles[4].X_WB.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(SceneLoaderTest, RollPitchYawComposeAsRzRyRx) {
  const Scene scene =
      ParseScene(Base("obstacles:\n"
                      "  - box: { center: [4, 0, 1], size: [1, 1, 1], rpy_deg: [30, 20, 10] }\n"),
                 "t.yaml");
  const double d = std::numbers::pi / 180.0;
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(10 * d, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(20 * d, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(30 * d, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(scene.obstacles[0].X_WB.linear().isApprox(expected, 1e-12));
}

TEST(SceneLoaderTest, OptionalSectionsAreRead) {
  const Scene scene = ParseScene(
      "name: full\n"
      "robot: { radius: 0.25, max_speed: 0.5, max_turn_rate: 1.2 }\n"
      "control: { period: 0.1, security_distance: 0.8, motion_law: holonomic }\n"
      "sensor: { resolution_deg: 2, range: 6, azimuth_fov_deg: 180, elevation_fov_deg: 90,\n"
      "          noise_stddev: 0.01, dropout: 0.05 }\n"
      "start: { position: [0, 0, 1.5], heading: [0, 2, 0] }\n"
      "goal: { position: [8, 0, 1.5], tolerance: 0.4 }\n"
      "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n"
      "time_limit: 60\n"
      "obstacles: []\n",
      "full.yaml");
  EXPECT_EQ(scene.name, "full");
  EXPECT_EQ(scene.file, "full.yaml");
  EXPECT_DOUBLE_EQ(scene.robot_radius_m, 0.25);
  EXPECT_DOUBLE_EQ(scene.motion.max_speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(scene.motion.max_turn_rate_radps, 1.2);
  EXPECT_DOUBLE_EQ(scene.motion.max_speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(scene.motion.max_turn_rate_radps, 1.2);
  EXPECT_DOUBLE_EQ(scene.motion.security_distance_m, 0.8);
  EXPECT_EQ(scene.motion.kind, MotionLawKind::kIdealHolonomic);
  EXPECT_DOUBLE_EQ(scene.control_period_s, 0.1);
  EXPECT_DOUBLE_EQ(scene.sensor.resolution_deg, 2);
  EXPECT_DOUBLE_EQ(scene.sensor.range_m, 6);
  EXPECT_DOUBLE_EQ(scene.sensor.azimuth_fov_deg, 180);
  EXPECT_DOUBLE_EQ(scene.sensor.elevation_fov_deg, 90);
  EXPECT_DOUBLE_EQ(scene.sensor.noise_stddev_m, 0.01);
  EXPECT_DOUBLE_EQ(scene.sensor.dropout_probability, 0.05);
  EXPECT_TRUE(scene.start_heading_W.isApprox(Eigen::Vector3d::UnitY()));  // normalised
  EXPECT_DOUBLE_EQ(scene.goal_tolerance_m, 0.4);
  EXPECT_DOUBLE_EQ(scene.time_limit_s, 60);
  EXPECT_TRUE(scene.bounds_W.min().isApprox(Eigen::Vector3d(-2, -6, 0)));
  EXPECT_TRUE(scene.bounds_W.max().isApprox(Eigen::Vector3d(12, 6, 4)));
  EXPECT_TRUE(scene.obstacles.empty());
  EXPECT_EQ(scene.start_mark.line, 6);
  EXPECT_EQ(scene.start_mark.column, 20);
  EXPECT_EQ(scene.goal_mark.line, 7);
  EXPECT_EQ(scene.goal_mark.column, 19);
}

TEST(SceneLoaderTest, DefaultsFillWhatIsLeftOut) {
  const Scene scene = ParseScene(
      "name: d\n"
      "robot: { radius: 0.5 }\n"
      "start: { position: [0, 0, 1] }\n"
      "goal: { position: [3, 0, 5] }\n"
      "bounds: { min: [-1, -1, 0], max: [4, 1, 6] }\n",
      "d.yaml");
  // Toward the goal, vertical part included, normalised: (3, 0, 4) / 5.
  EXPECT_TRUE(scene.start_heading_W.isApprox(Eigen::Vector3d(0.6, 0, 0.8), 1e-12));
  EXPECT_DOUBLE_EQ(scene.goal_tolerance_m, 0.5);  // the robot radius
  EXPECT_DOUBLE_EQ(scene.time_limit_s, 120);
  EXPECT_DOUBLE_EQ(scene.control_period_s, 0.25);
  EXPECT_DOUBLE_EQ(scene.motion.max_speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(scene.motion.max_speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(scene.motion.max_turn_rate_radps, 0.7);
  EXPECT_DOUBLE_EQ(scene.motion.security_distance_m, 0.6);
  EXPECT_EQ(scene.motion.kind, MotionLawKind::kThesis);
  EXPECT_DOUBLE_EQ(scene.sensor.resolution_deg, 3);
  EXPECT_DOUBLE_EQ(scene.sensor.range_m, 10);
  EXPECT_DOUBLE_EQ(scene.sensor.azimuth_fov_deg, 360);
  EXPECT_DOUBLE_EQ(scene.sensor.elevation_fov_deg, 180);
  EXPECT_DOUBLE_EQ(scene.sensor.noise_stddev_m, 0);
  EXPECT_DOUBLE_EQ(scene.sensor.dropout_probability, 0);
  EXPECT_TRUE(scene.obstacles.empty());
}

TEST(SceneLoaderTest, EmptyObstacleKeyMeansNoObstacles) {
  EXPECT_TRUE(ParseScene(Base("obstacles:\n"), "t.yaml").obstacles.empty());
}

// ---- the example scenes -------------------------------------------------------------------

Scene Example(const std::string& name) {
  return LoadScene(kSourceDir + "/scenes/examples/" + name + ".yaml");
}

TEST(SceneLoaderTest, WallExampleBlocksTheStraightLine) {
  const Scene scene = Example("wall");
  EXPECT_EQ(scene.name, "wall");
  const CollisionWorld world(scene);
  EXPECT_TRUE(world.SweptSphereCollides(scene.start_position_W, scene.goal_position_W,
                                        scene.robot_radius_m));
}

TEST(SceneLoaderTest, FreeExampleLeavesTheStraightLineOpen) {
  const Scene scene = Example("free");
  const CollisionWorld world(scene);
  EXPECT_FALSE(world.SweptSphereCollides(scene.start_position_W, scene.goal_position_W,
                                         scene.robot_radius_m));
}

TEST(SceneLoaderTest, SealedExampleEnclosesTheGoal) {
  const Scene scene = Example("sealed");
  EXPECT_LE(scene.time_limit_s, 60);
  const CollisionWorld world(scene);
  // Every way out of the goal, a tiny sphere hits the shell within 3 m.
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0),
        Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1),
        Eigen::Vector3d(1, 1, 1).normalized(), Eigen::Vector3d(-1, 1, -1).normalized()}) {
    EXPECT_TRUE(
        world.SweptSphereCollides(scene.goal_position_W, scene.goal_position_W + 3 * d, 0.01))
        << d.transpose();
  }
}

TEST(SceneLoaderTest, DoorwayExampleFitsTheRobotAndNoWiderOne) {
  const Scene scene = Example("doorway");
  const CollisionWorld world(scene);
  const double r = scene.robot_radius_m;
  // The straight line runs through the doorway's centre; the doorway is 1.5 diameters wide.
  EXPECT_FALSE(world.SweptSphereCollides(scene.start_position_W, scene.goal_position_W, r));
  EXPECT_TRUE(
      world.SweptSphereCollides(scene.start_position_W, scene.goal_position_W, 1.5 * r + 0.01));
  // Off the doorway the wall blocks everything, up to the bounds.
  EXPECT_TRUE(world.SweptSphereCollides({0, 3, 1.5}, {8, 3, 1.5}, 0.01));
  EXPECT_TRUE(world.SweptSphereCollides({0, 0, 3.5}, {8, 0, 3.5}, 0.01));
}

TEST(SceneLoaderTest, UTrapExampleCatchesTheStraightLine) {
  const Scene scene = Example("u_trap");
  const CollisionWorld world(scene);
  EXPECT_TRUE(world.SweptSphereCollides(scene.start_position_W, scene.goal_position_W,
                                        scene.robot_radius_m));
  // It opens toward the start: the robot can enter 2 m straight ahead.
  EXPECT_FALSE(world.SweptSphereCollides(scene.start_position_W,
                                         scene.start_position_W + Eigen::Vector3d(4, 0, 0),
                                         scene.robot_radius_m));
}

TEST(SceneLoaderTest, MeshRoomExampleLoadsItsMesh) {
  const Scene scene = Example("mesh_room");
  ASSERT_EQ(scene.obstacles.size(), 1u);
  const MeshShape& mesh = ShapeOf<MeshShape>(scene, 0);
  EXPECT_EQ(mesh.triangles.size(), 60u);
  EXPECT_EQ(mesh.file, kSourceDir + "/scenes/examples/meshes/room.obj");
  const CollisionWorld world(scene);
  // Through the door into the room.
  EXPECT_FALSE(world.SweptSphereCollides(scene.start_position_W, scene.goal_position_W,
                                         scene.robot_radius_m));
  EXPECT_TRUE(world.SweptSphereCollides({0, 1.5, 1.5}, {5, 1.5, 1.5}, scene.robot_radius_m));
}

// ---- errors: each names file:line:column and the key --------------------------------------

TEST(SceneLoaderErrorTest, YamlSyntaxError) {
  EXPECT_EQ(ErrorOf("name: t\nstart: { position: [0, 0, 1.5]\ngoal: x\n"),
            "t.yaml:3:1: (yaml): expected valid YAML, got a syntax error: end of map flow not "
            "found");
}

TEST(SceneLoaderErrorTest, EmptyDocument) {
  const std::string expected =
      "t.yaml:1:1: (document): expected a map with name, start, goal and bounds, got an empty "
      "document";
  EXPECT_EQ(ErrorOf(""), expected);
  EXPECT_EQ(ErrorOf("# only a comment\n"), expected);
}

TEST(SceneLoaderErrorTest, DocumentThatIsNotAMap) {
  EXPECT_EQ(ErrorOf("- a\n- b\n"),
            "t.yaml:1:1: (document): expected a map with keys name, robot, control, sensor, "
            "start, goal, bounds, time_limit, obstacles, got a sequence of 2 elements");
}

TEST(SceneLoaderErrorTest, MissingRequiredKeys) {
  const std::string start = "start: { position: [0, 0, 1.5] }\n";
  const std::string goal = "goal: { position: [8, 0, 1.5] }\n";
  const std::string bounds = "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n";
  EXPECT_EQ(ErrorOf(start + goal + bounds),
            "t.yaml:1:1: name: expected this required key, got a document without it");
  EXPECT_EQ(ErrorOf("name: t\n" + goal + bounds),
            "t.yaml:1:1: start: expected this required key, got a document without it");
  EXPECT_EQ(ErrorOf("name: t\n" + start + bounds),
            "t.yaml:1:1: goal: expected this required key, got a document without it");
  EXPECT_EQ(ErrorOf("name: t\n" + start + goal),
            "t.yaml:1:1: bounds: expected this required key, got a document without it");
  EXPECT_EQ(ErrorOf("name: t\nstart: { heading: [1, 0, 0] }\n" + goal + bounds),
            "t.yaml:2:8: start.position: expected this required key, got a map without it");
  EXPECT_EQ(ErrorOf("name: t\n" + start + goal + "bounds: { min: [0, 0, 0] }\n"),
            "t.yaml:4:9: bounds.max: expected this required key, got a map without it");
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - sphere: { center: [3, 3, 1] }\n")),
            "t.yaml:6:13: obstacles[0].sphere.radius: expected this required key, got a "
            "map without it");
}

TEST(SceneLoaderErrorTest, UnknownKeysListTheValidOnes) {
  EXPECT_EQ(ErrorOf(Base("speed: 3\n")),
            "t.yaml:5:1: speed: expected one of the keys name, robot, control, sensor, start, "
            "goal, bounds, time_limit, obstacles, got unknown key 'speed'");
  EXPECT_EQ(ErrorOf("name: t\nstart: { position: [0, 0, 1.5], headng: [1, 0, 0] }\n"
                    "goal: { position: [8, 0, 1.5] }\n"
                    "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n"),
            "t.yaml:2:33: start.headng: expected one of the keys position, heading, got unknown "
            "key 'headng'");
  EXPECT_EQ(ErrorOf(Base("obstacles:\n"
                         "  - sphere: { center: [3, 3, 1], radius: 0.2 }\n"
                         "  - sphere: { center: [3, 3, 1], radus: 0.2 }\n")),
            "t.yaml:7:34: obstacles[1].sphere.radus: expected one of the keys center, radius, "
            "got unknown key 'radus'");
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - cone: { center: [3, 3, 1] }\n")),
            "t.yaml:6:5: obstacles[0].cone: expected one of the keys box, sphere, cylinder, "
            "points, mesh, got unknown key 'cone'");
  EXPECT_EQ(
      ErrorOf(Base("sensor: { fov: 3 }\n")),
      "t.yaml:5:11: sensor.fov: expected one of the keys resolution_deg, range, "
      "azimuth_fov_deg, elevation_fov_deg, noise_stddev, dropout, faults, got unknown key 'fov'");
}

TEST(SceneLoaderErrorTest, DuplicateKey) {
  EXPECT_EQ(ErrorOf(Base("time_limit: 10\ntime_limit: 20\n")),
            "t.yaml:6:1: time_limit: expected each key once, got it twice");
  // In a free-form map (any key accepted, as a suite's parameter sets), a repeated key that is
  // no name is quoted.
  const YamlReader reader("t.yaml");
  try {
    YamlReader::Fields(reader, YAML::Load("{\"a b\": 1, \"a b\": 2}"), "parameters", {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "t.yaml:1:12: parameters.(key): expected each key once, got 'a b' twice");
  }
}

// A key that does not read as a name is "(key)" in the key part of the message, and quoted whole
// in its "got" part: one starting with ": " (the scene_parser fuzz target's input, kept in
// tests/fuzz/corpus/scene_parser/regressions/) made the message's "key: what" unreadable.
TEST(SceneLoaderErrorTest, AKeyThatIsNoNameIsQuotedNotTakenForTheMessagesKey) {
  EXPECT_EQ(ErrorOf(Base("\": x: [1, 2]\": 3\n")),
            "t.yaml:5:1: (key): expected one of the keys name, robot, control, sensor, start, "
            "goal, bounds, time_limit, obstacles, got unknown key ': x: [1, 2]'");
  EXPECT_EQ(ErrorOf(Base("sensor: { \"two\\nlines\": 3 }\n")),
            "t.yaml:5:11: sensor.(key): expected one of the keys resolution_deg, range, "
            "azimuth_fov_deg, elevation_fov_deg, noise_stddev, dropout, faults, got unknown key "
            "'two\nlines'");
}

TEST(SceneLoaderErrorTest, ObstacleWithTwoShapes) {
  EXPECT_EQ(ErrorOf(Base("obstacles:\n"
                         "  - sphere: { center: [3, 3, 1], radius: 0.2 }\n"
                         "    box: { center: [3, 3, 1], size: [1, 1, 1] }\n")),
            "t.yaml:6:5: obstacles[0]: expected exactly one of box, sphere, cylinder, points, "
            "mesh, got 2 of them");
}

TEST(SceneLoaderErrorTest, WrongTypes) {
  EXPECT_EQ(ErrorOf(Base("time_limit: soon\n")),
            "t.yaml:5:13: time_limit: expected a number, got 'soon'");
  EXPECT_EQ(ErrorOf(Base("time_limit: \"30\"\n")),
            "t.yaml:5:13: time_limit: expected a number, got '30'");
  EXPECT_EQ(ErrorOf(Base("time_limit: [30]\n")),
            "t.yaml:5:13: time_limit: expected a number, got a sequence of 1 element");
  EXPECT_EQ(ErrorOf("name: [a, b]\nstart: { position: [0, 0, 1.5] }\n"
                    "goal: { position: [8, 0, 1.5] }\n"
                    "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n"),
            "t.yaml:1:7: name: expected a non-empty string, got a sequence of 2 elements");
  EXPECT_EQ(ErrorOf("name: t\nstart: { position: 5 }\n"
                    "goal: { position: [8, 0, 1.5] }\n"
                    "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n"),
            "t.yaml:2:20: start.position: expected a sequence of 3 numbers [x, y, z], got '5'");
  EXPECT_EQ(ErrorOf(Base("robot: 0.3\n")),
            "t.yaml:5:8: robot: expected a map with keys radius, max_speed, max_turn_rate, got "
            "'0.3'");
  EXPECT_EQ(ErrorOf(Base("obstacles: { box: 1 }\n")),
            "t.yaml:5:12: obstacles: expected a sequence of obstacles, got a map");
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - points: [[1, 1, x]]\n")),
            "t.yaml:6:21: obstacles[0].points[0][2]: expected a number, got 'x'");
  EXPECT_EQ(ErrorOf(Base("control: { motion_law: fast }\n")),
            "t.yaml:5:24: control.motion_law: expected 'thesis', 'heading' or 'holonomic', got 'fast'");
  EXPECT_EQ(ErrorOf(Base("control: { slow_down: maybe }\n")),
            "t.yaml:5:23: control.slow_down: expected true or false, got 'maybe'");
}

TEST(SceneLoaderTest, SlowDownDefaultsOnAndCanBeTurnedOff) {
  EXPECT_TRUE(ParseScene(Base(""), "t.yaml").motion.slow_down_inside_security_distance);
  EXPECT_FALSE(ParseScene(Base("control: { slow_down: false }\n"), "t.yaml")
                   .motion.slow_down_inside_security_distance);
}

TEST(SceneLoaderErrorTest, WrongVectorLength) {
  EXPECT_EQ(ErrorOf(Base("obstacles:\n"
                         "  - sphere: { center: [3, 3, 1], radius: 0.2 }\n"
                         "  - sphere: { center: [3, 3, 1], radius: 0.2 }\n"
                         "  - box: { center: [4, 0, 1.5], size: [0.2, 4] }\n")),
            "t.yaml:8:39: obstacles[2].box.size: expected a sequence of 3 numbers [x, y, z], got "
            "2 elements");
  EXPECT_EQ(ErrorOf("name: t\nstart: { position: [0, 0, 1.5, 2] }\n"
                    "goal: { position: [8, 0, 1.5] }\n"
                    "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n"),
            "t.yaml:2:20: start.position: expected a sequence of 3 numbers [x, y, z], got 4 "
            "elements");
}

TEST(SceneLoaderErrorTest, NonFiniteNumbers) {
  EXPECT_EQ(ErrorOf(Base("time_limit: .inf\n")),
            "t.yaml:5:13: time_limit: expected a finite number, got '.inf'");
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - sphere: { center: [3, .nan, 1], radius: 0.2 }\n")),
            "t.yaml:6:27: obstacles[0].sphere.center[1]: expected a finite number, got '.nan'");
  EXPECT_EQ(ErrorOf(Base("robot: { max_speed: -.inf }\n")),
            "t.yaml:5:21: robot.max_speed: expected a finite number, got '-.inf'");
}

TEST(SceneLoaderErrorTest, NonPositiveSizes) {
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - box: { center: [4, 0, 1.5], size: [0.2, 0, 3] }\n")),
            "t.yaml:6:45: obstacles[0].box.size[1]: expected a number > 0, got '0'");
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - sphere: { center: [4, 3, 1.5], radius: -1 }\n")),
            "t.yaml:6:44: obstacles[0].sphere.radius: expected a number in (0, 1000000], got '-1'");
  EXPECT_EQ(
      ErrorOf(Base("obstacles:\n"
                   "  - cylinder: { center: [4, 3, 1.5], radius: 0.2, height: 0 }\n")),
      "t.yaml:6:59: obstacles[0].cylinder.height: expected a number in (0, 1000000], got '0'");
  EXPECT_EQ(
      ErrorOf(Base("obstacles:\n  - mesh: { file: meshes/cube.obj, scale: 0 }\n"), kDataFile),
      kDataFile + ":6:43: obstacles[0].mesh.scale: expected a number in (0, 1000000], got '0'");
  EXPECT_EQ(ErrorOf(Base("robot: { radius: 0 }\n")),
            "t.yaml:5:18: robot.radius: expected a number in (0, 1000000], got '0'");
  EXPECT_EQ(ErrorOf(Base("control: { period: -0.25 }\n")),
            "t.yaml:5:20: control.period: expected a number in [0.001, 10], got '-0.25'");
  EXPECT_EQ(ErrorOf(Base("time_limit: 0\n")),
            "t.yaml:5:13: time_limit: expected a number in (0, 1000000], got '0'");
  EXPECT_EQ(ErrorOf("name: t\nstart: { position: [0, 0, 1.5] }\n"
                    "goal: { position: [8, 0, 1.5], tolerance: 0 }\n"
                    "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n"),
            "t.yaml:3:43: goal.tolerance: expected a number in (0, 1000000], got '0'");
}

TEST(SceneLoaderErrorTest, BoundsMinNotBelowMax) {
  EXPECT_EQ(ErrorOf("name: t\nstart: { position: [0, 0, 1.5] }\n"
                    "goal: { position: [8, 0, 1.5] }\n"
                    "bounds: { min: [-2, -6, 4], max: [12, 6, 4] }\n"),
            "t.yaml:4:42: bounds.max[2]: expected a number > bounds.min[2] = 4, got '4'");
}

TEST(SceneLoaderErrorTest, StartOrGoalOutsideTheBounds) {
  EXPECT_EQ(ErrorOf("name: t\nstart: { position: [-3, 0, 1.5] }\n"
                    "goal: { position: [8, 0, 1.5] }\n"
                    "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n"),
            "t.yaml:2:20: start.position: expected a point inside the bounds [-2, -6, 0] .. "
            "[12, 6, 4], got [-3, 0, 1.5]");
  EXPECT_EQ(ErrorOf("name: t\nstart: { position: [0, 0, 1.5] }\n"
                    "goal: { position: [8, 0, 4.5] }\n"
                    "bounds: { min: [-2, -6, 0], max: [12, 6, 4] }\n"),
            "t.yaml:3:19: goal.position: expected a point inside the bounds [-2, -6, 0] .. "
            "[12, 6, 4], got [8, 0, 4.5]");
}

TEST(SceneLoaderErrorTest, StartWhereTheRobotOverlapsAnObstacle) {
  // The box face is 0.2 m from the start, less than the 0.3 m robot radius.
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - box: { center: [0.7, 0, 1.5], size: [1, 1, 1] }\n")),
            "t.yaml:2:20: start.position: expected a start where the robot (radius 0.3 m) "
            "is clear of every obstacle, got [0, 0, 1.5] overlapping an obstacle");
  // 0.4 m away is fine.
  EXPECT_NO_THROW(
      ParseScene(Base("obstacles:\n  - box: { center: [0.9, 0, 1.5], size: [1, 1, 1] }\n"), "t"));
}

TEST(SceneLoaderErrorTest, GoalInsideAnObstacle) {
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - sphere: { center: [8.2, 0, 1.5], radius: 0.5 }\n")),
            "t.yaml:3:19: goal.position: expected a goal outside every obstacle, got [8, 0, 1.5] "
            "inside an obstacle");
  // Only the goal point counts: an obstacle 0.1 m from it is allowed.
  EXPECT_NO_THROW(
      ParseScene(Base("obstacles:\n  - sphere: { center: [8.6, 0, 1.5], radius: 0.5 }\n"), "t"));
}

TEST(SceneLoaderErrorTest, MeshFileProblems) {
  const std::string dir = kSourceDir + "/tests/data/";
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - mesh: { file: meshes/nowhere.obj }\n"), kDataFile),
            kDataFile + ":6:19: obstacles[0].mesh.file: expected a readable mesh file, got '" +
                dir + "meshes/nowhere.obj' (it does not exist)");
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - mesh: { file: meshes }\n"), kDataFile),
            kDataFile + ":6:19: obstacles[0].mesh.file: expected a readable mesh file, got '" +
                dir + "meshes' (it is a folder)");
  const std::string garbage =
      ErrorOf(Base("obstacles:\n  - mesh: { file: meshes/garbage.stl }\n"), kDataFile);
  EXPECT_EQ(garbage.rfind(kDataFile + ":6:19: obstacles[0].mesh.file: mesh '" + dir +
                              "meshes/garbage.stl': expected a mesh file assimp can read",
                          0),
            0u)
      << garbage;
  EXPECT_EQ(ErrorOf(Base("obstacles:\n  - mesh: { file: meshes/no_triangles.obj }\n"), kDataFile)
                .rfind(kDataFile + ":6:19: obstacles[0].mesh.file: mesh '" + dir +
                           "meshes/no_triangles.obj': expected",
                       0),
            0u);
}

TEST(SceneLoaderErrorTest, SensorValuesOutOfRange) {
  EXPECT_EQ(ErrorOf(Base("sensor: { resolution_deg: 0 }\n")),
            "t.yaml:5:27: sensor.resolution_deg: expected a number in [0.1, 90], got '0'");
  EXPECT_EQ(ErrorOf(Base("sensor: { resolution_deg: 91 }\n")),
            "t.yaml:5:27: sensor.resolution_deg: expected a number in [0.1, 90], got '91'");
  EXPECT_EQ(ErrorOf(Base("sensor: { range: 0 }\n")),
            "t.yaml:5:18: sensor.range: expected a number in (0, 1000000], got '0'");
  EXPECT_EQ(ErrorOf(Base("sensor: { azimuth_fov_deg: 361 }\n")),
            "t.yaml:5:28: sensor.azimuth_fov_deg: expected a number in [0, 360], got '361'");
  EXPECT_EQ(ErrorOf(Base("sensor: { elevation_fov_deg: 181 }\n")),
            "t.yaml:5:30: sensor.elevation_fov_deg: expected a number in [0, 180], got '181'");
  EXPECT_EQ(ErrorOf(Base("sensor: { elevation_fov_deg: 0 }\n")), "no error")
      << "a zero elevation field of view is a horizontal ring (a 2D scanner)";
  EXPECT_EQ(ErrorOf(Base("sensor: { noise_stddev: -0.1 }\n")),
            "t.yaml:5:25: sensor.noise_stddev: expected a number in [0, 1000], got '-0.1'");
  EXPECT_EQ(ErrorOf(Base("sensor: { dropout: 1 }\n")),
            "t.yaml:5:20: sensor.dropout: expected a number in [0, 1), got '1'");
}

TEST(SceneLoaderErrorTest, MissingSceneFile) {
  try {
    LoadScene("/nonexistent/scene.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/scene.yaml:", 0), 0u) << e.what();
  }
  EXPECT_THROW(LoadScene(kSourceDir + "/scenes/examples"), InputError);  // a folder
}

TEST(SceneLoaderErrorTest, LoadSceneNamesTheFileInMessages) {
  EXPECT_NO_THROW(Example("wall"));
  const std::string path = kSourceDir + "/tests/data/bad_scene.yaml";
  try {
    LoadScene(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        path + ":7:42: obstacles[0].sphere.radius: expected a number in (0, 1000000], got '-0.4'");
  }
}

}  // namespace
}  // namespace oabench
