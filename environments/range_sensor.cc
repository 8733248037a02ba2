#include "environments/range_sensor.h"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "algorithms/input_error.h"
#include "environments/random_draws.h"

namespace oabench {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Widening of every angular test of the ray culling: it only admits a few more candidate rays
// for the exact intersection, and keeps rounding from ever dropping a ray that hits.
constexpr double kAngleSlack_rad = 1e-6;
// Tolerance of the field-of-view and grid-index comparisons against rounding of the step.
constexpr double kGridSlack = 1e-9;
// The cost of culling by one ball (ForEachRayNear), in units of one ray-solid test: a set-up
// (square roots and trigonometry) and a term per grid row the ball spans (one acos and the row's
// index arithmetic). Measured on the closed-scene benchmark (range_sensor_bench), where from 20
// and 5 to 160 and 20 they gave the same times.
constexpr double kBallCost = 80.0;
constexpr double kRowCost = 10.0;

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// lo_open/hi_open: whether the bound itself is excluded.
void Check(const char* key, double value, const NumberRange& range) {
  if (range.Contains(value)) return;
  throw InputError(std::string("sensor.") + key + ": expected a number in " + range.ToString() +
                   ", got " + Number(value));
}

Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Isometry3d ToEigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& basis = X.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = basis[r][c];
  }
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

// Entry distance along the unit ray d from the origin into the ball (c, r), the origin outside it;
// +inf when the ray misses. The product form avoids cancellation for far, small balls.
inline double RaySphere(const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r) {
  const double b = d.dot(c);
  if (b <= 0.0) return kInfinity;
  const double outside = c.squaredNorm() - r * r;
  const double discriminant = b * b - outside;
  if (discriminant < 0.0) return kInfinity;
  return outside / (b + std::sqrt(discriminant));
}

// Clips [t_near, t_far] to the slab |o + t u| <= h of one axis, inverse = 1 / u; false when it
// becomes empty.
inline bool ClipSlab(double o, double u, double inverse, double h, double* t_near, double* t_far) {
  if (u == 0.0) return std::abs(o) <= h;
  double t0 = (-h - o) * inverse;
  double t1 = (h - o) * inverse;
  if (t0 > t1) std::swap(t0, t1);
  *t_near = std::max(*t_near, t0);
  *t_far = std::min(*t_far, t1);
  return *t_near <= *t_far;
}

inline bool ClipSlab(double o, double u, double h, double* t_near, double* t_far) {
  return ClipSlab(o, u, 1.0 / u, h, t_near, t_far);  // 1 / 0 is an unused infinity
}

// Entry distance into the box |x| <= h (body frame) along o + t u, o outside, `inverse` the
// componentwise 1 / u; +inf on a miss.
inline double RayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& u,
                     const Eigen::Vector3d& inverse, const Eigen::Vector3d& h) {
  double t_near = 0.0, t_far = kInfinity;
  if (!ClipSlab(o.x(), u.x(), inverse.x(), h.x(), &t_near, &t_far)) return kInfinity;
  if (!ClipSlab(o.y(), u.y(), inverse.y(), h.y(), &t_near, &t_far)) return kInfinity;
  if (!ClipSlab(o.z(), u.z(), inverse.z(), h.z(), &t_near, &t_far)) return kInfinity;
  return t_near;
}

// The same without the inverse at hand (computed per axis only where the ray gets that far).
inline double RayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& h) {
  double t_near = 0.0, t_far = kInfinity;
  if (!ClipSlab(o.x(), u.x(), h.x(), &t_near, &t_far)) return kInfinity;
  if (!ClipSlab(o.y(), u.y(), h.y(), &t_near, &t_far)) return kInfinity;
  if (!ClipSlab(o.z(), u.z(), h.z(), &t_near, &t_far)) return kInfinity;
  return t_near;
}

// Entry distance into the cylinder x^2 + y^2 <= r^2, |z| <= hz (body frame) along o + t u, o
// outside; +inf on a miss.
inline double RayCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& u, double r, double hz) {
  double t_near = 0.0, t_far = kInfinity;
  if (!ClipSlab(o.z(), u.z(), hz, &t_near, &t_far)) return kInfinity;
  const double a = u.x() * u.x() + u.y() * u.y();
  const double b = o.x() * u.x() + o.y() * u.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a == 0.0) return c <= 0.0 ? t_near : kInfinity;
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0) return kInfinity;
  // Roots of a t^2 + 2 b t + c in the cancellation-free form.
  const double q = -(b + std::copysign(std::sqrt(discriminant), b));
  double t0 = q / a;
  double t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  t_near = std::max(t_near, t0);
  t_far = std::min(t_far, t1);
  return t_near <= t_far ? t_near : kInfinity;
}

// Keeps the nearest triangle hit: btTriangleRaycastCallback only reports hits nearer than
// m_hitFraction and takes the returned fraction as the new bound.
struct NearestTriangleHit : btTriangleRaycastCallback {
  NearestTriangleHit(const btVector3& from, const btVector3& to)
      : btTriangleRaycastCallback(from, to) {}
  btScalar reportHit(const btVector3&, btScalar hit_fraction, int, int) override {
    return hit_fraction;
  }
};

}  // namespace

void ValidateSensorSpec(const SensorSpec& spec) {
  Check("resolution_deg", spec.resolution_deg, SensorSpecRanges::kResolutionDeg);
  Check("range", spec.range_m, SensorSpecRanges::kRange);
  Check("azimuth_fov_deg", spec.azimuth_fov_deg, SensorSpecRanges::kAzimuthFovDeg);
  Check("elevation_fov_deg", spec.elevation_fov_deg, SensorSpecRanges::kElevationFovDeg);
  Check("noise_stddev", spec.noise_stddev_m, SensorSpecRanges::kNoiseStddev);
  Check("dropout", spec.dropout_probability, SensorSpecRanges::kDropout);
  ValidateSensorFaultSpec(spec.faults);
}

namespace {

// The ray grid of a spec (see RangeSensor): the kept azimuths and elevations, and where each
// full-grid azimuth index landed (-1: outside the field of view).
struct SensorGrid {
  std::vector<double> thetas;
  std::vector<double> psis;
  std::vector<int> azimuth_of;
  int first_elevation = -1;
};

SensorGrid MakeSensorGrid(const SensorSpec& spec) {
  SensorGrid grid;
  const double step_rad = spec.resolution_deg * kPi / 180.0;
  const int full_azimuths = static_cast<int>(std::lround(360.0 / spec.resolution_deg));
  const int full_elevations = static_cast<int>(std::lround(180.0 / spec.resolution_deg)) + 1;
  const double half_azimuth_fov = 0.5 * spec.azimuth_fov_deg * kPi / 180.0 + kGridSlack;
  const double half_elevation_fov = 0.5 * spec.elevation_fov_deg * kPi / 180.0 + kGridSlack;
  grid.azimuth_of.assign(full_azimuths, -1);
  for (int i = 0; i < full_azimuths; ++i) {
    const double theta = kPi - i * step_rad;  // in (-pi, pi] for every i
    if (std::abs(theta) <= half_azimuth_fov) {
      grid.azimuth_of[i] = static_cast<int>(grid.thetas.size());
      grid.thetas.push_back(theta);
    }
  }
  for (int j = 0; j < full_elevations; ++j) {
    const double psi = 0.5 * kPi - j * step_rad;
    if (std::abs(psi) <= half_elevation_fov) {
      if (grid.first_elevation < 0) grid.first_elevation = j;
      grid.psis.push_back(psi);
    }
  }
  if (grid.thetas.empty() || grid.psis.empty()) {
    throw InputError("sensor: expected fields of view that hold at least one ray of the " +
                     Number(spec.resolution_deg) + " deg grid (azimuths 180 - i x " +
                     Number(spec.resolution_deg) + " deg, elevations 90 - j x " +
                     Number(spec.resolution_deg) + " deg), got azimuth_fov_deg " +
                     Number(spec.azimuth_fov_deg) + " and elevation_fov_deg " +
                     Number(spec.elevation_fov_deg) + ", which hold no ray (" +
                     std::to_string(grid.thetas.size()) + " azimuths x " +
                     std::to_string(grid.psis.size()) + " elevations)");
  }
  return grid;
}

}  // namespace

void ValidateSensorGrid(const SensorSpec& spec) {
  ValidateSensorSpec(spec);
  MakeSensorGrid(spec);
}

RangeSensor::RangeSensor(const BulletWorld& world, const SensorSpec& spec,
                         const RayCulling& culling)
    : world_(world), spec_(spec), culling_(culling) {
  ValidateSensorSpec(spec_);
  if (culling_.max_balls < 1) {
    throw std::invalid_argument("RangeSensor: culling needs max_balls >= 1, got " +
                                std::to_string(culling_.max_balls));
  }
  step_rad_ = spec_.resolution_deg * kPi / 180.0;
  full_azimuths_ = static_cast<int>(std::lround(360.0 / spec_.resolution_deg));
  SensorGrid grid = MakeSensorGrid(spec_);
  azimuth_of_ = std::move(grid.azimuth_of);
  first_elevation_ = grid.first_elevation;
  const std::vector<double>& thetas = grid.thetas;
  const std::vector<double>& psis = grid.psis;
  azimuth_count_ = static_cast<int>(thetas.size());
  elevation_count_ = static_cast<int>(psis.size());
  for (double psi : psis) {
    ring_sin_psi_.push_back(std::sin(psi));
    ring_cos_psi_.push_back(std::cos(psi));
  }
  rays_R_.reserve(thetas.size() * psis.size());
  for (double theta : thetas) {
    for (double psi : psis) {
      rays_R_.emplace_back(std::cos(psi) * std::cos(theta), std::cos(psi) * std::sin(theta),
                           std::sin(psi));
    }
  }
  ranges_m_.assign(rays_R_.size(), kInfinity);
  ray_stamp_.assign(rays_R_.size(), 0);
}

RangeSensor::~RangeSensor() = default;

template <typename Fn>
void RangeSensor::ForEachRayNear(const Eigen::Vector3d& c, double radius_m, Fn&& fn) const {
  const double distance = c.norm();
  if (distance - radius_m >= spec_.range_m) return;  // every point of it is out of range
  const int ray_count = static_cast<int>(rays_R_.size());
  if (distance <= radius_m * (1.0 + 1e-9) + 1e-9) {  // the robot is inside the ball
    for (int k = 0; k < ray_count; ++k) fn(k);
    return;
  }
  // The ball fills the cone of half-angle alpha about the unit direction (theta_c, phi_c).
  const double alpha = std::asin(radius_m / distance) + kAngleSlack_rad;
  const double cos_alpha = std::cos(alpha);
  const double sin_phi = c.z() / distance;
  const double cos_phi = std::hypot(c.x(), c.y()) / distance;
  const double phi = std::atan2(c.z(), std::hypot(c.x(), c.y()));
  const double theta = std::atan2(c.y(), c.x());
  // Elevation rows psi_j = pi/2 - j step within [phi - alpha, phi + alpha].
  const int j_lo =
      std::max(first_elevation_,
               static_cast<int>(std::ceil((0.5 * kPi - phi - alpha) / step_rad_ - kGridSlack)));
  const int j_hi =
      std::min(first_elevation_ + elevation_count_ - 1,
               static_cast<int>(std::floor((0.5 * kPi - phi + alpha) / step_rad_ + kGridSlack)));
  for (int j = j_lo; j <= j_hi; ++j) {
    const int column = j - first_elevation_;
    // On this row a direction is within alpha of the centre iff cos(theta_i - theta) >= k.
    const double denominator = ring_cos_psi_[column] * cos_phi;
    const double numerator = cos_alpha - ring_sin_psi_[column] * sin_phi;
    double half_width = kPi;  // the whole row, also for a pole (all its rays are one direction)
    if (denominator > 1e-12) {
      const double k = numerator / denominator;
      if (k > 1.0) continue;
      if (k > -1.0) half_width = std::acos(k) + kAngleSlack_rad;
    }
    if (half_width >= kPi) {
      for (int row = 0; row < azimuth_count_; ++row) fn(row * elevation_count_ + column);
      continue;
    }
    // theta_i = pi - i step, matched modulo 2 pi: three shifts cover every wrap.
    for (int wrap = -1; wrap <= 1; ++wrap) {
      const double middle = (kPi - theta + 2.0 * kPi * wrap) / step_rad_;
      const double width = half_width / step_rad_;
      const int i_lo = std::max(0, static_cast<int>(std::ceil(middle - width - kGridSlack)));
      const int i_hi =
          std::min(full_azimuths_ - 1, static_cast<int>(std::floor(middle + width + kGridSlack)));
      for (int i = i_lo; i <= i_hi; ++i) {
        const int row = azimuth_of_[i];
        if (row >= 0) fn(row * elevation_count_ + column);
      }
    }
  }
}

template <typename Fn>
void RangeSensor::ForEachRayNearSolid(const Solid& solid, Fn&& fn) {
  const Sphere* balls = balls_.data() + solid.first_ball;
  if (solid.ball_count == 1) {
    ForEachRayNear(balls[0].center_R, balls[0].radius_m, fn);
    return;
  }
  if (++stamp_ == 0) {  // the 2^32nd solid: restart the stamps
    std::fill(ray_stamp_.begin(), ray_stamp_.end(), 0);
    stamp_ = 1;
  }
  for (int b = 0; b < solid.ball_count; ++b) {
    ForEachRayNear(balls[b].center_R, balls[b].radius_m, [&](int k) {
      if (ray_stamp_[k] == stamp_) return;
      ray_stamp_[k] = stamp_;
      fn(k);
    });
  }
}

void RangeSensor::CoverSolid(const Eigen::Vector3d& center_R, bool cylinder, Solid* solid) {
  auto radius_of = [&](const Eigen::Vector3d& half) {
    return cylinder ? std::hypot(half.x(), half.z()) : half.norm();
  };
  const double ray_count = static_cast<double>(rays_R_.size());
  // The time ForEachRayNear takes for a piece's ball, in ray tests: a set-up, a row of the grid
  // per elevation it spans, and a test per ray in its cone (a cap of the sphere of directions;
  // every ray from inside the ball).
  auto cost = [&](const Piece& piece) {
    const double radius_m = radius_of(piece.half_m);
    const double distance_m = (piece.center_B - solid->origin_B).norm();
    if (distance_m - radius_m >= spec_.range_m) return 0.0;
    if (distance_m <= radius_m) return kBallCost + ray_count;
    const double alpha = std::asin(radius_m / distance_m);
    const double rows = std::min<double>(elevation_count_, 2.0 * alpha / step_rad_ + 1.0);
    return kBallCost + kRowCost * rows + ray_count * 0.5 * (1.0 - std::cos(alpha));
  };
  // Halves a piece across its longest axis (a cylinder's: z, the radius bounds the rest).
  auto halve = [&](Piece* piece, Piece* other) {
    int axis = 2;
    if (!cylinder) piece->half_m.maxCoeff(&axis);
    piece->half_m[axis] *= 0.5;
    *other = *piece;
    piece->center_B[axis] -= piece->half_m[axis];
    other->center_B[axis] += other->half_m[axis];
    piece->cost = cost(*piece);
    other->cost = cost(*other);
  };
  // What halving a piece saves (negative: it costs more than it saves).
  auto saving = [&](const Piece& piece) {
    Piece a = piece, b;
    halve(&a, &b);
    return piece.cost - a.cost - b.cost;
  };
  // Greedy: halve the piece whose halving saves most, while that saves anything and the budget
  // lasts.
  pieces_.clear();
  Piece whole{Eigen::Vector3d::Zero(), solid->half_size_m, 0.0, 0.0};
  whole.cost = cost(whole);
  whole.saving = saving(whole);
  pieces_.push_back(whole);
  while (static_cast<int>(pieces_.size()) < culling_.max_balls) {
    size_t best = 0;
    for (size_t i = 1; i < pieces_.size(); ++i) {
      if (pieces_[i].saving > pieces_[best].saving) best = i;
    }
    if (!(pieces_[best].saving > 0.0)) break;
    Piece other;
    halve(&pieces_[best], &other);
    pieces_[best].saving = saving(pieces_[best]);
    other.saving = saving(other);
    pieces_.push_back(other);
  }
  solid->first_ball = static_cast<int>(balls_.size());
  solid->ball_count = static_cast<int>(pieces_.size());
  for (const Piece& piece : pieces_) {
    balls_.push_back(
        {center_R + solid->R_BR.transpose() * piece.center_B, radius_of(piece.half_m)});
  }
}

void RangeSensor::GatherShape(const btCollisionObject* object, const btCollisionShape* shape,
                              const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& position_W,
                              const Eigen::Matrix3d& R_RW) {
  const Eigen::Vector3d center_R = R_RW * (X_WS.translation() - position_W);
  const Eigen::Matrix3d R_SR = X_WS.linear().transpose() * R_RW.transpose();
  const Eigen::Vector3d origin_S = -(R_SR * center_R);
  switch (shape->getShapeType()) {
    case SPHERE_SHAPE_PROXYTYPE: {
      const double radius_m = static_cast<const btSphereShape*>(shape)->getRadius();
      // From inside a ball Bullet's ray sees nothing of it.
      if (center_R.squaredNorm() > radius_m * radius_m) spheres_.push_back({center_R, radius_m});
      return;
    }
    case BOX_SHAPE_PROXYTYPE: {
      // Bullet's box is the exact box whatever its margin.
      const Eigen::Vector3d half =
          ToEigen(static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin());
      if ((origin_S.array().abs() <= half.array()).all()) return;  // robot inside
      // Unrotated boxes (walls, floors, pillars) share one R_BR, so their rays' directions and
      // inverses are computed once per scan.
      const bool unrotated = X_WS.linear() == Eigen::Matrix3d::Identity();
      boxes_.push_back({R_SR, origin_S, half, unrotated});
      CoverSolid(center_R, false, &boxes_.back());
      return;
    }
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto* cylinder = static_cast<const btCylinderShape*>(shape);
      // A nonzero margin rounds Bullet's rims, so only the exact cylinder is solved here.
      if (cylinder->getUpAxis() != 2 || cylinder->getMargin() != 0.0) break;
      const Eigen::Vector3d half = ToEigen(cylinder->getHalfExtentsWithMargin());
      if (std::hypot(origin_S.x(), origin_S.y()) <= half.x() && std::abs(origin_S.z()) <= half.z())
        return;  // robot inside
      cylinders_.push_back({R_SR, origin_S, half, false});
      CoverSolid(center_R, true, &cylinders_.back());
      return;
    }
    case TRIANGLE_MESH_SHAPE_PROXYTYPE: {
      btVector3 center_S;
      btScalar radius_m;
      shape->getBoundingSphere(center_S, radius_m);
      meshes_.push_back({static_cast<const btBvhTriangleMeshShape*>(shape), R_SR, origin_S,
                         R_RW * (X_WS * ToEigen(center_S) - position_W), radius_m});
      return;
    }
    case COMPOUND_SHAPE_PROXYTYPE: {
      const auto* compound = static_cast<const btCompoundShape*>(shape);
      for (int i = 0; i < compound->getNumChildShapes(); ++i) {
        GatherShape(object, compound->getChildShape(i),
                    X_WS * ToEigen(compound->getChildTransform(i)), position_W, R_RW);
      }
      return;
    }
    default:
      break;
  }
  btVector3 center_S;
  btScalar radius_m;
  shape->getBoundingSphere(center_S, radius_m);
  bullet_shapes_.push_back(
      {object, shape, X_WS, R_RW * (X_WS * ToEigen(center_S) - position_W), radius_m});
}

void RangeSensor::Gather(const Eigen::Vector3d& position_W, const Eigen::Matrix3d& R_WR) {
  spheres_.clear();
  boxes_.clear();
  cylinders_.clear();
  meshes_.clear();
  bullet_shapes_.clear();
  balls_.clear();
  const Eigen::Matrix3d R_RW = R_WR.transpose();
  const btCollisionObjectArray& objects = world_.world().getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* object = objects[i];
    GatherShape(object, object->getCollisionShape(), ToEigen(object->getWorldTransform()),
                position_W, R_RW);
  }
}

void RangeSensor::Scan(const Eigen::Vector3d& position_W, const Eigen::Matrix3d& R_WR,
                       std::mt19937_64& rng, std::vector<Eigen::Vector3d>* points_R) {
  // A caller's bug, not user input: the culling below would turn NaN into grid indices.
  if (!position_W.allFinite() || !R_WR.allFinite()) {
    throw std::invalid_argument("RangeSensor::Scan: the robot pose is not finite");
  }
  Gather(position_W, R_WR);
  const double range_m = spec_.range_m;
  std::fill(ranges_m_.begin(), ranges_m_.end(), range_m);
  double* ranges = ranges_m_.data();
  const Eigen::Vector3d* rays = rays_R_.data();

  for (const Sphere& s : spheres_) {
    ForEachRayNear(s.center_R, s.radius_m, [&](int k) {
      ranges[k] = std::min(ranges[k], RaySphere(rays[k], s.center_R, s.radius_m));
    });
  }
  // The unrotated boxes' R_BR, applied to every ray once: the same products (so the same bits) as
  // per box and ray.
  const auto unrotated =
      std::find_if(boxes_.begin(), boxes_.end(), [](const Solid& b) { return b.unrotated; });
  if (unrotated != boxes_.end()) {
    rays_B_.resize(rays_R_.size());
    inverse_rays_B_.resize(rays_R_.size());
    for (size_t k = 0; k < rays_R_.size(); ++k) {
      rays_B_[k] = unrotated->R_BR * rays[k];
      inverse_rays_B_[k] = rays_B_[k].cwiseInverse();
    }
  }
  for (const Solid& b : boxes_) {
    if (b.unrotated) {
      ForEachRayNearSolid(b, [&](int k) {
        ranges[k] =
            std::min(ranges[k], RayBox(b.origin_B, rays_B_[k], inverse_rays_B_[k], b.half_size_m));
      });
    } else {
      ForEachRayNearSolid(b, [&](int k) {
        ranges[k] = std::min(ranges[k], RayBox(b.origin_B, b.R_BR * rays[k], b.half_size_m));
      });
    }
  }
  for (const Solid& c : cylinders_) {
    ForEachRayNearSolid(c, [&](int k) {
      ranges[k] = std::min(ranges[k], RayCylinder(c.origin_B, c.R_BR * rays[k], c.half_size_m.x(),
                                                  c.half_size_m.z()));
    });
  }
  for (const Mesh& mesh : meshes_) {
    const btVector3 from_S(mesh.origin_S.x(), mesh.origin_S.y(), mesh.origin_S.z());
    ForEachRayNear(mesh.center_R, mesh.bound_radius_m, [&](int k) {
      // The ray stops at the nearest hit so far, so the BVH walk skips everything beyond it.
      const Eigen::Vector3d to = mesh.origin_S + ranges[k] * (mesh.R_SR * rays[k]);
      NearestTriangleHit callback(from_S, btVector3(to.x(), to.y(), to.z()));
      const_cast<btBvhTriangleMeshShape*>(mesh.shape)
          ->performRaycast(&callback, from_S, callback.m_to);
      if (callback.m_hitFraction < 1.0) ranges[k] *= callback.m_hitFraction;
    });
  }
  if (!bullet_shapes_.empty()) {
    const btVector3 from_W(position_W.x(), position_W.y(), position_W.z());
    const btTransform from(btMatrix3x3::getIdentity(), from_W);
    for (const BulletShape& shape : bullet_shapes_) {
      const Eigen::Matrix3d& R = shape.X_WS.linear();
      const Eigen::Vector3d& p = shape.X_WS.translation();
      const btTransform X_WS(btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2),
                                         R(2, 0), R(2, 1), R(2, 2)),
                             btVector3(p.x(), p.y(), p.z()));
      ForEachRayNear(shape.center_R, shape.bound_radius_m, [&](int k) {
        const Eigen::Vector3d to_W = position_W + range_m * (R_WR * rays[k]);
        const btVector3 to(to_W.x(), to_W.y(), to_W.z());
        btCollisionWorld::ClosestRayResultCallback callback(from_W, to);
        callback.m_closestHitFraction = ranges[k] / range_m;  // only closer hits matter
        btCollisionWorld::rayTestSingle(from, btTransform(btMatrix3x3::getIdentity(), to),
                                        const_cast<btCollisionObject*>(shape.object), shape.shape,
                                        X_WS, callback);
        if (callback.hasHit()) {
          ranges[k] = std::min(ranges[k], callback.m_closestHitFraction * range_m);
        }
      });
    }
  }

  points_R->clear();
  points_R->reserve(rays_R_.size());
  const bool drops = spec_.dropout_probability > 0.0;
  const bool noisy = spec_.noise_stddev_m > 0.0;
  for (size_t k = 0; k < rays_R_.size(); ++k) {
    if (!(ranges[k] < range_m)) {
      ranges[k] = kInfinity;
      continue;
    }
    if (drops && Bernoulli(rng, spec_.dropout_probability)) continue;
    double measured_m = ranges[k];
    if (noisy) {
      measured_m = std::clamp(measured_m + Gaussian(rng, spec_.noise_stddev_m), 0.0, range_m);
    }
    points_R->push_back(measured_m * rays[k]);
  }
  last_faults_ = InjectSensorFaults(spec_.faults, rays_R_, rng, points_R);
}

}  // namespace oabench
