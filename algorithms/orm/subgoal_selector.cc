#include "algorithms/orm/subgoal_selector.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>

#include "algorithms/orm/floor_to_int.h"

namespace oabench::orm {
namespace {

constexpr int64_t kKeyBias = int64_t{1} << 20;

uint64_t PackKey(int64_t x, int64_t y, int64_t z) {
  return (static_cast<uint64_t>(x + kKeyBias) << 42) | (static_cast<uint64_t>(y + kKeyBias) << 21) |
         static_cast<uint64_t>(z + kKeyBias);
}

// Half of splitmix64's finaliser: every key bit reaches the bits the table mask keeps (a plain
// multiplicative hash lets cells one apart in x collide).
uint32_t HashKey(uint64_t key) {
  key ^= key >> 31;
  key *= 0xBF58476D1CE4E5B9ull;
  return static_cast<uint32_t>(key >> 32);
}

uint32_t NextPowerOfTwo(uint32_t n) {
  uint32_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

// The 8 neighbour offsets (row, column) on the data's grid (-1: the previous row or column, 1: the
// next, SectorMatrix::next_row() and so on); the forward ones, (0, 1), (1, -1), (1, 0) and
// (1, 1), visit every unordered neighbour pair once (the relation is symmetric). Generation
// order: the gap candidates of a sector are interleaved with its edge candidates in this order
// (ties in distance to the goal are broken by generation order).
struct Offset {
  int di;
  int dj;
  bool forward;
};
constexpr Offset kNeighbours[8] = {{-1, -1, false}, {-1, 0, false}, {-1, 1, false}, {0, -1, false},
                                   {0, 1, true},    {1, -1, true},  {1, 0, true},   {1, 1, true}};

// Whether the empty sector (row, column), the neighbour of an occupied sector in direction
// `offset`, has an occupied sector beyond it in the same direction on the data's grid: a hole in
// a surface rather than free space.
bool IsHole(const SectorMatrix& sectors, int row, int column, const Offset& offset) {
  const int beyond_row = offset.di < 0   ? sectors.previous_row(row)
                         : offset.di > 0 ? sectors.next_row(row)
                                         : row;
  const int beyond_column = offset.dj < 0   ? sectors.previous_column(column)
                            : offset.dj > 0 ? sectors.next_column(column)
                                            : column;
  return beyond_column >= 0 && sectors.occupied(beyond_row, beyond_column);
}

}  // namespace

const char* ToString(TargetKind kind) {
  switch (kind) {
    case TargetKind::kGoal:
      return "goal";
    case TargetKind::kGapCandidate:
      return "gap_candidate";
    case TargetKind::kEdgeCandidate:
      return "edge_candidate";
    case TargetKind::kNoneReachable:
      return "none_reachable";
  }
  return "unknown";
}

void SubgoalSelector::AddRaw(const Eigen::Vector3d& c, TargetKind kind,
                             const Eigen::Vector3d& goal_R) {
  // Squared distance orders like the distance; non-negative floats order like their bits.
  const float distance = static_cast<float>((c - goal_R).squaredNorm());
  // The buffers hold room for every candidate a sector matrix can give (GenerateRaw()).
  const int r = raw_count_++;
  order_keys_[r] =
      (static_cast<uint64_t>(std::bit_cast<uint32_t>(distance)) << 32) | static_cast<uint32_t>(r);
  raw_candidates_[r] = c;
  raw_kinds_[r] = kind;
}

bool SubgoalSelector::Fits(int k, double radius_m) const {
  // Gap candidates' midpoints can lie on a surface seen at a grazing angle or in a corner; edge
  // candidates are placed a diameter beside their edge point, which the literal rule trusts.
  if (!fit_edges_ && sorted_kinds_[k] != TargetKind::kGapCandidate) return true;
  return !tunnel_.HasPointWithin(sorted_candidates_[k], radius_m);
}

void SubgoalSelector::GenerateCandidates(const SectorMatrix& sectors, const Eigen::Vector3d& goal_R,
                                         double radius_m) {
  GenerateRaw(sectors, goal_R, radius_m);
  while (MergeNext()) {
  }
}

void SubgoalSelector::GenerateRaw(const SectorMatrix& sectors, const Eigen::Vector3d& goal_R,
                                  double radius_m) {
  // At most one candidate per (sector, neighbour) pair: room for 8 per occupied sector, so
  // AddRaw() needs no capacity check (the buffers only grow).
  raw_count_ = 0;
  const size_t most = 8 * sectors.occupied_sectors().size();
  if (raw_candidates_.size() < most) {
    raw_candidates_.resize(most);
    raw_kinds_.resize(most);
    order_keys_.resize(most);
  }
  const int columns = sectors.columns();
  const double diameter = 2.0 * radius_m;
  const std::span<const Eigen::Vector3d> points = sectors.points();
  const std::span<const int> occupied = sectors.occupied_sectors();
  const int rows = sectors.rows();
  const std::span<const int> slots = sectors.slots();
  const double diameter2 = diameter * diameter;
  // Row by row over the row-major occupied list: the row bases of the previous, this and the
  // next row once per row, no division per sector. Neighbours are taken on the data's grid
  // (SectorMatrix::data_step(): i +- 1 and j +- 1 when it matches the sectors; the rows and
  // columns of the neighbouring rays when the data is coarser), the azimuth wrapping.
  const int* slot_table = slots.data();
  // Local pointers: AddRaw()'s stores could alias the tables for all the compiler knows, and it
  // would reload them per sector.
  const int* previous_columns = sectors.previous_columns().data();
  const int* next_columns = sectors.next_columns().data();
  size_t s = 0;
  for (int i = 0; i < rows && s < occupied.size(); ++i) {
    const int base[3] = {sectors.previous_row(i) * columns, i * columns,
                         sectors.next_row(i) * columns};
    const int row_end = base[1] + columns;
    for (; s < occupied.size() && occupied[s] < row_end; ++s) {
      const int j = occupied[s] - base[1];
      // The neighbouring columns, -1 past the poles.
      const int column[3] = {previous_columns[j], j, next_columns[j]};
      const Eigen::Vector3d& p = points[s];
      // One pass over the 8 neighbours.
      // Gap candidates (thesis 3.2, item 1): contiguous sectors whose points are farther apart than
      // the robot's diameter give the midpoint of the two points; each unordered pair once, from
      // its first sector in row-major order (the forward offsets).
      // Edge candidates (item 2): an occupied sector with an empty neighbour is an obstacle edge
      // against free space. The candidate lies a robot diameter beside the edge point, across the
      // line of sight toward the empty neighbour: p + 2R t, t the unit vector perpendicular to p's
      // direction that points toward the empty sector's centre direction.
      // Most sectors of a scan are inside a surface: all eight neighbours occupied, so no edge
      // candidate, and only the four forward gap tests (in kNeighbours' order).
      const int before = column[0];
      const int after = column[2];
      if (before >= 0 && after >= 0) {
        const int* up = slot_table + base[0];
        const int* mid = slot_table + base[1];
        const int* down = slot_table + base[2];
        if ((up[before] | up[j] | up[after] | mid[before] | mid[after] | down[before] | down[j] |
             down[after]) >= 0) {
          for (const int slot : {mid[after], down[before], down[j], down[after]}) {
            const Eigen::Vector3d& q = points[slot];
            if ((p - q).squaredNorm() > diameter2) {
              AddRaw(0.5 * (p + q), TargetKind::kGapCandidate, goal_R);
            }
          }
          continue;
        }
      }
      // Initialised only to keep the compiler from warning: set before its first use.
      Eigen::Vector3d u_p = Eigen::Vector3d::Zero();
      bool have_u_p = false;
      for (const auto& offset : kNeighbours) {
        const int j2 = column[offset.dj + 1];
        if (j2 < 0) continue;
        const int k2 = base[offset.di + 1] + j2;
        const int slot = slots[k2];
        if (slot >= 0) {
          if (!offset.forward) continue;
          const Eigen::Vector3d& q = points[slot];
          if ((p - q).squaredNorm() > diameter2) {
            AddRaw(0.5 * (p + q), TargetKind::kGapCandidate, goal_R);
          }
          continue;
        }
        if (skip_holes_ && IsHole(sectors, base[offset.di + 1] / columns, j2, offset)) continue;
        if (!have_u_p) {
          u_p = p.normalized();
          have_u_p = true;
        }
        const Eigen::Vector3d& u_n = sectors.center_direction_at(k2);
        const Eigen::Vector3d t = u_n - u_n.dot(u_p) * u_p;
        const double t_norm = t.norm();
        // Near the poles the empty sector's centre can coincide with p's direction: no sideways
        // direction is defined there, so that pair gives no candidate.
        if (t_norm < 1e-6) continue;
        AddRaw(p + (diameter / t_norm) * t, TargetKind::kEdgeCandidate, goal_R);
      }
    }
  }
  // Tried order: increasing distance to the goal (ties by generation order, deterministic). A
  // min-heap, built in O(n) and popped one candidate at a time: only the tried prefix is ordered.
  const int raw = raw_count_;
  std::make_heap(order_keys_.begin(), order_keys_.begin() + raw, std::greater<uint64_t>());
  // Merge candidates within R of each other, keeping the one nearest the goal: greedy in tried
  // order over a grid of side R, where a kept candidate within R lies in one of the 27 cells
  // around the candidate's. Kept candidates are at least R apart, so a cell holds only a few.
  sorted_candidates_.clear();
  sorted_kinds_.clear();
  // A slot is in use when its stamp is this step's: no clearing of the table per step.
  const uint32_t table = NextPowerOfTwo(std::max(16, 2 * raw));
  if (merge_table_stamp_.size() != table || ++merge_stamp_ == 0) {
    merge_table_key_.assign(table, 0);
    merge_table_head_.assign(table, -1);
    merge_table_stamp_.assign(table, 0);
    merge_stamp_ = 1;
  }
  merge_next_.clear();
  merge_radius_m_ = radius_m;
  heap_size_ = static_cast<size_t>(raw);
}

bool SubgoalSelector::MergeNext() {
  const uint32_t mask = static_cast<uint32_t>(merge_table_head_.size()) - 1;
  const double inv = 1.0 / merge_radius_m_;
  const double merge2 = merge_radius_m_ * merge_radius_m_;
  while (heap_size_ > 0) {
    std::pop_heap(order_keys_.begin(), order_keys_.begin() + heap_size_, std::greater<uint64_t>());
    const int r = static_cast<int>(order_keys_[--heap_size_] & 0xffffffffu);
    const Eigen::Vector3d& c = raw_candidates_[r];
    int64_t cell[3];
    for (int a = 0; a < 3; ++a) cell[a] = FloorToInt(c[a] * inv);
    bool merged = false;
    for (int dx = -1; dx <= 1 && !merged; ++dx) {
      for (int dy = -1; dy <= 1 && !merged; ++dy) {
        for (int dz = -1; dz <= 1 && !merged; ++dz) {
          const uint64_t other = PackKey(cell[0] + dx, cell[1] + dy, cell[2] + dz);
          uint32_t slot = HashKey(other) & mask;
          while (merge_table_stamp_[slot] == merge_stamp_ && merge_table_key_[slot] != other) {
            slot = (slot + 1) & mask;
          }
          if (merge_table_stamp_[slot] != merge_stamp_) continue;
          for (int k = merge_table_head_[slot]; k >= 0; k = merge_next_[k]) {
            if ((sorted_candidates_[k] - c).squaredNorm() < merge2) {
              merged = true;
              break;
            }
          }
        }
      }
    }
    if (merged) continue;
    const uint64_t own = PackKey(cell[0], cell[1], cell[2]);
    uint32_t slot = HashKey(own) & mask;
    while (merge_table_stamp_[slot] == merge_stamp_ && merge_table_key_[slot] != own) {
      slot = (slot + 1) & mask;
    }
    const int k = static_cast<int>(sorted_candidates_.size());
    merge_next_.push_back(merge_table_stamp_[slot] == merge_stamp_ ? merge_table_head_[slot] : -1);
    merge_table_stamp_[slot] = merge_stamp_;
    merge_table_key_[slot] = own;
    merge_table_head_[slot] = k;
    sorted_candidates_.push_back(c);
    sorted_kinds_.push_back(raw_kinds_[r]);
    return true;
  }
  return false;
}

void SubgoalSelector::Select(const SectorMatrix& sectors, const Eigen::Vector3d& goal_R,
                             double radius_m, TargetSelection* out,
                             const PreviousTarget* previous) {
  tunnel_.Prepare(sectors.points(), radius_m);
  tried_ = 0;
  out->candidate_rank = -1;
  out->kept_previous = false;
  out->unfit_candidates = 0;
  // Step 2 (thesis 3.2): the goal first. When it is reachable no candidate can be chosen, so
  // step 1 is skipped (candidates = 0, candidates() empty): the answer is the same, faster.
  out->tunnel_checks = 1;
  if (tunnel_.IsReachable(goal_R)) {
    sorted_candidates_.clear();
    sorted_kinds_.clear();
    reachable_.clear();
    out->candidates = 0;
    out->target_R = goal_R;
    out->kind = TargetKind::kGoal;
    return;
  }
  GenerateRaw(sectors, goal_R, radius_m);
  out->candidates = raw_candidate_count();
  reachable_.clear();
  // Then the candidates by increasing distance to the goal; the first POSITIVE one wins. The
  // merge runs lazily along the tried order: whether a candidate is kept depends only on the ones
  // before it, so the tried list is the same as after a full merge, without merging the tail.
  bool found = false;
  while (MergeNext()) {
    const int k = static_cast<int>(sorted_candidates_.size()) - 1;
    tried_ = k + 1;
    const Eigen::Vector3d& target = sorted_candidates_[k];
    if (require_fit_ && !Fits(k, radius_m)) {
      // The robot does not fit at this candidate (a gap midpoint on a surface seen at a grazing
      // angle, or in a corner): it can never get there, whatever the tunnel says.
      ++out->unfit_candidates;
      reachable_.push_back(0);
      continue;
    }
    ++out->tunnel_checks;
    const bool reachable = tunnel_.IsReachable(target);
    reachable_.push_back(reachable ? 1 : 0);
    if (reachable) {
      out->target_R = target;
      out->kind = sorted_kinds_[k];
      out->candidate_rank = k;
      found = true;
      break;
    }
  }
  // Target persistence: the thesis re-selects every cycle, and candidates nearly equally far
  // from the goal (the top and bottom edges of a wall) then win in turn as the robot moves a few
  // centimetres. The previous sub goal stays the target while it is still reachable and not
  // clearly worse than the new winner.
  if (previous != nullptr) {
    const double previous_distance = (previous->target_R - goal_R).norm();
    const bool competitive =
        !found || previous_distance <= (out->target_R - goal_R).norm() + previous->margin_m;
    const bool fits = !require_fit_ ||
                      (!fit_edges_ && previous->kind != TargetKind::kGapCandidate) ||
                      !tunnel_.HasPointWithin(previous->target_R, radius_m);
    if (competitive && fits) {
      ++out->tunnel_checks;
      if (tunnel_.IsReachable(previous->target_R)) {
        out->target_R = previous->target_R;
        out->kind = previous->kind;
        out->candidate_rank = -1;
        out->kept_previous = true;
        return;
      }
    }
  }
  if (found) return;
  // No target is reachable: reported as such; the documented fallback target is the goal.
  out->target_R = goal_R;
  out->kind = TargetKind::kNoneReachable;
}

}  // namespace oabench::orm
