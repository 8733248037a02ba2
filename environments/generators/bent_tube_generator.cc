#include "environments/generators/bent_tube_generator.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "algorithms/input_error.h"
#include "environments/generators/generator_support.h"
#include "environments/rotation_from_to.h"

namespace oabench::generators {

namespace {

constexpr int kAround = 32;          // vertices per ring
constexpr double kStep_m = 0.2;      // centreline sampling
constexpr double kEndInset_m = 0.8;  // start and goal from the caps
constexpr int kMaxAttempts = 50;

struct Centreline {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> tangents;  // unit
};

Centreline DrawCentreline(const BentTubeParameters& p, std::mt19937_64& rng) {
  Centreline line;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::UnitX();
  line.points.push_back(x);
  line.tangents.push_back(t);
  const auto straight = [&](double length) {
    const int n = std::max(1, static_cast<int>(std::ceil(length / kStep_m)));
    for (int i = 0; i < n; ++i) {
      x += t * (length / n);
      line.points.push_back(x);
      line.tangents.push_back(t);
    }
  };
  const int bends = static_cast<int>(p.bends);
  for (int b = 0; b < bends; ++b) {
    straight(p.straight_m);
    // The arc turns t toward a random direction n perpendicular to it.
    const Eigen::Vector3d any =
        std::abs(t.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = t.cross(any).normalized();
    const Eigen::Vector3d v = t.cross(u);
    const double phi = Uniform(rng, 0, 2 * std::numbers::pi);
    const Eigen::Vector3d n = std::cos(phi) * u + std::sin(phi) * v;
    const double angle = Uniform(rng, 0.25, 1.0) * p.max_bend_deg * std::numbers::pi / 180;
    // A turn too small to sample would make coincident rings (degenerate triangles).
    if (angle * p.bend_radius_m < kStep_m / 2) continue;
    const Eigen::Vector3d centre = x + p.bend_radius_m * n;
    const Eigen::Vector3d axis = t.cross(n);  // rotating about it takes t toward n
    const Eigen::Vector3d r0 = x - centre;
    const Eigen::Vector3d t0 = t;
    const int steps = std::max(2, static_cast<int>(std::ceil(angle * p.bend_radius_m / kStep_m)));
    for (int i = 1; i <= steps; ++i) {
      const Eigen::AngleAxisd turn(angle * i / steps, axis);
      x = centre + turn * r0;
      t = (turn * t0).normalized();
      line.points.push_back(x);
      line.tangents.push_back(t);
    }
  }
  straight(p.straight_m);
  return line;
}

MeshShape TubeMesh(const Centreline& line, double radius_m) {
  MeshShape mesh;
  mesh.file = "(generated bent tube)";
  // Rotation-minimising frames: carry the normal along by the smallest rotation each step.
  const Eigen::Vector3d& t0 = line.tangents.front();
  Eigen::Vector3d normal =
      t0.cross(std::abs(t0.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY())
          .normalized();
  const int rings = static_cast<int>(line.points.size());
  for (int i = 0; i < rings; ++i) {
    const Eigen::Vector3d& t = line.tangents[i];
    if (i > 0) {
      normal = RotationFromTo(line.tangents[i - 1], t) * normal;
      normal = (normal - normal.dot(t) * t).normalized();
    }
    const Eigen::Vector3d binormal = t.cross(normal);
    for (int k = 0; k < kAround; ++k) {
      const double a = 2 * std::numbers::pi * k / kAround;
      mesh.vertices_B.push_back(line.points[i] +
                                radius_m * (std::cos(a) * normal + std::sin(a) * binormal));
    }
  }
  for (int i = 0; i + 1 < rings; ++i) {
    for (int k = 0; k < kAround; ++k) {
      const int a = i * kAround + k;
      const int b = i * kAround + (k + 1) % kAround;
      mesh.triangles.emplace_back(a, b, a + kAround);
      mesh.triangles.emplace_back(b, b + kAround, a + kAround);
    }
  }
  // Caps: a fan around a centre vertex at each end.
  for (const int ring : {0, rings - 1}) {
    const int centre = static_cast<int>(mesh.vertices_B.size());
    mesh.vertices_B.push_back(line.points[ring]);
    for (int k = 0; k < kAround; ++k) {
      mesh.triangles.emplace_back(centre, ring * kAround + k, ring * kAround + (k + 1) % kAround);
    }
  }
  return mesh;
}

// Arc length from the first point to sample i.
std::vector<double> ArcLengths(const Centreline& line) {
  std::vector<double> s(line.points.size(), 0.0);
  for (size_t i = 1; i < s.size(); ++i) {
    s[i] = s[i - 1] + (line.points[i] - line.points[i - 1]).norm();
  }
  return s;
}

}  // namespace

ParameterTable BentTubeParameters::Describe() {
  ParameterTable table;
  table.Real("radius", &radius_m, 0.45, 3, "m; inner tube radius (the robot's is 0.3)")
      .Integer("bends", &bends, 0, 10, "number of arcs")
      .Real("straight", &straight_m, 1, 20, "m; length of each straight run")
      .Real("max_bend", &max_bend_deg, 0, 180,
            "deg; largest turn of one arc (drawn in [1/4, 1] of it)")
      .Real("bend_radius", &bend_radius_m, 0.5, 20, "m; centreline radius of curvature in an arc");
  return table;
}

void BentTubeParameters::Validate() const {
  CheckParameterRanges(*this, "bent_tube");
  // Start and goal sit kEndInset_m inside the caps and must be apart.
  if ((bends + 1) * straight_m < 2.5) {
    throw InputError(
        "bent_tube: parameter 'straight': expected (bends + 1) x straight >= 2.5 m, "
        "got " +
        FormatNumber((bends + 1) * straight_m) + " m");
  }
  if (bend_radius_m < 2 * radius_m) {
    throw InputError("bent_tube: parameter 'bend_radius': expected >= 2 radius (" +
                     FormatNumber(2 * radius_m) + "), got " + FormatNumber(bend_radius_m));
  }
}

Scene GenerateBentTube(const BentTubeParameters& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    const Centreline line = DrawCentreline(p, rng);
    const std::vector<double> s = ArcLengths(line);
    const double length = s.back();
    size_t start_i = 0;
    while (s[start_i] < kEndInset_m) ++start_i;
    size_t goal_i = s.size() - 1;
    while (length - s[goal_i] < kEndInset_m) --goal_i;
    Eigen::AlignedBox3d bounds;
    for (const Eigen::Vector3d& q : line.points) bounds.extend(q);
    bounds.min().array() -= p.radius_m + 0.5;
    bounds.max().array() += p.radius_m + 0.5;
    Scene scene = MakeBaseScene(GeneratedName("bent_tube", seed), line.points[start_i],
                                line.points[goal_i], bounds);
    scene.start_heading_W = line.tangents[start_i];
    Obstacle tube;
    tube.shape = TubeMesh(line, p.radius_m);
    scene.obstacles.push_back(std::move(tube));
    // The tube cuts through itself when two centreline points that are far apart along it
    // come closer than a diameter (plus the sampling step). Points closer along the line than
    // twice that are skipped: with bend_radius >= 2 radius their chord is long enough anyway.
    const double need = 2 * p.radius_m + kStep_m;
    bool clean = true;
    for (size_t i = 0; i < line.points.size() && clean; ++i) {
      for (size_t j = i + 1; j < line.points.size(); ++j) {
        if (s[j] - s[i] < 2 * need) continue;
        if ((line.points[i] - line.points[j]).norm() < need) {
          clean = false;
          break;
        }
      }
    }
    if (clean) return scene;
  }
  throw InputError("bent_tube: could not draw a tube that does not cut through itself in " +
                   std::to_string(kMaxAttempts) + " attempts; lower 'bends' or 'max_bend'");
}

}  // namespace oabench::generators
