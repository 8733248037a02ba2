#include "environments/generators/u_trap_generator.h"

#include <cmath>
#include <numbers>
#include <random>

#include "algorithms/input_error.h"
#include "environments/generators/generator_support.h"
#include "environments/rotation_from_to.h"

namespace oabench::generators {

ParameterTable UTrapParameters::Describe() {
  ParameterTable table;
  table.Real("width", &width_m, 1, 20, "m; inner span between the arms")
      .Real("span", &span_m, 0.5, 20, "m; extent of the walls in the other side direction")
      .Real("depth", &depth_m, 0.5, 20, "m; arm length from the mouth to the base")
      .Real("base_distance", &base_distance_m, 2, 50, "m; from the start to the base")
      .Real("goal_behind", &goal_behind_m, 0.8, 20, "m; from the base to the goal")
      .Real("wall", &wall_m, 0.02, 1, "m; wall thickness")
      .Flag("cup", &cup, "1: add the two other side walls (a box open toward the start)")
      .Real("max_tilt", &max_tilt_deg, 0, 90, "deg; largest lean of the trap axis from +x");
  return table;
}

void UTrapParameters::Validate() const {
  CheckParameterRanges(*this, "u_trap");
  if (depth_m > base_distance_m - 1.0) {
    throw InputError("u_trap: parameter 'depth': expected <= base_distance - 1 (" +
                     FormatNumber(base_distance_m - 1.0) + "), got " + FormatNumber(depth_m));
  }
  // The goal keeps R + margin (0.4 m) plus a little from the back of the base.
  if (goal_behind_m < wall_m + 0.45) {
    throw InputError("u_trap: parameter 'goal_behind': expected >= wall + 0.45 (" +
                     FormatNumber(wall_m + 0.45) + "), got " + FormatNumber(goal_behind_m));
  }
}

Scene GenerateUTrap(const UTrapParameters& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  // The trap frame T: e_u along the axis (start to goal), e_v across the arms, e_w the other way.
  const double tilt = Uniform(rng, 0, p.max_tilt_deg * std::numbers::pi / 180);
  const double azimuth = Uniform(rng, 0, 2 * std::numbers::pi);
  const double roll = Uniform(rng, 0, 2 * std::numbers::pi);
  const Eigen::Vector3d e_u(std::cos(tilt), std::sin(tilt) * std::cos(azimuth),
                            std::sin(tilt) * std::sin(azimuth));
  const Eigen::Matrix3d R_WT = Eigen::AngleAxisd(roll, e_u).toRotationMatrix() *
                               RotationFromTo(Eigen::Vector3d::UnitX(), e_u).toRotationMatrix();
  const Eigen::Vector3d start(0, 0, 0);
  const Eigen::Vector3d goal = start + (p.base_distance_m + p.goal_behind_m) * e_u;
  const double reach = std::max({p.width_m, p.span_m, p.depth_m}) + 4.0;
  Eigen::AlignedBox3d bounds(start);
  bounds.extend(goal);
  const Eigen::Vector3d base_W = start + p.base_distance_m * e_u;
  bounds.extend(base_W + Eigen::Vector3d::Constant(reach));
  bounds.extend(base_W - Eigen::Vector3d::Constant(reach));
  bounds.extend(start - Eigen::Vector3d::Constant(2.0));
  bounds.extend(goal + Eigen::Vector3d::Constant(2.0));
  Scene scene = MakeBaseScene(GeneratedName("u_trap", seed), start, goal, bounds);

  const double t = p.wall_m;
  const double outer_v = p.width_m + 2 * t;
  const double outer_w = p.cup > 0.5 ? p.span_m + 2 * t : p.span_m;
  const auto add = [&](const Eigen::Vector3d& center_T, const Eigen::Vector3d& size_T) {
    scene.obstacles.push_back(MakeBox(start + R_WT * center_T, size_T, R_WT));
  };
  const double base_u = p.base_distance_m + t / 2;
  const double arm_u = p.base_distance_m - p.depth_m / 2;
  add({base_u, 0, 0}, {t, outer_v, outer_w});                      // base
  add({arm_u, (p.width_m + t) / 2, 0}, {p.depth_m, t, outer_w});   // arm +v
  add({arm_u, -(p.width_m + t) / 2, 0}, {p.depth_m, t, outer_w});  // arm -v
  if (p.cup > 0.5) {
    add({arm_u, 0, (p.span_m + t) / 2}, {p.depth_m, p.width_m, t});   // lid +w
    add({arm_u, 0, -(p.span_m + t) / 2}, {p.depth_m, p.width_m, t});  // lid -w
  }
  return scene;
}

}  // namespace oabench::generators
