#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace oabench::orm {

// How step 9 of Appendix A reads "the intersection points of consecutive circles lie in T"
// (README-selector.md explains the readings and gives their measured disagreement with an exact
// coverage check).
enum class HoleRule {
  // Default. Consecutive discs T_a, T_b point at a hole where their circles meet inside T, on the
  // axis side (within the wedge between the rays xc->a and xc->b); for discs that do not meet,
  // at the point between them nearest that place. The cluster is open when such a point is
  // inside T and no other disc of the cluster covers it (a hole is a place no disc covers), or
  // when no disc covers xc itself (the hole in the middle of fig. 6.2 (c)).
  kUncoveredIntersection,
  // The thesis' words taken literally: both intersection points of T_a and T_b lie inside T.
  kThesisLiteral,
  // kUncoveredIntersection plus, as further candidate hole points, the places just inside T's
  // border beside each crossing of a circle T_i with T's circle. Not in the thesis; closer to the
  // exact coverage answer (measured in tunnel_check_test).
  kWithBorderPoints,
};

// Reusable buffers of ClusterBlocks (no allocation per call in steady state).
struct ClusterScratch {
  std::vector<double> angle;
  std::vector<int> order;
  std::vector<uint64_t> keys;     // the atan2 keys of near-tied runs
  std::vector<int> order_buffer;  // StableSortByKey's working space for order
  std::vector<int> cell_start;
  std::vector<int> cell_cursor;
  std::vector<int> cell_points;
};

// The tunnel check of thesis Appendix A (spec section 2): can a sphere of radius R move along the
// segment pa = 0 (the robot) -> pb? Prepare() builds a spatial hash of one step's points once;
// each IsReachable() then visits only the hash cells along its segment. All buffers are reused.
class TunnelChecker {
 public:
  // Builds the spatial hash of the step's points (robot frame). The span must stay valid until the
  // next Prepare().
  void Prepare(std::span<const Eigen::Vector3d> points_R, double radius_m);

  // POSITIVE (true) when no cluster of the points near the segment 0 -> pb_R blocks the tunnel.
  bool IsReachable(const Eigen::Vector3d& pb_R);

  // True when some prepared point lies strictly closer than distance_m (at most 3R) to p_R: the
  // robot centred at p_R would overlap an obstacle point's C-obstacle ("does the robot fit at
  // p_R" for distance_m = R). Uses the same spatial hash.
  bool HasPointWithin(const Eigen::Vector3d& p_R, double distance_m) const;

  // Statistics of the last IsReachable(), for tests and debugging.
  int last_near_points() const { return static_cast<int>(near_.size()); }  // |L'|
  int last_clusters() const { return last_clusters_; }
  int last_blocking_cluster() const { return last_blocking_cluster_; }  // -1 when none

  // The near set L' of the last query (indices into the prepared points) and each one's cluster
  // id (0..last_clusters()-1).
  std::span<const int> last_near_indices() const { return near_; }
  std::span<const int> last_cluster_of() const { return cluster_of_; }

  // The thesis' per-cluster test on already projected points (plane A, axis point at the origin,
  // robot radius R): true when the cluster blocks. Exposed for the comparison with an exact
  // coverage check in the tests.
  static bool ClusterBlocks(std::span<const Eigen::Vector2d> projected, double radius_m,
                            HoleRule rule, ClusterScratch* scratch);

  void set_hole_rule(HoleRule rule) { hole_rule_ = rule; }
  HoleRule hole_rule() const { return hole_rule_; }

 private:
  void CollectNear(const Eigen::Vector3d& pb_R);
  void Cluster();
  int Find(int a);
  void Union(int a, int b);

  HoleRule hole_rule_ = HoleRule::kUncoveredIntersection;
  std::span<const Eigen::Vector3d> points_;
  double radius_m_ = 0.3;
  // Spatial hash of the step's points: cell size 3R, buckets by hashed cell coordinates, CSR.
  double cell_m_ = 0.9;
  double max_point_norm2_ = 0.0;  // of the prepared points
  uint32_t bucket_mask_ = 0;
  std::vector<int> bucket_start_;  // size buckets + 1
  std::vector<int> bucket_points_;
  std::vector<uint32_t> point_bucket_;
  std::vector<uint32_t> bucket_stamp_;
  uint32_t stamp_ = 0;
  // Per query.
  std::vector<int> near_;        // L' as indices into points_
  std::vector<int> parent_;      // union-find over near_
  std::vector<int> cluster_of_;  // per near_ entry
  // Local grid over L' for the clustering (cell size 2R / sqrt(3), open addressing).
  std::vector<uint64_t> local_table_key_;
  std::vector<int> local_table_cell_;
  std::vector<uint32_t> local_table_stamp_;  // a slot is in use when it holds local_stamp_
  uint32_t local_stamp_ = 0;
  struct CellCoord {
    int x, y, z;
  };
  std::vector<CellCoord> cell_coord_;  // integer coordinates of each local cell
  std::vector<uint64_t> cell_key_;
  std::vector<int> cell_head_;            // first member (index into near_) of each local cell
  std::vector<Eigen::Vector3d> cell_lo_;  // bounding box of each local cell's members
  std::vector<Eigen::Vector3d> cell_hi_;
  std::vector<int> member_next_;  // next member of the same local cell, -1 at the end
  std::vector<int> cluster_size_;
  std::vector<int> members_;       // near_ entries grouped by cluster
  std::vector<int> member_begin_;  // per cluster
  std::vector<Eigen::Vector2d> projected_;
  ClusterScratch scratch_;
  int last_clusters_ = 0;
  int last_blocking_cluster_ = -1;
};

}  // namespace oabench::orm
