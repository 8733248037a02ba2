#include "environments/bullet_world.h"

#include <btBulletCollisionCommon.h>

#include <type_traits>
#include <vector>

namespace oabench {
namespace {

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.rotation();
  const btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                          R(2, 2));
  return btTransform(basis, ToBt(X.translation()));
}

}  // namespace

struct BulletWorld::Impl {
  // Declared before the world so that they outlive it: its destructor still reads its objects.
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;  // before the shapes that read them
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  // Small pools: this world only answers ray casts (contacts are FCL's, CollisionWorld), which
  // take no contact manifolds or collision algorithms from them, and Bullet allocates from the
  // heap beyond a pool anyway. The default 4096 + 4096 elements are megabytes that the
  // constructor writes whole: in a 10 s closed-room episode, 10% of the time went to that write
  // and its page faults.
  static btDefaultCollisionConstructionInfo SmallPools() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 16;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 16;
    return info;
  }
  btDefaultCollisionConfiguration configuration{SmallPools()};
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};

  // Takes ownership of `shape` and returns it, typed.
  template <typename Shape>
  Shape* Own(std::unique_ptr<Shape> shape) {
    Shape* raw = shape.get();
    shapes.push_back(std::move(shape));
    return raw;
  }

  void Add(btCollisionShape* shape, const btTransform& X_WB, int obstacle_index) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape);
    object->setWorldTransform(X_WB);
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    object->setUserIndex(obstacle_index);
    world.addCollisionObject(object.get());
    objects.push_back(std::move(object));
  }

  btCollisionShape* MakeShape(const BoxShape& box) {
    auto* shape = Own(std::make_unique<btBoxShape>(ToBt(0.5 * box.size_m)));
    shape->setMargin(0.0);  // Bullet's box is exact either way; zero keeps its AABB tight.
    return shape;
  }
  btCollisionShape* MakeShape(const SphereShape& sphere) {
    return Own(std::make_unique<btSphereShape>(sphere.radius_m));
  }
  btCollisionShape* MakeShape(const CylinderShape& cylinder) {
    auto* shape = Own(std::make_unique<btCylinderShapeZ>(
        btVector3(cylinder.radius_m, cylinder.radius_m, 0.5 * cylinder.height_m)));
    // A nonzero margin rounds the rims of a Bullet cylinder; with zero it is the exact solid.
    shape->setMargin(0.0);
    return shape;
  }
  btCollisionShape* MakeShape(const MeshShape& mesh) {
    // Four-component vertices are btVector3, so the mesh keeps double precision.
    auto triangles = std::make_unique<btTriangleMesh>(/*use32bitIndices=*/true,
                                                      /*use4componentVertices=*/true);
    for (const Eigen::Vector3i& t : mesh.triangles) {
      triangles->addTriangle(ToBt(mesh.vertices_B[t[0]]), ToBt(mesh.vertices_B[t[1]]),
                             ToBt(mesh.vertices_B[t[2]]));
    }
    auto* shape = Own(std::make_unique<btBvhTriangleMeshShape>(
        triangles.get(), /*useQuantizedAabbCompression=*/true));
    meshes.push_back(std::move(triangles));
    return shape;
  }
  // Every point is a child sphere of one compound (all children share a single sphere shape),
  // whose own AABB tree lets a ray skip the points it cannot reach.
  btCollisionShape* MakeShape(const PointsShape& points) {
    auto* sphere = Own(std::make_unique<btSphereShape>(kPointObstacleRadius_m));
    auto* compound = Own(std::make_unique<btCompoundShape>(
        /*enableDynamicAabbTree=*/true, static_cast<int>(points.points_W.size())));
    for (const Eigen::Vector3d& p_W : points.points_W) {
      compound->addChildShape(btTransform(btMatrix3x3::getIdentity(), ToBt(p_W)), sphere);
    }
    return compound;
  }
};

BulletWorld::BulletWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  for (int i = 0; i < static_cast<int>(scene.obstacles.size()); ++i) {
    const Obstacle& obstacle = scene.obstacles[i];
    std::visit(
        [&](const auto& shape) {
          using Shape = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<Shape, PointsShape>) {
            // Points are given in the world, so the compound sits at the world origin.
            if (shape.points_W.empty()) return;
            impl_->Add(impl_->MakeShape(shape), btTransform::getIdentity(), i);
          } else if constexpr (std::is_same_v<Shape, MeshShape>) {
            if (shape.triangles.empty()) return;  // Bullet cannot build a tree over nothing
            impl_->Add(impl_->MakeShape(shape), ToBt(obstacle.X_WB), i);
          } else {
            impl_->Add(impl_->MakeShape(shape), ToBt(obstacle.X_WB), i);
          }
        },
        obstacle.shape);
  }
}

BulletWorld::~BulletWorld() = default;

btCollisionWorld& BulletWorld::world() const { return impl_->world; }

}  // namespace oabench
