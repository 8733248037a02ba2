#include "experiments/scene_geometry_json.h"

#include <cmath>

#include "experiments/json_values.h"
#include "experiments/json_writer.h"

namespace oabench {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

// Millimetre precision and a little more: plots need no more, and files stay small.
constexpr int kDigits = 7;

}  // namespace

Eigen::AlignedBox3d ObstacleBounds(const Obstacle& obstacle) {
  const Eigen::Matrix3d R = obstacle.X_WB.linear();
  const Eigen::Vector3d p = obstacle.X_WB.translation();
  Eigen::AlignedBox3d box;
  std::visit(Overloaded{
                 [&](const BoxShape& s) {
                   const Eigen::Vector3d half = R.cwiseAbs() * (0.5 * s.size_m);
                   box.extend(p - half).extend(p + half);
                 },
                 [&](const SphereShape& s) {
                   box.extend(p - Eigen::Vector3d::Constant(s.radius_m))
                       .extend(p + Eigen::Vector3d::Constant(s.radius_m));
                 },
                 [&](const CylinderShape& s) {
                   // Per world axis i: the axis' half height times |a_i| plus the rim's radius
                   // times sqrt(1 - a_i^2), a the cylinder's unit axis.
                   const Eigen::Vector3d a = R.col(2);
                   Eigen::Vector3d half;
                   for (int i = 0; i < 3; ++i) {
                     half[i] = 0.5 * s.height_m * std::abs(a[i]) +
                               s.radius_m * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
                   }
                   box.extend(p - half).extend(p + half);
                 },
                 [&](const PointsShape& s) {
                   for (const Eigen::Vector3d& q : s.points_W) {
                     box.extend(q - Eigen::Vector3d::Constant(kPointObstacleRadius_m))
                         .extend(q + Eigen::Vector3d::Constant(kPointObstacleRadius_m));
                   }
                 },
                 [&](const MeshShape& s) {
                   for (const Eigen::Vector3d& v : s.vertices_B) box.extend(obstacle.X_WB * v);
                 },
             },
             obstacle.shape);
  return box;
}

void WriteObstaclesJson(std::span<const Obstacle> obstacles, std::ostream& out) {
  out << "[";
  bool first = true;
  for (const Obstacle& obstacle : obstacles) {
    out << (first ? "{" : ", {");
    first = false;
    const Eigen::AlignedBox3d bounds = ObstacleBounds(obstacle);
    std::visit(
        Overloaded{
            [&](const BoxShape& s) {
              out << "\"type\": \"box\", \"size_m\": ";
              WriteJsonVector(out, s.size_m, kDigits);
            },
            [&](const SphereShape& s) {
              out << "\"type\": \"sphere\", \"radius_m\": " << JsonNumber(s.radius_m, kDigits);
            },
            [&](const CylinderShape& s) {
              out << "\"type\": \"cylinder\", \"radius_m\": " << JsonNumber(s.radius_m, kDigits)
                  << ", \"height_m\": " << JsonNumber(s.height_m, kDigits);
            },
            [&](const PointsShape& s) {
              out << "\"type\": \"points\", \"points_W\": [";
              for (size_t k = 0; k < s.points_W.size(); ++k) {
                if (k) out << ", ";
                WriteJsonVector(out, s.points_W[k], kDigits);
              }
              out << "]";
            },
            [&](const MeshShape& s) {
              out << "\"type\": \"mesh\", \"file\": " << JsonQuote(s.file) << ", \"vertices_W\": [";
              for (size_t k = 0; k < s.vertices_B.size(); ++k) {
                if (k) out << ", ";
                WriteJsonVector(out, obstacle.X_WB * s.vertices_B[k], kDigits);
              }
              out << "], \"triangles\": [";
              for (size_t k = 0; k < s.triangles.size(); ++k) {
                const Eigen::Vector3i& t = s.triangles[k];
                out << (k ? ", [" : "[") << t[0] << ", " << t[1] << ", " << t[2] << "]";
              }
              out << "]";
            },
        },
        obstacle.shape);
    out << ", \"position_W\": ";
    WriteJsonVector(out, obstacle.X_WB.translation(), kDigits);
    out << ", \"rotation_W\": ";
    WriteJsonMatrix(out, obstacle.X_WB.linear(), kDigits);
    out << ", \"aabb_min_W\": ";
    WriteJsonVector(out, bounds.min(), kDigits);
    out << ", \"aabb_max_W\": ";
    WriteJsonVector(out, bounds.max(), kDigits);
    out << ", \"source\": " << JsonQuote(obstacle.mark.line > 0 ? ToString(obstacle.mark) : "");
    out << "}";
  }
  out << "]";
}

void WriteSceneGeometryJson(const Scene& scene, std::ostream& out) {
  out << "{\"name\": " << JsonQuote(scene.name)
      << ", \"robot_radius_m\": " << JsonNumber(scene.robot_radius_m, kDigits) << ", \"start_W\": ";
  WriteJsonVector(out, scene.start_position_W, kDigits);
  out << ", \"goal_W\": ";
  WriteJsonVector(out, scene.goal_position_W, kDigits);
  out << ", \"goal_tolerance_m\": " << JsonNumber(scene.goal_tolerance_m, kDigits)
      << ", \"bounds_W\": {\"min\": ";
  WriteJsonVector(out, scene.bounds_W.min(), kDigits);
  out << ", \"max\": ";
  WriteJsonVector(out, scene.bounds_W.max(), kDigits);
  out << "}, \"obstacles\": ";
  WriteObstaclesJson(scene.obstacles, out);
  out << "}";
}

}  // namespace oabench
