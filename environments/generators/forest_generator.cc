#include "environments/generators/forest_generator.h"

#include <cmath>
#include <numbers>
#include <random>

#include "algorithms/input_error.h"
#include "environments/generators/generator_support.h"
#include "environments/rotation_from_to.h"

namespace oabench::generators {

ParameterTable ForestParameters::Describe() {
  ParameterTable table;
  table.Real("length", &length_m, 4, 100, "m; workspace length along x (start to goal)")
      .Real("width", &width_m, 2, 50, "m; workspace width along y")
      .Real("height", &height_m, 1.5, 20, "m; workspace height (floor to ceiling)")
      .Real("density", &density, 0, 3, "obstacles per square metre of floor")
      .Real("sphere_fraction", &sphere_fraction, 0, 1, "share of obstacles that are spheres")
      .Real("min_radius", &min_radius_m, 0.02, 2, "m; smallest trunk or sphere radius")
      .Real("max_radius", &max_radius_m, 0.02, 2, "m; largest trunk or sphere radius")
      .Real("max_tilt", &max_tilt_deg, 0, 60, "deg; largest lean of a trunk from vertical");
  return table;
}

void ForestParameters::Validate() const {
  CheckParameterRanges(*this, "forest");
  if (min_radius_m > max_radius_m) {
    throw InputError("forest: parameter 'min_radius': expected <= max_radius (" +
                     FormatNumber(max_radius_m) + "), got " + FormatNumber(min_radius_m));
  }
}

Scene GenerateForest(const ForestParameters& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::AlignedBox3d bounds(Eigen::Vector3d(0, -p.width_m / 2, 0),
                                   Eigen::Vector3d(p.length_m, p.width_m / 2, p.height_m));
  Scene scene = MakeBaseScene(GeneratedName("forest", seed), {1, 0, p.height_m / 2},
                              {p.length_m - 1, 0, p.height_m / 2}, bounds);
  AddEnclosure({}, &scene);
  const int count = static_cast<int>(std::lround(p.density * p.length_m * p.width_m));
  // Trunks are long enough to reach through floor and ceiling whatever their tilt.
  const double tilt_max = p.max_tilt_deg * std::numbers::pi / 180;
  const double trunk_length = p.height_m / std::cos(tilt_max) + 2 * p.max_radius_m + 0.2;
  const Eigen::Vector3d lo_m(0, -p.width_m / 2, 0), hi_m(p.length_m, p.width_m / 2, p.height_m);
  for (int placed = 0, tries = 0; placed < count && tries < 100 * (count + 1); ++tries) {
    const bool sphere = Uniform(rng, 0, 1) < p.sphere_fraction;
    const double radius = Uniform(rng, p.min_radius_m, p.max_radius_m);
    const Eigen::Vector3d c =
        DrawLastFirst<3>([&](int i) { return Uniform(rng, lo_m[i], hi_m[i]); });
    if (sphere) {
      if (!KeepsClearOfStartAndGoal(scene, c, radius)) continue;
      scene.obstacles.push_back(MakeSphere(c, radius));
    } else {
      const double tilt = Uniform(rng, 0, tilt_max);
      const double azimuth = Uniform(rng, 0, 2 * std::numbers::pi);
      const Eigen::Vector3d axis(std::sin(tilt) * std::cos(azimuth),
                                 std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
      const Eigen::Vector3d base(c.x(), c.y(), p.height_m / 2);
      // Keep-out from the trunk's axis line, not its centre: the trunk is long.
      bool clear = true;
      for (const Eigen::Vector3d& q : {scene.start_position_W, scene.goal_position_W}) {
        const Eigen::Vector3d d = q - base;
        const double off_axis = (d - d.dot(axis) * axis).norm();
        if (off_axis < radius + scene.robot_radius_m + kClearMargin_m) clear = false;
      }
      if (!clear) continue;
      const Eigen::Matrix3d R = RotationFromTo(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
      scene.obstacles.push_back(MakeCylinder(base, radius, trunk_length, R));
    }
    ++placed;
  }
  return scene;
}

}  // namespace oabench::generators
