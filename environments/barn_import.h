#pragma once

#include <string>

#include "environments/scene.h"

namespace oabench {

// Imports world N (0..299) of the BARN benchmark (Perille et al., SSRR 2020) from
// <barn folder>/jackal_helper/worlds/BARN/world_N.world.gz (gzip-compressed Gazebo SDF).
//
// Each static <model> of the <world> (not its <state> copy) with a <cylinder> collision becomes
// a vertical cylinder of its radius (0.075 m in every world) at its <pose> x, y, extruded
// between a floor and a ceiling so that a 3D robot cannot fly over the 0.5 m tall original
// posts: the floor's top at z = 0, the ceiling's underside at z = kBarnCeiling_m, the cylinders
// spanning both. Start (-2.25, 3, z), heading yaw 1.57 rad (+y), goal (-2.25, 13, z) with
// z = kBarnFlightHeight_m and goal tolerance 1.0 m, time limit 100 s, as run.py defines them.
// The field of posts fills x in [-4.5, 0], y in [0, 9.6], its outer columns and its first row
// solid; the goal lies 3.4 m beyond its open far end. The bounds, x in [-5, 0.5], y in
// [-0.5, 14.5], z in [0, kBarnCeiling_m], are closed by walls (the original world is open
// around the field, but a robot going around it outside is not navigating it).
// Robot, control and sensor settings are the thesis' (R 0.3 m).
Scene ImportBarnWorld(int world, const std::string& barn_folder);

// The BARN folder: $OABENCH_BARN_DIR when set, else the repository's data/barn. Throws
// InputError naming the folder when it holds no jackal_helper/worlds/BARN.
std::string BarnFolder();

inline constexpr double kBarnCeiling_m = 2.0;
inline constexpr double kBarnFlightHeight_m = 1.0;
inline constexpr double kBarnGoalTolerance_m = 1.0;

}  // namespace oabench
