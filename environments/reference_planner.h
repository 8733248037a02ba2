#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "environments/collision_world.h"
#include "environments/scene.h"

namespace oabench {

// The OMPL planners a reference path can come from.
enum class ReferencePlannerKind {
  kBITstar,
  kInformedRRTstar,
  kPRMstar,
  kRRTConnect,  // the default: fast, and near-shortest as the best of several, simplified
  kRRTstar,
  kCount,
};

std::string_view ToString(ReferencePlannerKind kind);
// Throws InputError for an unknown name, listing the valid ones.
ReferencePlannerKind ParseReferencePlannerKind(std::string_view name);

struct ReferencePlannerSettings {
  ReferencePlannerKind planner = ReferencePlannerKind::kRRTConnect;
  // Wall-clock budget, s, > 0. RRTConnect stops at its first solution and is rarely stopped by
  // it; the optimizing planners stop at cost convergence or here, whichever is first. A plan
  // repeats exactly for a given seed unless this budget is what stopped it.
  double time_budget_s = 5.0;
  // Seeds OMPL's generator: ompl::RNG::setSeed(seed mod (2^32 - 1) + 1), as OMPL takes 32 bits
  // and refuses 0.
  std::uint64_t seed = 0;
  // RRTConnect keeps the shortest of this many (>= 1) simplified solutions: one solution stays
  // in whichever way around an obstacle it happened to find, and shortcuts cannot change that.
  int rrt_connect_attempts = 1000;
  // Cost convergence (ompl::base::CostConvergenceTerminationCondition): stop once the running
  // mean of the last `convergence_window` solution costs (>= 1) moves by less than the relative
  // `convergence_epsilon` (> 0).
  int convergence_window = 10;
  double convergence_epsilon = 0.01;

  // Throws InputError naming the field, its value and the rule.
  void Validate() const;
  // Canonical text of every setting, for the plan cache's key.
  std::string CanonicalText() const;
};

// The revision of PlanReferencePath's own method (state space, validity checking, simplification,
// the choice among solutions). The plan cache's key holds it, so cached plans made by an older
// method are not reused: bump it with every change that can change a plan.
inline constexpr int kReferencePlannerRevision = 1;

// A collision-free path for the robot's sphere from the scene's start to its goal (the goal's
// centre), inside the scene's bounds.
struct ReferencePath {
  bool solved = false;    // false: the planner found no exact path in its budget (unsolvable)
  double length_m = 0.0;  // along the waypoints; 0 when not solved
  std::vector<Eigen::Vector3d> waypoints_W;  // start first, goal last; empty when not solved
  std::string planner;                       // ToString(kind), or "straight-line"
  double planning_time_s = 0.0;              // wall clock, informative only
  // The time budget, not the planner, ended the search: the plan may differ on another machine
  // (and an unsolved one may be solvable with more time).
  bool budget_exhausted = false;
};

// Plans the reference path. A state is valid when the robot's sphere (scene.robot_radius_m) at
// it clears every obstacle (CollisionWorld::SphereCollides) and its centre is inside
// scene.bounds_W; a motion is valid when the sphere swept along the straight segment clears
// every obstacle (CollisionWorld::SweptSphereCollides: exact, no resolution to miss a thin
// wall). When the straight line from start to goal is free it is the answer, whatever the
// planner. Otherwise the planner runs (RRTConnect rrt_connect_attempts times), and each path is
// shortened by OMPL's path simplifier (shortcuts, vertex reduction) until that converges; the
// shortest is kept. Planning is serialised process-wide, as
// OMPL's seed generator is global. Throws InputError for invalid settings.
ReferencePath PlanReferencePath(const Scene& scene, const CollisionWorld& world,
                                const ReferencePlannerSettings& settings);

// Length of the polyline through `points`.
double PolylineLength(const std::vector<Eigen::Vector3d>& points);

}  // namespace oabench
