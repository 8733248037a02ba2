#pragma once

#include <ostream>
#include <span>

#include "environments/scene.h"

namespace oabench {

// The scene's geometry as one JSON object, for plots (experiments/plots/scene_drawing.py draws
// it from above and from the side):
//   {"name", "robot_radius_m", "start_W", "goal_W", "goal_tolerance_m",
//    "bounds_W": {"min", "max"}, "obstacles": [...]}
// Each obstacle has "type" (box, sphere, cylinder, points, mesh), "position_W", "rotation_W"
// (rows of R_WB), "aabb_min_W" and "aabb_max_W" (its world bounding box), "source"
// (file:line:column when read from a file), and its shape: box "size_m"; sphere "radius_m";
// cylinder "radius_m", "height_m" (along the body z axis); points "points_W"; mesh
// "vertices_W" (already posed) and "triangles" (vertex indices).
void WriteSceneGeometryJson(const Scene& scene, std::ostream& out);

// The "obstacles" array alone.
void WriteObstaclesJson(std::span<const Obstacle> obstacles, std::ostream& out);

// An obstacle's world-frame bounding box (exact for boxes, spheres and cylinders).
Eigen::AlignedBox3d ObstacleBounds(const Obstacle& obstacle);

}  // namespace oabench
