#include "environments/range_sensor.h"

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "algorithms/input_error.h"
#include "environments/bullet_world.h"
#include "environments/random_draws.h"
#include "environments/scene.h"
#include "environments/scene_source.h"

namespace oabench {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

Obstacle Box(const Eigen::Vector3d& size_m, const Eigen::Isometry3d& X_WB) {
  Obstacle obstacle;
  obstacle.shape = BoxShape{size_m};
  obstacle.X_WB = X_WB;
  return obstacle;
}

Eigen::Isometry3d At(const Eigen::Vector3d& p_W,
                     const Eigen::Matrix3d& R_WB = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_WB;
  X.translation() = p_W;
  return X;
}

Eigen::Matrix3d RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  const Eigen::Vector4d c = DrawLastFirst<4>([&](int) { return normal(rng); });
  Eigen::Quaterniond q(c[0], c[1], c[2], c[3]);
  return q.normalized().toRotationMatrix();
}

// Index of the ray at grid azimuth i, elevation j for the full 3 deg sphere.
int RayIndex(int i, int j) { return i * 61 + j; }

// The reference: plain btCollisionWorld::rayTest along one ray.
double BulletRange(const btCollisionWorld& world, const Eigen::Vector3d& from_W,
                   const Eigen::Vector3d& direction_W, double range_m) {
  const btVector3 from(from_W.x(), from_W.y(), from_W.z());
  const Eigen::Vector3d end_W = from_W + range_m * direction_W;
  const btVector3 to(end_W.x(), end_W.y(), end_W.z());
  btCollisionWorld::ClosestRayResultCallback callback(from, to);
  world.rayTest(from, to, callback);
  return callback.hasHit() ? callback.m_closestHitFraction * range_m : kInfinity;
}

// A closed octahedron of "radius" r (body frame), as a mesh the loader could have produced.
MeshShape Octahedron(double r) {
  MeshShape mesh;
  mesh.file = "octahedron (in code)";
  mesh.vertices_B = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
  mesh.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                    {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return mesh;
}

// Zero exactly on the obstacle's surface; elsewhere its magnitude is at most the distance to it.
double SurfaceResidual(const Obstacle& obstacle, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d q = obstacle.X_WB.inverse() * p_W;
  if (const auto* box = std::get_if<BoxShape>(&obstacle.shape)) {
    return (q.cwiseAbs() - 0.5 * box->size_m).maxCoeff();
  }
  if (const auto* sphere = std::get_if<SphereShape>(&obstacle.shape)) {
    return q.norm() - sphere->radius_m;
  }
  if (const auto* cylinder = std::get_if<CylinderShape>(&obstacle.shape)) {
    return std::max(std::hypot(q.x(), q.y()) - cylinder->radius_m,
                    std::abs(q.z()) - 0.5 * cylinder->height_m);
  }
  if (const auto* points = std::get_if<PointsShape>(&obstacle.shape)) {
    double nearest = kInfinity;
    for (const Eigen::Vector3d& c : points->points_W) {
      nearest = std::min(nearest, (p_W - c).norm() - kPointObstacleRadius_m);
    }
    return nearest;
  }
  // RandomScene's meshes are octahedra |x| + |y| + |z| <= r.
  const auto& mesh = std::get<MeshShape>(obstacle.shape);
  return (q.lpNorm<1>() - mesh.vertices_B[0].x()) / std::sqrt(3.0);
}

// Random obstacles of every kind in a 20 m cube around the origin (where the robot stands), none
// within 2 cm of it; some come close enough that the robot is inside their bounding spheres.
Scene RandomScene(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> size(0.1, 2.5);
  std::uniform_int_distribution<int> kind(0, 4);
  Scene scene;
  scene.name = "random";
  while (static_cast<int>(scene.obstacles.size()) < count) {
    Obstacle obstacle;
    // One in ten within 1.5 m of the robot, to test near geometry.
    const double spread = scene.obstacles.size() % 10 == 0 ? 0.15 : 1.0;
    const Eigen::Vector3d center_W =
        spread * DrawLastFirst<3>([&](int) { return coordinate(rng); });
    obstacle.X_WB = At(center_W, RandomRotation(rng));
    switch (kind(rng)) {
      case 0: {
        const Eigen::Vector3d edges = DrawLastFirst<3>([&](int) { return size(rng); });
        obstacle.shape = BoxShape{edges};
        break;
      }
      case 1: {
        const double radius_m = 0.5 * size(rng);
        obstacle.shape = SphereShape{radius_m};
        break;
      }
      case 2: {
        const double radius_m = 0.5 * size(rng), height_m = size(rng);
        obstacle.shape = CylinderShape{radius_m, height_m};
        break;
      }
      case 3: {
        const double r = size(rng);
        obstacle.shape = Octahedron(r);
        break;
      }
      default: {
        PointsShape points;
        for (int p = 0; p < 50; ++p) {
          points.points_W.push_back(
              center_W + 0.5 * DrawLastFirst<3>([&](int) { return coordinate(rng) / 10.0; }));
        }
        obstacle.shape = points;
        obstacle.X_WB = Eigen::Isometry3d::Identity();
        break;
      }
    }
    if (SurfaceResidual(obstacle, Eigen::Vector3d::Zero()) > 0.02) {
      scene.obstacles.push_back(obstacle);
    }
  }
  return scene;
}

TEST(RangeSensorTest, RayAgainstBoxAtKnownDistance) {
  Scene scene;
  const Eigen::Vector3d robot_W(1.0, 2.0, 3.0);
  scene.obstacles.push_back(Box({1.0, 1.0, 1.0}, At(robot_W + Eigen::Vector3d(5.0, 0, 0))));
  BulletWorld world(scene);
  RangeSensor sensor(world, SensorSpec{});
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  sensor.Scan(robot_W, Eigen::Matrix3d::Identity(), rng, &points_R);
  // Azimuth row 60 is theta = 0, elevation column 30 is psi = 0: straight ahead.
  const int ahead = RayIndex(60, 30);
  EXPECT_NEAR(sensor.ray_directions_R()[ahead].x(), 1.0, 1e-15);
  EXPECT_NEAR(sensor.last_ranges_m()[ahead], 4.5, 1e-6);
  bool found = false;
  for (const Eigen::Vector3d& p : points_R) {
    if ((p - Eigen::Vector3d(4.5, 0, 0)).norm() < 1e-6) found = true;
  }
  EXPECT_TRUE(found);
  // The ray behind sees nothing.
  EXPECT_EQ(sensor.last_ranges_m()[RayIndex(0, 30)], kInfinity);
}

TEST(RangeSensorTest, RayAgainstMeshAtKnownDistance) {
  Scene scene;
  Obstacle mesh;
  mesh.shape = Octahedron(1.0);
  mesh.X_WB = At({0, 0, -4.0});  // its top vertex at z = -3
  scene.obstacles.push_back(mesh);
  BulletWorld world(scene);
  RangeSensor sensor(world, SensorSpec{});
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  sensor.Scan(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), rng, &points_R);
  // Column 60 is psi = -pi/2 (straight down): all 120 azimuths of that pole hit the vertex.
  for (int i = 0; i < 120; ++i) EXPECT_NEAR(sensor.last_ranges_m()[RayIndex(i, 60)], 3.0, 1e-6);
}

TEST(RangeSensorTest, NoHitsBeyondRange) {
  Scene scene;
  scene.obstacles.push_back(Box({1.0, 1.0, 1.0}, At({15.0, 0, 0})));   // wholly beyond
  scene.obstacles.push_back(Box({40.0, 40.0, 1.0}, At({0, 0, 9.0})));  // straddles 10 m
  BulletWorld world(scene);
  SensorSpec spec;
  spec.range_m = 10.0;
  RangeSensor sensor(world, spec);
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  sensor.Scan(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), rng, &points_R);
  ASSERT_FALSE(points_R.empty());
  for (const Eigen::Vector3d& p : points_R) {
    EXPECT_LT(p.norm(), 10.0);
    EXPECT_NEAR(p.z(), 8.5, 1e-9);  // all from the slab's lower face, none from the far box
  }
  // Rays closer than 31.8 deg to the vertical reach the slab within range, the others do not.
  for (size_t k = 0; k < sensor.ray_directions_R().size(); ++k) {
    const double z = sensor.ray_directions_R()[k].z();
    if (z > 8.5 / 10.0 + 1e-9) {
      EXPECT_NEAR(sensor.last_ranges_m()[k], 8.5 / z, 1e-9);
    } else if (z < 8.5 / 10.0 - 1e-9) {
      EXPECT_EQ(sensor.last_ranges_m()[k], kInfinity);
    }
  }
}

TEST(RangeSensorTest, ThesisGridHas7320RaysInRowMajorOrder) {
  Scene scene;
  BulletWorld world(scene);
  RangeSensor sensor(world, SensorSpec{});
  ASSERT_EQ(sensor.ray_directions_R().size(), 7320u);
  EXPECT_EQ(sensor.azimuth_count(), 120);
  EXPECT_EQ(sensor.elevation_count(), 61);
  const double step = 3.0 * kPi / 180.0;
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double theta = kPi - i * step, psi = kPi / 2 - j * step;
      const Eigen::Vector3d expected(std::cos(psi) * std::cos(theta),
                                     std::cos(psi) * std::sin(theta), std::sin(psi));
      EXPECT_LT((sensor.ray_directions_R()[RayIndex(i, j)] - expected).norm(), 1e-12)
          << "i " << i << " j " << j;
    }
  }
  // The first ray points up, the last down; the first row is the one behind the robot.
  EXPECT_NEAR(sensor.ray_directions_R().front().z(), 1.0, 1e-12);
  EXPECT_NEAR(sensor.ray_directions_R().back().z(), -1.0, 1e-12);
  EXPECT_NEAR(sensor.ray_directions_R()[RayIndex(0, 30)].x(), -1.0, 1e-12);
}

// 7 deg divides neither 360 nor 180: round(360/7) = 51 azimuths down to -170 deg, and of
// round(180/7) + 1 = 27 elevations the last (-92 deg) would pass the pole and is dropped.
TEST(RangeSensorTest, StepThatDividesNothingKeepsTheGridOnTheSphere) {
  Scene scene;
  BulletWorld world(scene);
  SensorSpec spec;
  spec.resolution_deg = 7.0;
  RangeSensor sensor(world, spec);
  EXPECT_EQ(sensor.azimuth_count(), 51);
  EXPECT_EQ(sensor.elevation_count(), 26);
  const Eigen::Vector3d& last = sensor.ray_directions_R().back();  // theta -170, psi -85 deg
  EXPECT_NEAR(std::atan2(last.y(), last.x()), -170.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(std::asin(last.z()), -85.0 * kPi / 180.0, 1e-12);
}

TEST(RangeSensorTest, FieldsOfViewRestrictRays) {
  Scene scene;
  scene.obstacles.push_back(Box({1.0, 1.0, 1.0}, At({-3.0, 0, 0})));  // behind
  scene.obstacles.push_back(Box({1.0, 1.0, 1.0}, At({3.0, 0, 0})));   // ahead
  BulletWorld world(scene);
  SensorSpec spec;
  spec.azimuth_fov_deg = 90.0;
  spec.elevation_fov_deg = 30.0;
  RangeSensor sensor(world, spec);
  EXPECT_EQ(sensor.azimuth_count(), 31);    // theta = 45, 42, ..., -45 deg
  EXPECT_EQ(sensor.elevation_count(), 11);  // psi = 15, ..., -15 deg
  ASSERT_EQ(sensor.ray_directions_R().size(), 31u * 11u);
  for (const Eigen::Vector3d& d : sensor.ray_directions_R()) {
    EXPECT_LE(std::abs(std::atan2(d.y(), d.x())), 45.0 * kPi / 180.0 + 1e-9);
    EXPECT_LE(std::abs(std::asin(d.z())), 15.0 * kPi / 180.0 + 1e-9);
  }
  // Row-major within the field of view: the first ray is at theta 45, psi 15 deg.
  EXPECT_NEAR(std::atan2(sensor.ray_directions_R()[0].y(), sensor.ray_directions_R()[0].x()),
              kPi / 4, 1e-12);
  EXPECT_NEAR(std::asin(sensor.ray_directions_R()[0].z()), kPi / 12, 1e-12);
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  sensor.Scan(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), rng, &points_R);
  ASSERT_FALSE(points_R.empty());
  for (const Eigen::Vector3d& p : points_R) EXPECT_GT(p.x(), 0.0);  // the box behind is unseen
}

TEST(RangeSensorTest, RejectsBadSpecsNamingTheKey) {
  Scene scene;
  BulletWorld world(scene);
  auto message = [&](auto change) {
    SensorSpec spec;
    change(spec);
    try {
      RangeSensor sensor(world, spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([](SensorSpec& s) { s.resolution_deg = -1; }),
            "sensor.resolution_deg: expected a number in [0.1, 90], got -1");
  EXPECT_NE(
      message([](SensorSpec& s) { s.resolution_deg = std::nan(""); }).find("sensor.resolution_deg"),
      std::string::npos);
  EXPECT_NE(message([](SensorSpec& s) { s.range_m = 0; }).find("sensor.range:"), std::string::npos);
  EXPECT_NE(message([](SensorSpec& s) { s.azimuth_fov_deg = 400; }).find("sensor.azimuth_fov_deg"),
            std::string::npos);
  EXPECT_NE(
      message([](SensorSpec& s) { s.elevation_fov_deg = -5; }).find("sensor.elevation_fov_deg"),
      std::string::npos);
  EXPECT_NE(message([](SensorSpec& s) { s.noise_stddev_m = -0.1; }).find("sensor.noise_stddev:"),
            std::string::npos);
  EXPECT_NE(message([](SensorSpec& s) { s.dropout_probability = 1.5; }).find("sensor.dropout:"),
            std::string::npos);
  // A 7 deg grid has no ray at psi = 0, so a zero elevation field of view holds none.
  EXPECT_NE(message([](SensorSpec& s) {
              s.resolution_deg = 7;
              s.elevation_fov_deg = 0;
            }).find("hold no ray"),
            std::string::npos);
  EXPECT_EQ(message([](SensorSpec& s) { s.elevation_fov_deg = 0; }), "no error");  // 2D scanner
}

// A wall ahead (x = 4.5) that about a third of the rays hit within range.
Scene WallAhead() {
  Scene scene;
  scene.obstacles.push_back(Box({1.0, 100.0, 100.0}, At({5.0, 0, 0})));
  return scene;
}

TEST(RangeSensorTest, NoiseHasTheConfiguredSpread) {
  const Scene scene = WallAhead();
  BulletWorld world(scene);
  SensorSpec spec;
  spec.noise_stddev_m = 0.05;
  RangeSensor sensor(world, spec);
  std::mt19937_64 rng(42);
  std::vector<Eigen::Vector3d> points_R;
  double sum = 0.0, sum_squares = 0.0;
  int samples = 0;
  for (int scan = 0; scan < 10; ++scan) {
    sensor.Scan(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), rng, &points_R);
    size_t next = 0;  // without dropout, hit rays and points correspond in order
    for (size_t k = 0; k < sensor.last_ranges_m().size(); ++k) {
      const double truth = sensor.last_ranges_m()[k];
      if (truth == kInfinity) continue;
      ASSERT_LT(next, points_R.size());
      const Eigen::Vector3d& p = points_R[next++];
      EXPECT_LT((p.normalized() - sensor.ray_directions_R()[k]).norm(), 1e-9);
      const double error = p.norm() - truth;
      sum += error;
      sum_squares += error * error;
      ++samples;
    }
    EXPECT_EQ(next, points_R.size());
  }
  ASSERT_GT(samples, 10000);
  const double mean = sum / samples;
  const double stddev = std::sqrt(sum_squares / samples - mean * mean);
  EXPECT_NEAR(stddev, 0.05, 0.05 * 0.03);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.05 / std::sqrt(samples));
}

TEST(RangeSensorTest, DropoutRemovesTheConfiguredFraction) {
  const Scene scene = WallAhead();
  BulletWorld world(scene);
  SensorSpec spec;
  spec.dropout_probability = 0.3;
  RangeSensor sensor(world, spec);
  std::mt19937_64 rng(7);
  std::vector<Eigen::Vector3d> points_R;
  int hits = 0, kept = 0;
  for (int scan = 0; scan < 10; ++scan) {
    sensor.Scan(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), rng, &points_R);
    for (double r : sensor.last_ranges_m()) hits += r < kInfinity;
    kept += static_cast<int>(points_R.size());
  }
  ASSERT_GT(hits, 10000);
  EXPECT_NEAR(1.0 - static_cast<double>(kept) / hits, 0.3, 0.015);
}

TEST(RangeSensorTest, SameSeedGivesTheSameScan) {
  std::mt19937_64 scene_rng(3);
  const Scene scene = RandomScene(scene_rng, 60);
  BulletWorld world(scene);
  SensorSpec spec;
  spec.noise_stddev_m = 0.02;
  spec.dropout_probability = 0.1;
  RangeSensor first(world, spec), second(world, spec);
  const Eigen::Vector3d position_W(0.0, 0.0, 0.0);
  const Eigen::Matrix3d R_WR = RandomRotation(scene_rng);
  std::vector<Eigen::Vector3d> a, b, c;
  std::mt19937_64 rng_a(11), rng_b(11), rng_c(12);
  first.Scan(position_W, R_WR, rng_a, &a);
  second.Scan(position_W, R_WR, rng_b, &b);
  second.Scan(position_W, R_WR, rng_c, &c);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// A box as the 12 triangles of its faces: Bullet's ray-triangle test is exact in the range, so
// this is the reference for boxes that Bullet's iterative convex cast is not.
MeshShape BoxMesh(const Eigen::Vector3d& size_m) {
  MeshShape mesh;
  mesh.file = "box (in code)";
  const Eigen::Vector3d h = 0.5 * size_m;
  for (int c = 0; c < 8; ++c) {
    mesh.vertices_B.emplace_back(c & 1 ? h.x() : -h.x(), c & 2 ? h.y() : -h.y(),
                                 c & 4 ? h.z() : -h.z());
  }
  mesh.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                    {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  return mesh;
}

enum class Kinds { kAll, kMeshes, kSolids };

double NearestSurface(const Scene& scene, const Eigen::Vector3d& p_W, Kinds kinds = Kinds::kAll) {
  double nearest = kInfinity;
  for (const Obstacle& obstacle : scene.obstacles) {
    const bool mesh = std::holds_alternative<MeshShape>(obstacle.shape);
    if ((kinds == Kinds::kMeshes && !mesh) || (kinds == Kinds::kSolids && mesh)) continue;
    nearest = std::min(nearest, std::abs(SurfaceResidual(obstacle, p_W)));
  }
  return nearest;
}

// A hit of the fast path: on a closed-form solid's surface to rounding, or on a mesh as Bullet's
// ray-triangle test sees it (up to its edge tolerance).
bool OnSomeSurface(const Scene& scene, const Eigen::Vector3d& p_W) {
  return NearestSurface(scene, p_W, Kinds::kSolids) < 1e-9 ||
         NearestSurface(scene, p_W, Kinds::kMeshes) < 1e-3;
}

// The fast path against Bullet's exact ray-triangle test, ray by ray: random boxes and meshes seen
// from random poses, the reference world holding every box as its 12 triangles. Bullet widens
// each triangle by 1e-4 of its height (btTriangleRaycastCallback's edge tolerance), so a ray
// grazing an edge may hit there in Bullet and pass by in the exact solid; only such rays, whose
// Bullet point lies just outside every solid, may differ.
TEST(RangeSensorTest, FastPathEqualsBulletTriangleRayTestOnBoxesAndMeshes) {
  int hits = 0, edge_grazes = 0;
  for (int seed = 0; seed < 8; ++seed) {
    std::mt19937_64 rng(200 + seed);
    Scene scene = RandomScene(rng, 150);
    std::erase_if(scene.obstacles, [](const Obstacle& o) {
      return !std::holds_alternative<BoxShape>(o.shape) &&
             !std::holds_alternative<MeshShape>(o.shape);
    });
    // Every other box unrotated (those take the sensor's shared-direction path), unless that
    // would put the robot inside it (the reference's triangles would be seen from inside).
    for (size_t i = 0; i < scene.obstacles.size(); i += 2) {
      Obstacle& o = scene.obstacles[i];
      const auto* box = std::get_if<BoxShape>(&o.shape);
      if (box && (o.X_WB.translation().cwiseAbs() - 0.5 * box->size_m).maxCoeff() > 0.0) {
        o.X_WB.linear().setIdentity();
      }
    }
    Scene reference = scene;
    for (Obstacle& o : reference.obstacles) {
      if (const auto* box = std::get_if<BoxShape>(&o.shape)) o.shape = BoxMesh(box->size_m);
    }
    BulletWorld world(scene), reference_world(reference);
    RangeSensor sensor(world, SensorSpec{});
    const Eigen::Matrix3d R_WR = RandomRotation(rng);
    const Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> points_R;
    sensor.Scan(position_W, R_WR, rng, &points_R);
    for (size_t k = 0; k < sensor.ray_directions_R().size(); ++k) {
      const Eigen::Vector3d d_W = R_WR * sensor.ray_directions_R()[k];
      const double expected = BulletRange(reference_world.world(), position_W, d_W, 10.0);
      const double actual = sensor.last_ranges_m()[k];
      if (actual < kInfinity) {
        ++hits;
        ASSERT_TRUE(OnSomeSurface(scene, position_W + actual * d_W)) << "ray " << k;
      }
      if (expected == actual || std::abs(expected - actual) <= 1e-6) continue;
      // Bullet nearer, at a point just outside every solid: an edge graze.
      const Eigen::Vector3d bullet_W = position_W + expected * d_W;
      ASSERT_LT(expected, actual) << "seed " << seed << " ray " << k;
      ASSERT_LT(NearestSurface(scene, bullet_W), 1e-3) << "seed " << seed << " ray " << k;
      for (const Obstacle& o : scene.obstacles) ASSERT_GT(SurfaceResidual(o, bullet_W), 0.0);
      ++edge_grazes;
    }
  }
  EXPECT_GT(hits, 10000);
  EXPECT_LE(edge_grazes, hits / 1000);
  RecordProperty("hits", hits);
  RecordProperty("edge_grazes", edge_grazes);
}

// The fast path against plain btCollisionWorld::rayTest on the very same world, ray by ray, on
// random scenes of every kind (spheres, boxes, cylinders, meshes, point clouds). Bullet casts rays
// on convex shapes iteratively (btSubsimplexConvexCast), which stops short of a curved surface by
// up to about 2e-4 m and now and then reports a hit on a box face's plane outside the face; the
// fast path solves them in closed form. So: every fast hit lies on an obstacle surface (to 1e-9 m
// for a solid),
// the ranges agree within Bullet's 1e-3 m, and any larger difference is a Bullet point that lies
// on no surface.
TEST(RangeSensorTest, FastPathAgreesWithPlainBulletRayTest) {
  // The thesis grid, and coarse and fine grids whose steps do not divide 360 deg, with fields of
  // view and ranges of their own.
  std::vector<SensorSpec> specs(3);
  specs[1].resolution_deg = 7.0;
  specs[1].azimuth_fov_deg = 200.0;
  specs[1].elevation_fov_deg = 100.0;
  specs[1].range_m = 6.0;
  specs[2].resolution_deg = 1.3;
  specs[2].azimuth_fov_deg = 90.0;
  specs[2].elevation_fov_deg = 60.0;
  specs[2].range_m = 14.0;
  int hits = 0, bullet_false_hits = 0;
  double worst_m = 0.0;
  for (int seed = 0; seed < 6; ++seed) {
    std::mt19937_64 rng(100 + seed);
    const Scene scene = RandomScene(rng, 120);
    BulletWorld world(scene);
    const SensorSpec& spec = specs[seed % specs.size()];
    RangeSensor sensor(world, spec);
    const Eigen::Matrix3d R_WR = RandomRotation(rng);
    const Eigen::Vector3d position_W(0.0, 0.0, 0.0);
    std::vector<Eigen::Vector3d> points_R;
    sensor.Scan(position_W, R_WR, rng, &points_R);
    for (size_t k = 0; k < sensor.ray_directions_R().size(); ++k) {
      const Eigen::Vector3d d_W = R_WR * sensor.ray_directions_R()[k];
      const double expected = BulletRange(world.world(), position_W, d_W, spec.range_m);
      const double actual = sensor.last_ranges_m()[k];
      if (actual < kInfinity) {
        ++hits;
        ASSERT_TRUE(OnSomeSurface(scene, position_W + actual * d_W)) << "ray " << k;
      }
      if (expected == actual) continue;
      if (std::abs(expected - actual) <= 1e-3) {
        worst_m = std::max(worst_m, std::abs(expected - actual));
        continue;
      }
      ASSERT_LT(expected, actual) << "seed " << seed << " ray " << k;
      ASSERT_GT(NearestSurface(scene, position_W + expected * d_W), 1e-6)
          << "seed " << seed << " ray " << k;
      ++bullet_false_hits;
    }
  }
  EXPECT_GT(hits, 5000);
  EXPECT_LE(bullet_false_hits, hits / 200);
  RecordProperty("worst_difference_m", std::to_string(worst_m));
  RecordProperty("hits", hits);
  RecordProperty("bullet_false_hits", bullet_false_hits);
}

// From inside a convex obstacle a Bullet ray sees nothing of it; the sensor does the same, and
// still sees what lies beyond.
TEST(RangeSensorTest, FromInsideAConvexObstacleOnlyWhatLiesBeyondIsSeen) {
  Scene scene;
  Obstacle sphere;
  sphere.shape = SphereShape{1.0};
  scene.obstacles.push_back(sphere);
  Obstacle cylinder;
  cylinder.shape = CylinderShape{1.5, 1.0};
  scene.obstacles.push_back(cylinder);
  scene.obstacles.push_back(Box({0.5, 0.5, 0.5}, At({0.1, 0, 0})));
  scene.obstacles.push_back(Box({1.0, 1.0, 1.0}, At({5.0, 0, 0})));
  BulletWorld world(scene);
  RangeSensor sensor(world, SensorSpec{});
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  sensor.Scan(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), rng, &points_R);
  ASSERT_FALSE(points_R.empty());
  for (size_t k = 0; k < sensor.ray_directions_R().size(); ++k) {
    const Eigen::Vector3d& d = sensor.ray_directions_R()[k];
    const double expected = BulletRange(world.world(), Eigen::Vector3d::Zero(), d, 10.0);
    EXPECT_EQ(expected == kInfinity, sensor.last_ranges_m()[k] == kInfinity) << "ray " << k;
    if (sensor.last_ranges_m()[k] < kInfinity) {
      EXPECT_NEAR(sensor.last_ranges_m()[k] * d.x(), 4.5, 1e-9);  // only the far box
    }
  }
}

// Shapes BulletWorld never builds (a capsule; a cylinder whose margin rounds its rims) have no
// closed form here and go through btCollisionWorld::rayTestSingle: the very numbers of rayTest.
TEST(RangeSensorTest, OtherBulletShapesGoThroughBulletItself) {
  Scene scene;
  scene.obstacles.push_back(Box({1.0, 1.0, 1.0}, At({0, 4.0, 0})));
  BulletWorld world(scene);
  btCapsuleShapeZ capsule(0.5, 1.0);
  btCylinderShapeZ rounded_cylinder(btVector3(0.8, 0.8, 0.5));  // default margin 0.04
  btCollisionObject capsule_object, cylinder_object;
  capsule_object.setCollisionShape(&capsule);
  capsule_object.setWorldTransform(btTransform(btQuaternion(0.3, 0.2, 0.1), btVector3(3, 0, 0)));
  cylinder_object.setCollisionShape(&rounded_cylinder);
  cylinder_object.setWorldTransform(btTransform(btQuaternion(0, 0, 0, 1), btVector3(0, 0, -3)));
  world.world().addCollisionObject(&capsule_object);
  world.world().addCollisionObject(&cylinder_object);
  RangeSensor sensor(world, SensorSpec{});
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  sensor.Scan(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), rng, &points_R);
  int hits = 0;
  for (size_t k = 0; k < sensor.ray_directions_R().size(); ++k) {
    const double expected =
        BulletRange(world.world(), Eigen::Vector3d::Zero(), sensor.ray_directions_R()[k], 10.0);
    const double actual = sensor.last_ranges_m()[k];
    hits += actual < kInfinity;
    // Box hits are closed form and may differ from Bullet's convex cast by its tolerance.
    if (expected == kInfinity) {
      EXPECT_EQ(actual, kInfinity) << "ray " << k;
    } else {
      EXPECT_NEAR(actual, expected, sensor.ray_directions_R()[k].y() > 0.5 ? 1e-3 : 1e-12)
          << "ray " << k;
    }
  }
  EXPECT_GT(hits, 500);
  world.world().removeCollisionObject(&capsule_object);
  world.world().removeCollisionObject(&cylinder_object);
}

// The culling cover (RayCulling) only decides which rays are tested against which solid, so any
// cover gives the same ranges, bit for bit, as the bounding sphere alone (max_balls = 1): here in
// the closed generated scenes (floor, ceiling and walls as thin slabs, leaning tree trunks 3.6 m
// long, boxes, pillars), from random poses inside them, some of them a few centimetres from a
// wall, and with the default cover and a much finer one.
TEST(RangeSensorTest, CullingCoversGiveTheSameRangesAsTheBoundingSphere) {
  const RayCulling bounding_sphere{1};
  const RayCulling fine{200};
  int hits = 0;
  for (const char* source :
       {"gen:forest:seed=1:length=7,width=5,height=3", "gen:room:seed=2:length=7,width=5,boxes=10",
        "gen:pillar_maze:seed=3:rows=3,columns=3,cell=1.8"}) {
    const Scene scene = BuildScene(ParseSceneSource(source));
    BulletWorld world(scene);
    RangeSensor reference(world, SensorSpec{}, bounding_sphere);
    RangeSensor culled(world, SensorSpec{});
    RangeSensor finely_culled(world, SensorSpec{}, fine);
    std::mt19937_64 rng(7);
    std::vector<Eigen::Vector3d> points_R;
    const Eigen::Vector3d lo = scene.bounds_W.min(), hi = scene.bounds_W.max();
    for (int pose = 0; pose < 30; ++pose) {
      Eigen::Vector3d p_W = DrawLastFirst<3>([&](int i) { return Uniform(rng, lo[i], hi[i]); });
      if (pose % 3 == 0) p_W.z() = lo.z() + 0.03;  // just above the floor
      if (pose % 5 == 0) p_W.y() = hi.y() - 0.03;  // just beside a side wall
      const Eigen::Matrix3d R_WR = RandomRotation(rng);
      reference.Scan(p_W, R_WR, rng, &points_R);
      culled.Scan(p_W, R_WR, rng, &points_R);
      finely_culled.Scan(p_W, R_WR, rng, &points_R);
      hits += static_cast<int>(points_R.size());
      ASSERT_EQ(culled.last_ranges_m(), reference.last_ranges_m()) << source << " pose " << pose;
      ASSERT_EQ(finely_culled.last_ranges_m(), reference.last_ranges_m())
          << source << " pose " << pose;
    }
  }
  EXPECT_GT(hits, 3 * 30 * 7000);  // closed scenes: nearly every ray hits
}

TEST(RangeSensorTest, RejectsACullingWithoutBalls) {
  Scene scene;
  BulletWorld world(scene);
  EXPECT_THROW(RangeSensor(world, SensorSpec{}, RayCulling{0}), std::invalid_argument);
}

TEST(RangeSensorTest, PointsAreInTheRobotFrame) {
  Scene scene;
  scene.obstacles.push_back(Box({1.0, 1.0, 1.0}, At({5.0, 0, 0})));
  BulletWorld world(scene);
  RangeSensor sensor(world, SensorSpec{});
  std::mt19937_64 rng(1);
  std::vector<Eigen::Vector3d> points_R;
  // Turned 90 deg left, the robot sees the box on its right (-y).
  const Eigen::Matrix3d yaw_left = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).matrix();
  sensor.Scan(Eigen::Vector3d::Zero(), yaw_left, rng, &points_R);
  // Azimuth row 90 is theta = -90 deg.
  EXPECT_NEAR(sensor.last_ranges_m()[RayIndex(90, 30)], 4.5, 1e-6);
  bool found = false;
  for (const Eigen::Vector3d& p : points_R) {
    if ((p - Eigen::Vector3d(0, -4.5, 0)).norm() < 1e-6) found = true;
  }
  EXPECT_TRUE(found);
  // Under any rotation and position, every point maps back onto the box's surface.
  const Eigen::Matrix3d R_WR = RandomRotation(rng);
  const Eigen::Vector3d position_W(0.5, -1.0, 0.7);
  sensor.Scan(position_W, R_WR, rng, &points_R);
  ASSERT_FALSE(points_R.empty());
  for (const Eigen::Vector3d& p_R : points_R) {
    const Eigen::Vector3d p_B = R_WR * p_R + position_W - Eigen::Vector3d(5.0, 0, 0);
    EXPECT_NEAR(p_B.cwiseAbs().maxCoeff(), 0.5, 1e-9);
  }
}

}  // namespace
}  // namespace oabench
