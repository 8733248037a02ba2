#pragma once

// Shared building blocks of the scene generators: obstacles from shapes, enclosing slabs, random
// draws, and the final validity check every generated scene passes.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "algorithms/parameters.h"
#include "environments/random_draws.h"
#include "environments/scene.h"
#include "environments/scene_source.h"

namespace oabench::generators {

// Start and goal keep at least robot radius + this from every obstacle surface.
inline constexpr double kClearMargin_m = 0.1;
// Thickness of the floor, ceiling and side slabs that close a generated workspace.
inline constexpr double kSlabThickness_m = 0.1;

// A scene with the thesis' robot, control and sensor settings (R 0.3 m, Ds 0.6 m, v 0.3 m/s,
// w 0.7 rad/s, T 0.25 s, 3 deg sensor), the heading pointing at the goal.
Scene MakeBaseScene(std::string name, const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W,
                    const Eigen::AlignedBox3d& bounds_W);

Obstacle MakeBox(const Eigen::Vector3d& center_W, const Eigen::Vector3d& size_m,
                 const Eigen::Matrix3d& R_WB = Eigen::Matrix3d::Identity());
Obstacle MakeSphere(const Eigen::Vector3d& center_W, double radius_m);
Obstacle MakeCylinder(const Eigen::Vector3d& center_W, double radius_m, double height_m,
                      const Eigen::Matrix3d& R_WB = Eigen::Matrix3d::Identity());

// Which faces of the bounds get a slab just outside them (so the whole workspace stays free).
struct Enclosure {
  bool floor = true;
  bool ceiling = true;
  bool sides = true;  // the four vertical faces
};
void AddEnclosure(const Enclosure& enclosure, Scene* scene);

// Random draws: Uniform(rng, lo, hi) and the others of environments/random_draws.h.
// A uniformly random rotation (from a random unit quaternion).
Eigen::Matrix3d RandomRotation(std::mt19937_64& rng);

// The distance from `p_W` to the start and goal spheres' keep-out, for rejection sampling:
// true when a body whose bounding sphere is (center_W, bounding_radius_m) stays clear of both.
bool KeepsClearOfStartAndGoal(const Scene& scene, const Eigen::Vector3d& center_W,
                              double bounding_radius_m);

// Checks what every generated scene promises: start and goal inside the bounds and clear of
// every obstacle by robot radius + kClearMargin_m (through the FCL CollisionWorld). Throws
// std::logic_error otherwise: a generator bug, not bad input.
void CheckGeneratedScene(const Scene& scene);

// The id suffix of a generated scene name: "NAME/seed=N".
std::string GeneratedName(std::string_view generator, std::uint64_t seed);

// Adapters from a parameter struct P (Describe(), Validate()) and a function
// `Scene Generate(const P&, std::uint64_t seed)` to a registry entry.
template <class P>
std::vector<GeneratorParameterInfo> DescribeDefaults() {
  P defaults;
  std::vector<GeneratorParameterInfo> infos;
  const ParameterTable table = defaults.Describe();
  for (const ParameterSpec& spec : table.specs()) {
    infos.push_back({spec.name, *spec.value, spec.min, spec.max, spec.integer, spec.help});
  }
  return infos;
}

template <class P, Scene (*Generate)(const P&, std::uint64_t)>
Scene GenerateFromAssignments(std::uint64_t seed, const ParameterAssignments& overrides) {
  P parameters;
  parameters.Describe().Apply(overrides);
  parameters.Validate();
  Scene scene = Generate(parameters, seed);
  CheckGeneratedScene(scene);
  return scene;
}

}  // namespace oabench::generators
