#include "environments/generators/generator_support.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "environments/collision_world.h"

namespace oabench::generators {

Scene MakeBaseScene(std::string name, const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W,
                    const Eigen::AlignedBox3d& bounds_W) {
  Scene scene;
  scene.name = std::move(name);
  scene.robot_radius_m = 0.3;
  scene.control_period_s = 0.25;
  scene.motion.max_speed_mps = 0.3;
  scene.motion.max_turn_rate_radps = 0.7;
  scene.motion.security_distance_m = 0.6;
  scene.start_position_W = start_W;
  scene.goal_position_W = goal_W;
  const Eigen::Vector3d to_goal = goal_W - start_W;
  scene.start_heading_W = to_goal.norm() > 0.0 ? to_goal.normalized() : Eigen::Vector3d::UnitX();
  scene.goal_tolerance_m = scene.robot_radius_m;
  scene.bounds_W = bounds_W;
  scene.time_limit_s = 240.0;
  return scene;
}

Obstacle MakeBox(const Eigen::Vector3d& center_W, const Eigen::Vector3d& size_m,
                 const Eigen::Matrix3d& R_WB) {
  Obstacle obstacle;
  obstacle.shape = BoxShape{size_m};
  obstacle.X_WB.linear() = R_WB;
  obstacle.X_WB.translation() = center_W;
  return obstacle;
}

Obstacle MakeSphere(const Eigen::Vector3d& center_W, double radius_m) {
  Obstacle obstacle;
  obstacle.shape = SphereShape{radius_m};
  obstacle.X_WB.translation() = center_W;
  return obstacle;
}

Obstacle MakeCylinder(const Eigen::Vector3d& center_W, double radius_m, double height_m,
                      const Eigen::Matrix3d& R_WB) {
  Obstacle obstacle;
  obstacle.shape = CylinderShape{radius_m, height_m};
  obstacle.X_WB.linear() = R_WB;
  obstacle.X_WB.translation() = center_W;
  return obstacle;
}

void AddEnclosure(const Enclosure& enclosure, Scene* scene) {
  const Eigen::Vector3d lo = scene->bounds_W.min();
  const Eigen::Vector3d hi = scene->bounds_W.max();
  const Eigen::Vector3d mid = scene->bounds_W.center();
  const Eigen::Vector3d size = scene->bounds_W.sizes();
  const double t = kSlabThickness_m;
  // Slabs overlap at the edges (each is 2 t longer) so no crack is left between them.
  if (enclosure.floor) {
    scene->obstacles.push_back(
        MakeBox({mid.x(), mid.y(), lo.z() - t / 2}, {size.x() + 2 * t, size.y() + 2 * t, t}));
  }
  if (enclosure.ceiling) {
    scene->obstacles.push_back(
        MakeBox({mid.x(), mid.y(), hi.z() + t / 2}, {size.x() + 2 * t, size.y() + 2 * t, t}));
  }
  if (enclosure.sides) {
    const double h = size.z() + 2 * t;
    scene->obstacles.push_back(
        MakeBox({lo.x() - t / 2, mid.y(), mid.z()}, {t, size.y() + 2 * t, h}));
    scene->obstacles.push_back(
        MakeBox({hi.x() + t / 2, mid.y(), mid.z()}, {t, size.y() + 2 * t, h}));
    scene->obstacles.push_back(
        MakeBox({mid.x(), lo.y() - t / 2, mid.z()}, {size.x() + 2 * t, t, h}));
    scene->obstacles.push_back(
        MakeBox({mid.x(), hi.y() + t / 2, mid.z()}, {size.x() + 2 * t, t, h}));
  }
}

Eigen::Matrix3d RandomRotation(std::mt19937_64& rng) {
  // Uniform on SO(3) (Shoemake's method).
  const double u1 = Uniform(rng, 0, 1);
  const double u2 = Uniform(rng, 0, 2 * std::numbers::pi);
  const double u3 = Uniform(rng, 0, 2 * std::numbers::pi);
  const double a = std::sqrt(1 - u1);
  const double b = std::sqrt(u1);
  const Eigen::Quaterniond q(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3),
                             b * std::cos(u3));
  return q.normalized().toRotationMatrix();
}

bool KeepsClearOfStartAndGoal(const Scene& scene, const Eigen::Vector3d& center_W,
                              double bounding_radius_m) {
  const double keep = bounding_radius_m + scene.robot_radius_m + kClearMargin_m;
  return (center_W - scene.start_position_W).norm() > keep &&
         (center_W - scene.goal_position_W).norm() > keep;
}

void CheckGeneratedScene(const Scene& scene) {
  for (const auto& [what, p] :
       {std::pair{"start", scene.start_position_W}, std::pair{"goal", scene.goal_position_W}}) {
    if (!scene.bounds_W.contains(p)) {
      throw std::logic_error(scene.name + ": generated " + what + " outside the bounds");
    }
  }
  const CollisionWorld world(scene);
  const double need = kClearMargin_m - 1e-9;
  for (const auto& [what, p] :
       {std::pair{"start", scene.start_position_W}, std::pair{"goal", scene.goal_position_W}}) {
    if (world.Clearance(p, scene.robot_radius_m) < need) {
      throw std::logic_error(scene.name + ": generated " + what + " too close to an obstacle");
    }
  }
}

std::string GeneratedName(std::string_view generator, std::uint64_t seed) {
  return std::string(generator) + "/seed=" + std::to_string(seed);
}

}  // namespace oabench::generators
