#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "environments/bullet_world.h"
#include "environments/scene.h"

class btBvhTriangleMeshShape;
class btCollisionObject;
class btCollisionShape;

namespace oabench {

// Throws InputError naming the key ("sensor.resolution_deg: expected ..., got ...") when a field
// of `spec` is out of range: resolution in (0, 90] deg, range in (0, 1e6] m, azimuth field of view
// in [0, 360] deg, elevation field of view in [0, 180] deg, noise stddev in [0, 1e3] m, dropout
// probability in [0, 1]. Every number must be finite.
void ValidateSensorSpec(const SensorSpec& spec);

// ValidateSensorSpec, then throws InputError ("sensor: expected fields of view that hold at least
// one ray ...") when the fields of view keep no ray of the grid RangeSensor would build.
void ValidateSensorGrid(const SensorSpec& spec);

// How rays are culled for a box or cylinder: by the cones of balls that cover it. One ball (its
// bounding sphere) is loose for long shapes: a 3.6 m tree trunk's sphere holds the robot whenever
// the robot is within 1.8 m of its middle, and then every ray is tested against it. So a solid is
// halved across its longest axis (a cylinder: along its axis), piece by piece, where the estimated
// time of culling by the two halves' balls and testing the rays in their cones is less than by
// the piece's ball, up to `max_balls` balls. A ray in several of a solid's cones is still tested
// once (a per-ray stamp), against the whole solid, so the ranges are the same bits whatever the
// cover; only the time changes. max_balls = 1 is the bounding sphere alone.
struct RayCulling {
  int max_balls = 16;
};

// A robot-centred 3D range sensor, simulated by Bullet ray casting. Its rays lie on a fixed grid
// in the robot frame: azimuth theta = pi - i*step for i in [0, round(360/step)) (the ORM's sector
// rows) and elevation psi = pi/2 - j*step for j in [0, round(180/step)], direction
// (cos psi cos theta, cos psi sin theta, sin psi), clipped to the fields of view (azimuth centred
// on theta = 0, elevation on psi = 0). Rays are ordered row-major: azimuth index outer, elevation
// index inner, like the ORM's sector matrix M[i][j]. The thesis' 3 deg grid over the full sphere
// gives 120 x 61 = 7320 rays (each pole is a row of identical rays, one per azimuth). With a step
// that does not divide 180 deg the last j would pass the south pole; the field of view drops it.
//
// Scan() reads the obstacles from the Bullet world at every call, so moved objects are seen.
// Boxes, spheres and zero-margin z cylinders (what BulletWorld builds) are intersected in closed
// form in double precision; triangle meshes are cast by Bullet's own BVH traversal and
// ray-triangle test (what btCollisionWorld::rayTestSingle runs for them, without its per-call
// set-up); any other shape goes through btCollisionWorld::rayTestSingle itself. Because all rays
// share the robot as their origin, an object is only tested against the rays inside the cone of its
// bounding sphere (a box's or cylinder's: the cones of its cover, RayCulling), found row by row on
// the grid. Ranges equal plain btCollisionWorld::rayTest where Bullet is exact (meshes, and boxes
// given as triangles: to 1e-6 m but for rays grazing an edge within Bullet's triangle edge
// tolerance); Bullet's own convex cast (btSubsimplexConvexCast) stops up to ~3e-4 m short of
// spheres and cylinders and at times hits a box face's plane outside the face, where this sensor
// gives the exact surface. Rays that start inside a convex obstacle see nothing of it, as in Bullet.
class RangeSensor {
 public:
  // Throws InputError for a spec out of range (see ValidateSensorSpec) or whose fields of view
  // hold no ray of the grid; std::invalid_argument for culling with max_balls < 1.
  RangeSensor(const BulletWorld& world, const SensorSpec& spec, const RayCulling& culling = {});
  ~RangeSensor();
  RangeSensor(const RangeSensor&) = delete;
  RangeSensor& operator=(const RangeSensor&) = delete;

  const SensorSpec& spec() const { return spec_; }
  // Unit ray directions, robot frame, in the grid order above.
  const std::vector<Eigen::Vector3d>& ray_directions_R() const { return rays_R_; }
  // Grid rows (azimuths) and columns (elevations) kept by the fields of view;
  // ray_directions_R().size() == azimuth_count() * elevation_count().
  int azimuth_count() const { return azimuth_count_; }
  int elevation_count() const { return elevation_count_; }

  // Casts every ray from the robot at (position_W, R_WR) (R_WR's columns are the robot's axes in
  // the world) and writes the hit points, robot frame, to `points_R` (cleared first; rays that hit
  // nothing closer than range_m give no point) in ray order. Range noise (Gaussian, clamped to
  // [0, range_m]) and dropout draw from `rng` (environments/random_draws.h: the same draws with
  // every standard library), one dropout draw then one noise draw (two numbers) per hit ray
  // (each only when enabled), so a seeded generator repeats a scan exactly. Keeps its buffers:
  // no heap allocation in steady state when `points_R` is reused. Throws std::invalid_argument
  // for a non-finite pose.
  void Scan(const Eigen::Vector3d& position_W, const Eigen::Matrix3d& R_WR, std::mt19937_64& rng,
            std::vector<Eigen::Vector3d>* points_R);

  // Per ray, in grid order: the exact range of the last Scan(), before noise and dropout;
  // +infinity for a ray that hit nothing closer than range_m.
  const std::vector<double>& last_ranges_m() const { return ranges_m_; }
  // The faults injected into the last Scan() (spec().faults; none by default), applied after
  // noise and dropout.
  const SensorFaultCounts& last_faults() const { return last_faults_; }

 private:
  SensorFaultCounts last_faults_;
  struct Sphere {
    Eigen::Vector3d center_R;
    double radius_m;
  };
  // A box or cylinder: the ray origin and the rows of R_BR, in the body frame.
  struct Solid {
    Eigen::Matrix3d R_BR;
    Eigen::Vector3d origin_B;     // the robot position in the body frame
    Eigen::Vector3d half_size_m;  // box: half extents; cylinder: (radius, radius, half height)
    bool unrotated = false;       // a box whose pose has exactly the identity rotation
    int first_ball = 0;           // its cover: balls_[first_ball, first_ball + ball_count)
    int ball_count = 0;
  };
  // A Bullet triangle mesh, cast through its own BVH and ray-triangle test.
  struct Mesh {
    const btBvhTriangleMeshShape* shape;
    Eigen::Matrix3d R_SR;
    Eigen::Vector3d origin_S;  // the robot position in the mesh frame
    Eigen::Vector3d center_R;  // bounding sphere
    double bound_radius_m;
  };
  // Anything else, cast by Bullet's btCollisionWorld::rayTestSingle.
  struct BulletShape {
    const btCollisionObject* object;
    const btCollisionShape* shape;
    Eigen::Isometry3d X_WS;  // the shape's pose (a compound child's includes the child's)
    Eigen::Vector3d center_R;
    double bound_radius_m;
  };

  void Gather(const Eigen::Vector3d& position_W, const Eigen::Matrix3d& R_WR);
  void GatherShape(const btCollisionObject* object, const btCollisionShape* shape,
                   const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& position_W,
                   const Eigen::Matrix3d& R_RW);
  // Appends to balls_ the cover of `solid` (see RayCulling), whose body origin is at center_R.
  // A cylinder's pieces are halved along z only (its radius bounds them all).
  void CoverSolid(const Eigen::Vector3d& center_R, bool cylinder, Solid* solid);
  // Calls fn(k) for every ray k that may meet the ball (center_R, radius_m).
  template <typename Fn>
  void ForEachRayNear(const Eigen::Vector3d& center_R, double radius_m, Fn&& fn) const;
  // Calls fn(k) once for every ray k that may meet `solid` (in the cone of one of its balls).
  template <typename Fn>
  void ForEachRayNearSolid(const Solid& solid, Fn&& fn);

  const BulletWorld& world_;
  SensorSpec spec_;
  RayCulling culling_;
  double step_rad_ = 0.0;
  int full_azimuths_ = 0;        // round(360 / step)
  std::vector<int> azimuth_of_;  // full azimuth index -> kept index, or -1
  int first_elevation_ = 0;      // the kept elevation indices are a contiguous range
  int azimuth_count_ = 0;
  int elevation_count_ = 0;
  std::vector<double> ring_sin_psi_, ring_cos_psi_;  // per kept elevation
  std::vector<Eigen::Vector3d> rays_R_;

  // Scratch, kept across scans.
  std::vector<Sphere> spheres_;
  std::vector<Solid> boxes_, cylinders_;
  std::vector<Mesh> meshes_;
  std::vector<BulletShape> bullet_shapes_;
  std::vector<double> ranges_m_;
  std::vector<Sphere> balls_;  // the covers of boxes_ and cylinders_
  // Per ray, the unrotated boxes' body-frame direction and its componentwise inverse.
  std::vector<Eigen::Vector3d> rays_B_, inverse_rays_B_;
  // A piece of a solid being covered: centre and half extents, body frame.
  struct Piece {
    Eigen::Vector3d center_B;
    Eigen::Vector3d half_m;
    double cost;    // of culling by its ball, in ray tests
    double saving;  // what halving it would save
  };
  std::vector<Piece> pieces_;
  // ray_stamp_[k] == stamp_ when ray k was tested against the current solid already.
  std::vector<std::uint32_t> ray_stamp_;
  std::uint32_t stamp_ = 0;
};

}  // namespace oabench
