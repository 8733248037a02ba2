#include "algorithms/orm/tunnel_check.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "algorithms/orm/floor_to_int.h"
#include "algorithms/orm/pseudo_angle.h"
#include "algorithms/orm/stable_sort_by_key.h"

namespace oabench::orm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

uint32_t HashCell(int64_t x, int64_t y, int64_t z) {
  const uint64_t h = static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                     static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^
                     static_cast<uint64_t>(z) * 0x165667B19E3779F9ull;
  return static_cast<uint32_t>((h ^ (h >> 29)) * 0xBF58476D1CE4E5B9ull >> 32);
}

constexpr int64_t kKeyBias = int64_t{1} << 20;

uint64_t PackKey(int64_t x, int64_t y, int64_t z) {
  return (static_cast<uint64_t>(x + kKeyBias) << 42) | (static_cast<uint64_t>(y + kKeyBias) << 21) |
         static_cast<uint64_t>(z + kKeyBias);
}

// splitmix64's finaliser: every key bit reaches the low bits the table mask keeps (a plain
// multiplicative hash lets cells one apart in x collide).
uint32_t HashKey(uint64_t key) {
  key ^= key >> 30;
  key *= 0xBF58476D1CE4E5B9ull;
  key ^= key >> 27;
  key *= 0x94D049BB133111EBull;
  key ^= key >> 31;
  return static_cast<uint32_t>(key);
}

// Beyond this many samples along one segment, CollectNear tests every point instead.
constexpr double kMaxNearSamples = 65536.0;

uint32_t NextPowerOfTwo(uint32_t n) {
  uint32_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Restricts the open interval (*lo, *hi) of t to {t : c0 + t * c1 >= 0}.
void RestrictHalfLine(double c0, double c1, double* lo, double* hi) {
  if (c1 > 0.0) {
    *lo = std::max(*lo, -c0 / c1);
  } else if (c1 < 0.0) {
    *hi = std::min(*hi, -c0 / c1);
  } else if (c0 < 0.0) {
    *hi = *lo;  // empty
  }
}

// A grid over [-2R, 2R]^2 (where L''s projections lie) for the coverage queries of step 9. Its
// cells have a diagonal just below R, so any point in the query's own cell covers the query: in a
// dense cluster the answer usually comes from the first cell looked at.
constexpr int kGrid = 6;
constexpr double kGridCellPerR = 0.70710678 * (1.0 - 1e-9);  // cell side / R, times sqrt 2 < 1

// A multiplication by the reciprocal (hoisted out of the loops once inlined) instead of a
// division: any monotone map from coordinates to cells gives the same coverage answers, since a
// query looks at every cell between those of q - R and q + R.
int GridCell(double v, double radius_m) {
  const int c =
      static_cast<int>(FloorToInt((v + 2.0 * radius_m) * (1.0 / (kGridCellPerR * radius_m))));
  return std::clamp(c, 0, kGrid - 1);
}

void BuildCoverageGrid(std::span<const Eigen::Vector2d> projected, double radius_m,
                       ClusterScratch* s) {
  s->cell_start.assign(kGrid * kGrid + 1, 0);
  s->cell_points.resize(projected.size());
  for (const auto& p : projected) {
    ++s->cell_start[GridCell(p.x(), radius_m) * kGrid + GridCell(p.y(), radius_m) + 1];
  }
  for (int c = 0; c < kGrid * kGrid; ++c) s->cell_start[c + 1] += s->cell_start[c];
  s->cell_cursor.assign(s->cell_start.begin(), s->cell_start.end() - 1);
  for (int k = 0; k < static_cast<int>(projected.size()); ++k) {
    const auto& p = projected[k];
    const int c = GridCell(p.x(), radius_m) * kGrid + GridCell(p.y(), radius_m);
    s->cell_points[s->cell_cursor[c]++] = k;
  }
}

bool CellCovers(int c, const Eigen::Vector2d& q, std::span<const Eigen::Vector2d> projected,
                double limit2, const ClusterScratch& s) {
  for (int k = s.cell_start[c]; k < s.cell_start[c + 1]; ++k) {
    if ((projected[s.cell_points[k]] - q).squaredNorm() < limit2) return true;
  }
  return false;
}

// Is q strictly inside some disc of radius R around the projected points? Points exactly R away
// (the two circles q was computed from) do not count.
bool Covered(const Eigen::Vector2d& q, std::span<const Eigen::Vector2d> projected, double radius_m,
             const ClusterScratch& s) {
  const double limit2 = radius_m * radius_m * (1.0 - 1e-9);
  const int qx = GridCell(q.x(), radius_m);
  const int qy = GridCell(q.y(), radius_m);
  if (CellCovers(qx * kGrid + qy, q, projected, limit2, s)) return true;
  const int x0 = GridCell(q.x() - radius_m, radius_m);
  const int x1 = GridCell(q.x() + radius_m, radius_m);
  const int y0 = GridCell(q.y() - radius_m, radius_m);
  const int y1 = GridCell(q.y() + radius_m, radius_m);
  for (int x = x0; x <= x1; ++x) {
    for (int y = y0; y <= y1; ++y) {
      if (x == qx && y == qy) continue;
      if (CellCovers(x * kGrid + y, q, projected, limit2, s)) return true;
    }
  }
  return false;
}

// Step 9 for one pair of angularly consecutive projected points a -> b (b counter-clockwise of
// a by less than pi): does the pair point at a hole in T?
bool PairLeavesHole(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    std::span<const Eigen::Vector2d> projected, double radius_m, HoleRule rule,
                    const ClusterScratch& scratch) {
  const Eigen::Vector2d ab = b - a;
  const double ab2 = ab.squaredNorm();
  if (ab2 <= 1e-24) return false;  // one disc twice: no pair of circles
  const double r2 = radius_m * radius_m;
  const Eigen::Vector2d m = 0.5 * (a + b);
  const Eigen::Vector2d n = Eigen::Vector2d(-ab.y(), ab.x()) / std::sqrt(ab2);
  // Points m + t n on the bisector are sqrt(ab2/4 + t^2) from a and from b: the circles meet at
  // t = +-h, and the bisector is free of both discs for |t| > h (for every t when h2 < 0).
  const double h2 = r2 - 0.25 * ab2;
  if (rule == HoleRule::kThesisLiteral) {
    if (h2 < 0.0) return false;  // the circles do not intersect: no intersection pair
    const double h = std::sqrt(h2);
    return (m + h * n).squaredNorm() < r2 && (m - h * n).squaredNorm() < r2;
  }
  // Inside T (open): |m + t n|^2 < R^2.
  const double mn = m.dot(n);
  const double disc = mn * mn - m.squaredNorm() + r2;
  if (disc <= 0.0) return false;
  const double s = std::sqrt(disc);
  double lo = -mn - s;
  double hi = -mn + s;
  // Inside the wedge between the rays to a and to b: cross(a, x) >= 0 and cross(x, b) >= 0.
  RestrictHalfLine(Cross(a, m), Cross(a, n), &lo, &hi);
  RestrictHalfLine(Cross(m, b), Cross(n, b), &lo, &hi);
  if (!(lo < hi)) return false;
  // The candidate hole points: in each piece of (lo, hi) free of T_a and T_b, the point nearest
  // the pair (the intersection point itself when it lies inside T and the wedge).
  const double margin = std::min(1e-6 * radius_m, 0.5 * (hi - lo));
  auto free_at = [&](double t) { return !Covered(m + t * n, projected, radius_m, scratch); };
  if (h2 < 0.0) return free_at(std::clamp(0.0, lo + margin, hi - margin));
  const double h = std::sqrt(h2);
  if (hi > h && free_at(lo >= h ? lo + margin : h)) return true;
  if (lo < -h && free_at(hi <= -h ? hi - margin : -h)) return true;
  return false;
}

// The sort key of the angular order as first written: atan2 quantised to 32 bits (about
// 1.5e-9 rad), then the index.
uint64_t AngleKey(const Eigen::Vector2d& v, int index) {
  constexpr double kToKey = 4294967295.0 / kTwoPi;
  const auto q = static_cast<uint64_t>((std::atan2(v.y(), v.x()) + std::numbers::pi) * kToKey);
  return (q << 32) | static_cast<uint32_t>(index);
}

}  // namespace

bool TunnelChecker::ClusterBlocks(std::span<const Eigen::Vector2d> projected, double radius_m,
                                  HoleRule rule, ClusterScratch* scratch) {
  const int k = static_cast<int>(projected.size());
  // One or two discs of radius R cannot cover a disc of radius R (unless one sits on xc, a case
  // of measure zero that the test below would not see either), and their "polygon" has no
  // interior: the thesis' step 7 says POSITIVE.
  if (k < 3) return false;
  std::vector<double>& angle = scratch->angle;
  std::vector<int>& order = scratch->order;
  std::vector<uint64_t>& keys = scratch->keys;
  angle.resize(k);
  order.resize(k);
  keys.resize(k);
  const double on_axis2 = 1e-24 * radius_m * radius_m;
  // Angular order without atan2: the pseudo-angle (PseudoAngle) increases with the angle, so the
  // order by it is the order by angle (stable: ties by index). Where two pseudo-angles are closer
  // than kTie the order is settled by the atan2 key of the rule as first written (the angle
  // quantised to 32 bits, then the index), so the order is that rule's exactly: kTie is far above
  // that quantisation step (about 1.5e-9 rad), and elements kTie apart in pseudo-angle are more
  // than kTie apart in angle.
  for (int i = 0; i < k; ++i) {
    // A point projected onto xc itself has no angle; its disc is T itself, which it covers.
    if (projected[i].squaredNorm() <= on_axis2) return true;
    angle[i] = PseudoAngle(projected[i]);
    order[i] = i;
  }
  StableSortByKey(&order, &scratch->order_buffer, [&](int i) { return angle[i]; });
  constexpr double kTie = 1e-8;
  for (int i = 0; i + 1 < k;) {
    int end = i + 1;  // [i, end): a run of near-equal pseudo-angles
    while (end < k && angle[order[end]] - angle[order[end - 1]] < kTie) ++end;
    if (end - i > 1) {
      uint64_t* run = keys.data() + i;
      for (int r = i; r < end; ++r) keys[r] = AngleKey(projected[order[r]], order[r]);
      std::sort(run, run + (end - i));
      for (int r = i; r < end; ++r) order[r] = static_cast<int>(keys[r] & 0xffffffffu);
    }
    i = end;
  }
  // Step 7: the polygon through the points in angular order contains xc exactly when no angular
  // gap between consecutive points reaches pi (a gap of pi or more puts xc outside or on it).
  // The sign of the cross product says which side of pi a gap is on; only where it is near 0
  // (a gap near 0, pi or 2 pi) are the angles themselves compared.
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector2d& a = projected[order[i]];
    const Eigen::Vector2d& b = projected[order[i + 1 < k ? i + 1 : 0]];
    const double cross = Cross(a, b);
    if (cross * cross > 1e-18 * a.squaredNorm() * b.squaredNorm()) {
      if (cross < 0.0) return false;
      continue;
    }
    const double from = std::atan2(a.y(), a.x());
    const double to = std::atan2(b.y(), b.x()) + (i + 1 < k ? 0.0 : kTwoPi);
    if (to - from >= std::numbers::pi) return false;
  }
  // Steps 8-9: a pair of consecutive discs that points at a hole in T opens the cluster.
  if (rule != HoleRule::kThesisLiteral) {
    BuildCoverageGrid(projected, radius_m, scratch);
    // The hole of fig. 6.2 (c) in the middle: the axis point itself is free of every disc.
    if (!Covered(Eigen::Vector2d::Zero(), projected, radius_m, *scratch)) return false;
    if (rule == HoleRule::kWithBorderPoints) {
      // Free crescents along T's border: just inside T, beside each place where a circle T_i
      // crosses T's circle (at +-acos(d / 2R) from the direction of its centre), on the side away
      // from T_i.
      for (int i = 0; i < k; ++i) {
        const Eigen::Vector2d& c = projected[i];
        const double d = c.norm();
        if (d >= 2.0 * radius_m) continue;
        const double base = std::atan2(c.y(), c.x());
        const double half = std::acos(d / (2.0 * radius_m)) + 1e-6;
        for (const double a : {base - half, base + half}) {
          const Eigen::Vector2d q =
              radius_m * (1.0 - 1e-6) * Eigen::Vector2d(std::cos(a), std::sin(a));
          if (!Covered(q, projected, radius_m, *scratch)) return false;
        }
      }
    }
  }
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector2d& a = projected[order[i]];
    const Eigen::Vector2d& b = projected[order[(i + 1) % k]];
    if (PairLeavesHole(a, b, projected, radius_m, rule, *scratch)) return false;
  }
  return true;
}

bool TunnelChecker::HasPointWithin(const Eigen::Vector3d& p_R, double distance_m) const {
  // distance_m <= cell side: every point that close lies in one of the 27 cells around p_R's.
  const double inv = 1.0 / cell_m_;
  const int64_t cx = FloorToInt(p_R.x() * inv);
  const int64_t cy = FloorToInt(p_R.y() * inv);
  const int64_t cz = FloorToInt(p_R.z() * inv);
  const double limit2 = distance_m * distance_m;
  for (int64_t dx = -1; dx <= 1; ++dx) {
    for (int64_t dy = -1; dy <= 1; ++dy) {
      for (int64_t dz = -1; dz <= 1; ++dz) {
        const uint32_t b = HashCell(cx + dx, cy + dy, cz + dz) & bucket_mask_;
        for (int k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
          if ((points_[bucket_points_[k]] - p_R).squaredNorm() < limit2) return true;
        }
      }
    }
  }
  return false;
}

void TunnelChecker::Prepare(std::span<const Eigen::Vector3d> points_R, double radius_m) {
  points_ = points_R;
  radius_m_ = radius_m;
  // A point within 2R of the segment lies within 2R + h/2 of a sample taken every h = 1.5R along
  // it; with cells of 3R > 2.75R it is in one of the 27 cells around that sample's cell.
  cell_m_ = 3.0 * radius_m;
  const int n = static_cast<int>(points_R.size());
  const uint32_t buckets = NextPowerOfTwo(std::max<uint32_t>(64, 2 * static_cast<uint32_t>(n)));
  bucket_mask_ = buckets - 1;
  bucket_start_.assign(buckets + 1, 0);
  point_bucket_.resize(n);
  bucket_points_.resize(n);
  if (bucket_stamp_.size() != buckets) {
    bucket_stamp_.assign(buckets, 0);
    stamp_ = 0;
  }
  const double inv = 1.0 / cell_m_;
  max_point_norm2_ = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d& p = points_R[k];
    max_point_norm2_ = std::max(max_point_norm2_, p.squaredNorm());
    const uint32_t b =
        HashCell(FloorToInt(p.x() * inv), FloorToInt(p.y() * inv), FloorToInt(p.z() * inv)) &
        bucket_mask_;
    point_bucket_[k] = b;
    ++bucket_start_[b];
  }
  // bucket_start_[b] becomes the end of bucket b; filling backwards moves it down to the start,
  // and a bucket's points come out in increasing index order (no second pass to restore).
  for (uint32_t b = 1; b < buckets; ++b) bucket_start_[b] += bucket_start_[b - 1];
  bucket_start_[buckets] = n;
  for (int k = n - 1; k >= 0; --k) bucket_points_[--bucket_start_[point_bucket_[k]]] = k;
}

void TunnelChecker::CollectNear(const Eigen::Vector3d& pb_R) {
  near_.clear();
  const double length2 = pb_R.squaredNorm();
  if (!(length2 > 0.0)) return;
  if (++stamp_ == 0) {  // wrapped: forget every old stamp
    std::fill(bucket_stamp_.begin(), bucket_stamp_.end(), 0);
    stamp_ = 1;
  }
  const double length = std::sqrt(length2);
  const double near2 = 4.0 * radius_m_ * radius_m_;
  const double step = 1.5 * radius_m_;
  // No point projects beyond the farthest point's distance, so the samples stop there (exact:
  // the later ones would find nothing new). Absurd inputs (a radius of 1e-300 m, points at
  // 1e300 m) would still need more samples than there are points to test: then every point is
  // tested directly, in index order (found by the orm_step fuzz target).
  const double reach = std::min(length, std::sqrt(max_point_norm2_) + 2.0 * radius_m_ + step);
  const double sample_count = std::ceil(reach / step) + 1.0;
  if (!(sample_count <= kMaxNearSamples)) {
    for (int k = 0; k < static_cast<int>(points_.size()); ++k) {
      const Eigen::Vector3d& p = points_[k];
      const double along = p.dot(pb_R) / length2;
      if (along < 0.0 || along > 1.0) continue;
      if ((p - along * pb_R).squaredNorm() < near2) near_.push_back(k);
    }
    return;
  }
  const int samples = static_cast<int>(sample_count);
  const double inv = 1.0 / cell_m_;
  for (int s = 0; s < samples; ++s) {
    const double t = std::min(1.0, s * step / length);
    const Eigen::Vector3d c = t * pb_R;
    const int64_t cx = FloorToInt(c.x() * inv);
    const int64_t cy = FloorToInt(c.y() * inv);
    const int64_t cz = FloorToInt(c.z() * inv);
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        for (int64_t dz = -1; dz <= 1; ++dz) {
          const uint32_t b = HashCell(cx + dx, cy + dy, cz + dz) & bucket_mask_;
          if (bucket_stamp_[b] == stamp_) continue;
          bucket_stamp_[b] = stamp_;
          for (int q = bucket_start_[b]; q < bucket_start_[b + 1]; ++q) {
            const int k = bucket_points_[q];
            const Eigen::Vector3d& p = points_[k];
            // Step 1: the projection falls on the segment and the point is within 2R of it.
            const double along = p.dot(pb_R) / length2;
            if (along < 0.0 || along > 1.0) continue;
            if ((p - along * pb_R).squaredNorm() < near2) near_.push_back(k);
          }
        }
      }
    }
  }
}

int TunnelChecker::Find(int a) {
  while (parent_[a] != a) {
    parent_[a] = parent_[parent_[a]];
    a = parent_[a];
  }
  return a;
}

void TunnelChecker::Union(int a, int b) {
  a = Find(a);
  b = Find(b);
  if (a == b) return;
  if (a < b) {
    parent_[b] = a;
  } else {
    parent_[a] = b;
  }
}

void TunnelChecker::Cluster() {
  // Step 2: clusters are the connected components of "closer than 2R". Local cells of side
  // 2R / sqrt(3) have a diagonal below 2R, so a cell's members are one cluster at once; two points
  // closer than 2R are at most two cells apart on every axis. The components do not depend on
  // the order in which pairs are joined (the root is the smallest member), so any pair order
  // gives the same clusters.
  const int n = static_cast<int>(near_.size());
  parent_.resize(n);
  member_next_.resize(n);
  cluster_of_.resize(n);
  for (int a = 0; a < n; ++a) parent_[a] = a;
  const double side = 2.0 * radius_m_ / std::sqrt(3.0) * (1.0 - 1e-12);
  const double inv = 1.0 / side;
  // Open addressing with a stamp per slot (a slot is in use when it holds this query's stamp):
  // no clearing per query. The table only grows.
  const uint32_t table = NextPowerOfTwo(std::max(16, 2 * n));
  const uint32_t mask = table - 1;
  if (local_table_stamp_.size() < table) {
    local_table_key_.resize(table);
    local_table_cell_.resize(table);
    local_table_stamp_.assign(table, 0);
    local_stamp_ = 0;
  }
  if (++local_stamp_ == 0) {
    std::fill(local_table_stamp_.begin(), local_table_stamp_.end(), 0);
    local_stamp_ = 1;
  }
  auto find_slot = [&](uint64_t key) {
    uint32_t slot = HashKey(key) & mask;
    while (local_table_stamp_[slot] == local_stamp_ && local_table_key_[slot] != key) {
      slot = (slot + 1) & mask;
    }
    return slot;
  };
  cell_key_.clear();
  cell_head_.clear();
  cell_coord_.clear();
  for (int a = 0; a < n; ++a) {
    const Eigen::Vector3d& p = points_[near_[a]];
    const int64_t cx = FloorToInt(p.x() * inv);
    const int64_t cy = FloorToInt(p.y() * inv);
    const int64_t cz = FloorToInt(p.z() * inv);
    const uint64_t key = PackKey(cx, cy, cz);
    const uint32_t slot = find_slot(key);
    if (local_table_stamp_[slot] != local_stamp_) {
      local_table_stamp_[slot] = local_stamp_;
      local_table_key_[slot] = key;
      local_table_cell_[slot] = static_cast<int>(cell_key_.size());
      cell_key_.push_back(key);
      cell_head_.push_back(a);
      cell_coord_.push_back({static_cast<int>(cx), static_cast<int>(cy), static_cast<int>(cz)});
      member_next_[a] = -1;
    } else {
      const int cell = local_table_cell_[slot];
      member_next_[a] = cell_head_[cell];
      Union(cell_head_[cell], a);
      cell_head_[cell] = a;
    }
  }
  const double near2 = 4.0 * radius_m_ * radius_m_;
  const int cells = static_cast<int>(cell_key_.size());
  // Each cell's bounding box: two cells whose boxes are 2R or more apart hold no close pair, so
  // their members need no comparison (most pairs two cells apart in a dense scene).
  cell_lo_.resize(cells);
  cell_hi_.resize(cells);
  for (int c = 0; c < cells; ++c) {
    cell_lo_[c] = cell_hi_[c] = points_[near_[cell_head_[c]]];
    for (int a = member_next_[cell_head_[c]]; a >= 0; a = member_next_[a]) {
      cell_lo_[c] = cell_lo_[c].cwiseMin(points_[near_[a]]);
      cell_hi_[c] = cell_hi_[c].cwiseMax(points_[near_[a]]);
    }
  }
  // Joins cells c and d when some member pair is closer than 2R.
  auto join = [&](int c, int d) {
    if (Find(cell_head_[c]) == Find(cell_head_[d])) return;
    const Eigen::Vector3d gap = (cell_lo_[d] - cell_hi_[c])
                                    .cwiseMax(cell_lo_[c] - cell_hi_[d])
                                    .cwiseMax(Eigen::Vector3d::Zero());
    if (gap.squaredNorm() >= near2) return;
    for (int a = cell_head_[c]; a >= 0; a = member_next_[a]) {
      const Eigen::Vector3d& p = points_[near_[a]];
      for (int b = cell_head_[d]; b >= 0; b = member_next_[b]) {
        if ((points_[near_[b]] - p).squaredNorm() < near2) {
          Union(a, b);
          return;
        }
      }
    }
  };
  // Two passes: the face/edge/corner neighbours (offsets of at most 1) first, which in a dense
  // scene join almost everything, then the cells two apart, most of which then share a root.
  // With few cells (a dense L' packs thousands of points into tens of cells) every pair of cells
  // is looked at directly, which is cheaper than 62 hash probes per cell.
  constexpr int kAllPairsCells = 96;
  for (int pass = 0; pass < 2; ++pass) {
    if (cells <= kAllPairsCells) {
      for (int c = 0; c < cells; ++c) {
        const CellCoord& u = cell_coord_[c];
        for (int d = c + 1; d < cells; ++d) {
          const CellCoord& v = cell_coord_[d];
          const int reach =
              std::max({std::abs(u.x - v.x), std::abs(u.y - v.y), std::abs(u.z - v.z)});
          if (reach == (pass == 0 ? 1 : 2)) join(c, d);
        }
      }
      continue;
    }
    for (int c = 0; c < cells; ++c) {
      const uint64_t key = cell_key_[c];
      for (int dx = 0; dx <= 2; ++dx) {
        for (int dy = -2; dy <= 2; ++dy) {
          for (int dz = -2; dz <= 2; ++dz) {
            // Each unordered pair of cells once: only offsets that are lexicographically positive.
            if (dx == 0 && (dy < 0 || (dy == 0 && dz <= 0))) continue;
            const bool far = dx == 2 || dy == 2 || dy == -2 || dz == 2 || dz == -2;
            if (far != (pass == 1)) continue;
            const uint64_t other = key + (static_cast<uint64_t>(static_cast<int64_t>(dx)) << 42) +
                                   (static_cast<uint64_t>(static_cast<int64_t>(dy)) << 21) +
                                   static_cast<uint64_t>(static_cast<int64_t>(dz));
            const uint32_t slot = find_slot(other);
            if (local_table_stamp_[slot] != local_stamp_) continue;
            join(c, local_table_cell_[slot]);
          }
        }
      }
    }
  }
  // Dense cluster ids in order of first appearance, then members grouped by cluster.
  last_clusters_ = 0;
  for (int a = 0; a < n; ++a) member_next_[a] = -1;  // reused: root -> cluster id
  for (int a = 0; a < n; ++a) {
    const int root = Find(a);
    if (member_next_[root] < 0) member_next_[root] = last_clusters_++;
    cluster_of_[a] = member_next_[root];
  }
  member_begin_.assign(last_clusters_ + 1, 0);
  for (int a = 0; a < n; ++a) ++member_begin_[cluster_of_[a] + 1];
  for (int c = 0; c < last_clusters_; ++c) member_begin_[c + 1] += member_begin_[c];
  members_.resize(n);
  cluster_size_.assign(member_begin_.begin(), member_begin_.end() - 1);  // cursors
  for (int a = 0; a < n; ++a) members_[cluster_size_[cluster_of_[a]]++] = a;
}

bool TunnelChecker::IsReachable(const Eigen::Vector3d& pb_R) {
  last_clusters_ = 0;
  last_blocking_cluster_ = -1;
  CollectNear(pb_R);
  if (near_.empty()) return true;
  Cluster();
  // Steps 3-5: plane A across the tunnel, xc its axis point (the 2D origin), one test per cluster.
  const Eigen::Vector3d axis = pb_R.normalized();
  const Eigen::Vector3d helper =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = axis.cross(helper).normalized();
  const Eigen::Vector3d e2 = axis.cross(e1);
  for (int c = 0; c < last_clusters_; ++c) {
    const int begin = member_begin_[c];
    const int end = member_begin_[c + 1];
    if (end - begin < 3) continue;  // cannot block (see ClusterBlocks)
    projected_.clear();
    for (int m = begin; m < end; ++m) {
      const Eigen::Vector3d& p = points_[near_[members_[m]]];
      projected_.emplace_back(p.dot(e1), p.dot(e2));
    }
    if (ClusterBlocks(projected_, radius_m_, hole_rule_, &scratch_)) {
      last_blocking_cluster_ = c;
      return false;
    }
  }
  return true;
}

}  // namespace oabench::orm
