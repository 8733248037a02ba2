#include "environments/generators/room_generator.h"

#include <cmath>
#include <numbers>
#include <random>

#include "algorithms/input_error.h"
#include "environments/generators/generator_support.h"

namespace oabench::generators {

ParameterTable RoomParameters::Describe() {
  ParameterTable table;
  table.Real("length", &length_m, 4, 50, "m; room length along x")
      .Real("width", &width_m, 3, 50, "m; room width along y")
      .Real("height", &height_m, 1.5, 10, "m; floor to ceiling")
      .Integer("boxes", &boxes, 0, 500, "number of random boxes")
      .Real("min_size", &min_size_m, 0.05, 5, "m; smallest box edge")
      .Real("max_size", &max_size_m, 0.05, 5, "m; largest box edge")
      .Real("floating_fraction", &floating_fraction, 0, 1,
            "share of boxes floating at a random height instead of resting on the floor");
  return table;
}

void RoomParameters::Validate() const {
  CheckParameterRanges(*this, "room");
  if (min_size_m > max_size_m) {
    throw InputError("room: parameter 'min_size': expected <= max_size (" +
                     FormatNumber(max_size_m) + "), got " + FormatNumber(min_size_m));
  }
}

Scene GenerateRoom(const RoomParameters& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::AlignedBox3d bounds(Eigen::Vector3d(0, 0, 0),
                                   Eigen::Vector3d(p.length_m, p.width_m, p.height_m));
  const double z_lo = 0.3 + kClearMargin_m;
  const double z_hi = p.height_m - z_lo;
  const Eigen::Vector3d start(1, 1, Uniform(rng, z_lo, z_hi));
  const Eigen::Vector3d goal(p.length_m - 1, p.width_m - 1, Uniform(rng, z_lo, z_hi));
  Scene scene = MakeBaseScene(GeneratedName("room", seed), start, goal, bounds);
  AddEnclosure({}, &scene);
  const int count = static_cast<int>(p.boxes);
  for (int placed = 0, tries = 0; placed < count && tries < 100 * (count + 1); ++tries) {
    const Eigen::Vector3d size = DrawLastFirst<3>([&](int i) {
      return Uniform(rng, p.min_size_m, i == 2 ? std::min(p.max_size_m, p.height_m) : p.max_size_m);
    });
    const bool floating = Uniform(rng, 0, 1) < p.floating_fraction;
    const double yaw = Uniform(rng, 0, 2 * std::numbers::pi);
    Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    if (floating) R = RandomRotation(rng);
    const double x = Uniform(rng, 0, p.length_m);
    const double y = Uniform(rng, 0, p.width_m);
    const double z = floating ? Uniform(rng, 0, p.height_m) : size.z() / 2;
    const Eigen::Vector3d c(x, y, z);
    if (!KeepsClearOfStartAndGoal(scene, c, size.norm() / 2)) continue;
    scene.obstacles.push_back(MakeBox(c, size, R));
    ++placed;
  }
  return scene;
}

}  // namespace oabench::generators
