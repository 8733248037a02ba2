// The range sensor's full scan (the thesis' 3 deg sphere, 7320 rays) on a seeded scene of 200
// random boxes, spheres and cylinders in a 20 m cube around the robot, against the same rays cast
// one by one with plain btCollisionWorld::rayTest. Counter "rays" is rays per second.
// BM_RangeSensorScanClosedScene: the scan in issue 6's closed generated scenes (thin slabs for
// floor, ceiling and walls; leaning trunks, boxes, pillars) from 16 seeded poses in turn, with
// each solid culled by its bounding sphere alone (max_balls 1) and by the default cover
// (RayCulling): the ranges are the same bits either way, only the time differs. Figures: README.md,
// "Speed".
//   build/benchmarks/range_sensor_bench --benchmark_filter=ClosedScene
#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "benchmarks/closed_scenes.h"
#include "environments/bullet_world.h"
#include "environments/random_draws.h"
#include "environments/range_sensor.h"
#include "environments/scene.h"
#include "environments/scene_source.h"

namespace oabench {
namespace {

Obstacle MakeObstacle(decltype(Obstacle::shape) shape, const Eigen::Isometry3d& X_WB) {
  return Obstacle{std::move(shape), X_WB, SourceMark{}};
}

// Sizes from 0.2 m to 2 m; none contains the robot at the origin.
Scene RandomPrimitives(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0), size(0.2, 2.0);
  std::uniform_int_distribution<int> kind(0, 2);
  std::normal_distribution<double> normal;
  Scene scene;
  scene.name = "200 random primitives";
  while (static_cast<int>(scene.obstacles.size()) < count) {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() = DrawLastFirst<3>([&](int) { return coordinate(rng); });
    const Eigen::Vector4d q = DrawLastFirst<4>([&](int) { return normal(rng); });
    X_WB.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    // Keep the robot 0.3 m clear of every obstacle's bounding sphere.
    const double clear_m = X_WB.translation().norm() - 0.3;
    switch (kind(rng)) {
      case 0: {
        const Eigen::Vector3d edges = DrawLastFirst<3>([&](int) { return size(rng); });
        if (clear_m > 0.5 * edges.norm()) {
          scene.obstacles.push_back(MakeObstacle(BoxShape{edges}, X_WB));
        }
        break;
      }
      case 1: {
        const double radius_m = 0.5 * size(rng);
        if (clear_m > radius_m)
          scene.obstacles.push_back(MakeObstacle(SphereShape{radius_m}, X_WB));
        break;
      }
      default: {
        const double radius_m = 0.5 * size(rng), height_m = size(rng);
        if (clear_m > std::hypot(radius_m, 0.5 * height_m)) {
          scene.obstacles.push_back(MakeObstacle(CylinderShape{radius_m, height_m}, X_WB));
        }
        break;
      }
    }
  }
  return scene;
}

const Scene& BenchScene() {
  static const Scene scene = RandomPrimitives(200, 2026);
  return scene;
}

const Eigen::Matrix3d kR_WR =
    Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();

void BM_RangeSensorScan(benchmark::State& state) {
  BulletWorld world(BenchScene());
  RangeSensor sensor(world, SensorSpec{});
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  for (auto _ : state) {
    sensor.Scan(Eigen::Vector3d::Zero(), kR_WR, rng, &points_R);
    benchmark::DoNotOptimize(points_R.data());
  }
  const double rays = static_cast<double>(sensor.ray_directions_R().size());
  state.counters["rays"] = benchmark::Counter(rays * static_cast<double>(state.iterations()),
                                              benchmark::Counter::kIsRate);
  state.counters["hits_per_scan"] = static_cast<double>(points_R.size());
}
BENCHMARK(BM_RangeSensorScan)->Unit(benchmark::kMicrosecond);

// The same scan with noise and dropout on: the cost of the random draws.
void BM_RangeSensorScanNoisy(benchmark::State& state) {
  BulletWorld world(BenchScene());
  SensorSpec spec;
  spec.noise_stddev_m = 0.01;
  spec.dropout_probability = 0.05;
  RangeSensor sensor(world, spec);
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  for (auto _ : state) {
    sensor.Scan(Eigen::Vector3d::Zero(), kR_WR, rng, &points_R);
    benchmark::DoNotOptimize(points_R.data());
  }
  const double rays = static_cast<double>(sensor.ray_directions_R().size());
  state.counters["rays"] = benchmark::Counter(rays * static_cast<double>(state.iterations()),
                                              benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RangeSensorScanNoisy)->Unit(benchmark::kMicrosecond);

// The worst case of the Bullet fallback: the primitives inside a closed 16 m room given as a
// triangle mesh, which every ray meets, so every ray also runs btCollisionWorld::rayTestSingle.
void BM_RangeSensorScanInMeshRoom(benchmark::State& state) {
  Scene scene = BenchScene();
  MeshShape room;
  room.file = "room (in code)";
  for (int c = 0; c < 8; ++c) {
    room.vertices_B.emplace_back(c & 1 ? 8.0 : -8.0, c & 2 ? 8.0 : -8.0, c & 4 ? 8.0 : -8.0);
  }
  room.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                    {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  scene.obstacles.push_back(MakeObstacle(room, Eigen::Isometry3d::Identity()));
  BulletWorld world(scene);
  RangeSensor sensor(world, SensorSpec{});
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  for (auto _ : state) {
    sensor.Scan(Eigen::Vector3d::Zero(), kR_WR, rng, &points_R);
    benchmark::DoNotOptimize(points_R.data());
  }
  const double rays = static_cast<double>(sensor.ray_directions_R().size());
  state.counters["rays"] = benchmark::Counter(rays * static_cast<double>(state.iterations()),
                                              benchmark::Counter::kIsRate);
  state.counters["hits_per_scan"] = static_cast<double>(points_R.size());
}
BENCHMARK(BM_RangeSensorScanInMeshRoom)->Unit(benchmark::kMicrosecond);

// Argument 0: the scene (bench::kClosedScenes, seed 0); argument 1: RayCulling::max_balls.
void BM_RangeSensorScanClosedScene(benchmark::State& state) {
  const bench::ClosedScene& closed = bench::kClosedScenes.at(state.range(0));
  const Scene scene = BuildScene(ParseSceneSource(bench::ClosedSceneSource(closed, 0)));
  BulletWorld world(scene);
  RayCulling culling;
  culling.max_balls = static_cast<int>(state.range(1));
  RangeSensor sensor(world, SensorSpec{}, culling);
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> positions_W;
  std::vector<Eigen::Matrix3d> rotations_WR;
  const Eigen::Vector3d lo = scene.bounds_W.min(), hi = scene.bounds_W.max();
  for (int pose = 0; pose < 16; ++pose) {
    positions_W.push_back(DrawLastFirst<3>([&](int i) { return Uniform(rng, lo[i], hi[i]); }));
    rotations_WR.push_back(
        Eigen::AngleAxisd(Uniform(rng, -3.0, 3.0), Eigen::Vector3d::UnitZ()).toRotationMatrix());
  }
  std::vector<Eigen::Vector3d> points_R;
  size_t pose = 0;
  for (auto _ : state) {
    sensor.Scan(positions_W[pose], rotations_WR[pose], rng, &points_R);
    benchmark::DoNotOptimize(points_R.data());
    pose = (pose + 1) % positions_W.size();
  }
  state.SetLabel(std::string(closed.generator) +
                 (culling.max_balls == 1 ? " bounding sphere" : ""));
  const double rays = static_cast<double>(sensor.ray_directions_R().size());
  state.counters["rays"] = benchmark::Counter(rays * static_cast<double>(state.iterations()),
                                              benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RangeSensorScanClosedScene)
    ->ArgsProduct({{0, 1, 2}, {1, RayCulling{}.max_balls}})
    ->Unit(benchmark::kMicrosecond);

// Baseline: every ray through btCollisionWorld::rayTest with a closest-hit callback.
void BM_PlainBulletRayTest(benchmark::State& state) {
  BulletWorld world(BenchScene());
  RangeSensor sensor(world, SensorSpec{});  // only for its ray directions
  const double range_m = sensor.spec().range_m;
  std::vector<btVector3> ends_W;
  for (const Eigen::Vector3d& d_R : sensor.ray_directions_R()) {
    const Eigen::Vector3d end_W = range_m * (kR_WR * d_R);
    ends_W.emplace_back(end_W.x(), end_W.y(), end_W.z());
  }
  const btVector3 from(0.0, 0.0, 0.0);
  std::vector<Eigen::Vector3d> points_R;
  points_R.reserve(ends_W.size());
  for (auto _ : state) {
    points_R.clear();
    for (size_t k = 0; k < ends_W.size(); ++k) {
      btCollisionWorld::ClosestRayResultCallback callback(from, ends_W[k]);
      world.world().rayTest(from, ends_W[k], callback);
      if (callback.hasHit()) {
        points_R.push_back(callback.m_closestHitFraction * range_m * sensor.ray_directions_R()[k]);
      }
    }
    benchmark::DoNotOptimize(points_R.data());
  }
  state.counters["rays"] = benchmark::Counter(
      static_cast<double>(ends_W.size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["hits_per_scan"] = static_cast<double>(points_R.size());
}
BENCHMARK(BM_PlainBulletRayTest)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace oabench

BENCHMARK_MAIN();
