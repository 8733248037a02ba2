#include "environments/collision_world.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <limits>
#include <type_traits>
#include <vector>

#include "environments/rotation_from_to.h"

namespace oabench {
namespace {

using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

fcl::Transform3d ToFcl(const Eigen::Isometry3d& X) {
  fcl::Transform3d out = fcl::Transform3d::Identity();
  out.linear() = X.linear();
  out.translation() = X.translation();
  return out;
}

std::shared_ptr<fcl::CollisionGeometryd> MakeMesh(const MeshShape& shape) {
  auto mesh = std::make_shared<Mesh>();
  std::vector<fcl::Vector3d> vertices(shape.vertices_B.begin(), shape.vertices_B.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(shape.triangles.size());
  for (const Eigen::Vector3i& t : shape.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  mesh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  mesh->addSubModel(vertices, triangles);
  mesh->endModel();
  return mesh;
}

struct DistanceData {
  fcl::DistanceRequestd request;
  double min_distance = std::numeric_limits<double>::infinity();
};

// Broad-phase distance callback: keeps the running minimum and hands it back as `dist`, which
// the manager uses to skip every object whose AABB lies farther than that.
bool DistanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                      double& dist) {
  auto* d = static_cast<DistanceData*>(data);
  fcl::DistanceResultd result;
  result.min_distance = d->min_distance;
  fcl::distance(o1, o2, d->request, result);
  d->min_distance = std::min(d->min_distance, result.min_distance);
  dist = d->min_distance;
  return d->min_distance <= 0.0;  // touching: nothing can be closer, stop
}

struct CollisionData {
  fcl::CollisionRequestd request;
  bool collides = false;
};

bool CollisionCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* d = static_cast<CollisionData*>(data);
  if (d->collides) return true;
  fcl::CollisionResultd result;
  fcl::collide(o1, o2, d->request, result);
  d->collides = result.isCollision();
  return d->collides;
}

}  // namespace

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  // Query shapes, reused from call to call so the hot paths allocate nothing: their size and
  // pose are rewritten in place. This makes the const queries unsafe to call from two threads
  // on one world; each episode owns its own world.
  std::shared_ptr<fcl::Sphered> sphere = std::make_shared<fcl::Sphered>(1.0);
  std::shared_ptr<fcl::Capsuled> capsule = std::make_shared<fcl::Capsuled>(1.0, 1.0);
  std::unique_ptr<fcl::CollisionObjectd> sphere_object =
      std::make_unique<fcl::CollisionObjectd>(sphere);
  std::unique_ptr<fcl::CollisionObjectd> capsule_object =
      std::make_unique<fcl::CollisionObjectd>(capsule);

  void Add(std::shared_ptr<fcl::CollisionGeometryd> geometry, const fcl::Transform3d& X_WB) {
    objects.push_back(std::make_unique<fcl::CollisionObjectd>(std::move(geometry), X_WB));
    objects.back()->computeAABB();
  }

  fcl::CollisionObjectd* PlaceSphere(const Eigen::Vector3d& center_W, double radius_m) {
    if (sphere->radius != radius_m) {
      sphere->radius = radius_m;
      sphere->computeLocalAABB();
    }
    sphere_object->setTransform(fcl::Transform3d(Eigen::Translation3d(center_W)));
    sphere_object->computeAABB();
    return sphere_object.get();
  }

  bool Collides(fcl::CollisionObjectd* query) {
    CollisionData data;
    manager.collide(query, &data, CollisionCallback);
    return data.collides;
  }
};

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  for (const Obstacle& obstacle : scene.obstacles) {
    const fcl::Transform3d X_WB = ToFcl(obstacle.X_WB);
    std::visit(
        [&](const auto& shape) {
          using T = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<T, BoxShape>) {
            impl_->Add(std::make_shared<fcl::Boxd>(shape.size_m), X_WB);
          } else if constexpr (std::is_same_v<T, SphereShape>) {
            impl_->Add(std::make_shared<fcl::Sphered>(shape.radius_m), X_WB);
          } else if constexpr (std::is_same_v<T, CylinderShape>) {
            impl_->Add(std::make_shared<fcl::Cylinderd>(shape.radius_m, shape.height_m), X_WB);
          } else if constexpr (std::is_same_v<T, PointsShape>) {
            // One geometry shared by every point; only the poses differ.
            const auto point = std::make_shared<fcl::Sphered>(kPointObstacleRadius_m);
            for (const Eigen::Vector3d& p_W : shape.points_W) {
              impl_->Add(point, fcl::Transform3d(Eigen::Translation3d(p_W)));
            }
          } else {
            impl_->Add(MakeMesh(shape), X_WB);
          }
        },
        obstacle.shape);
  }
  std::vector<fcl::CollisionObjectd*> raw;
  raw.reserve(impl_->objects.size());
  for (const auto& object : impl_->objects) raw.push_back(object.get());
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
}

CollisionWorld::~CollisionWorld() = default;

double CollisionWorld::Clearance(const Eigen::Vector3d& center_W, double radius_m) const {
  if (impl_->objects.empty()) return std::numeric_limits<double>::infinity();
  DistanceData data;
  impl_->manager.distance(impl_->PlaceSphere(center_W, radius_m), &data, DistanceCallback);
  // FCL's unsigned distance reports any overlap as -1, which is no depth: say 0. (Its signed
  // distance would give a depth, but FCL 0.7 loops forever on concentric spheres with it.)
  return std::max(data.min_distance, 0.0);
}

bool CollisionWorld::SphereCollides(const Eigen::Vector3d& center_W, double radius_m) const {
  if (impl_->objects.empty()) return false;
  return impl_->Collides(impl_->PlaceSphere(center_W, radius_m));
}

bool CollisionWorld::SweptSphereCollides(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                                         double radius_m) const {
  if (impl_->objects.empty()) return false;
  const Eigen::Vector3d segment = to_W - from_W;
  const double length = segment.norm();
  if (!(length > 0.0)) return SphereCollides(from_W, radius_m);
  Impl& impl = *impl_;
  impl.capsule->radius = radius_m;
  impl.capsule->lz = length;
  impl.capsule->computeLocalAABB();
  // FCL's capsule lies along its local z axis, centred on its origin.
  const Eigen::Quaterniond q = RotationFromTo(Eigen::Vector3d::UnitZ(), segment / length);
  fcl::Transform3d X_WC = fcl::Transform3d::Identity();
  X_WC.linear() = q.toRotationMatrix();
  X_WC.translation() = 0.5 * (from_W + to_W);
  impl.capsule_object->setTransform(X_WC);
  impl.capsule_object->computeAABB();
  return impl.Collides(impl.capsule_object.get());
}

}  // namespace oabench
