// Sensor grid vs sector grid (README-selector.md, "Sector matrix"; spec section 1): the sub goal
// candidates must not depend on whether the sensor's rays land in every sector or in every
// second one. A scene scanned by a 6 deg sensor gives the same candidates on 3 deg sectors as on
// 6 deg sectors; on matched grids the candidates are exactly those of the former rule
// (neighbours i +- 1, j +- 1), written out below as the reference.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/orm/sector_matrix.h"
#include "algorithms/orm/subgoal_selector.h"
#include "environments/random_draws.h"
#include "tests/orm/synthetic_scan.h"

namespace oabench::orm {
namespace {

using testing::Box;
using testing::Degrade;
using testing::KeepFieldOfView;
using testing::ScanBoxes;
using testing::WallWithDoorways;
using testing::WallX;

constexpr double kR = 0.3;  // thesis robot radius
constexpr double kDeg = std::numbers::pi / 180.0;

struct TestScene {
  std::string name;
  std::vector<Box> boxes;
  Eigen::Vector3d goal_R;
};

// Floor, ceiling, a wall across the goal direction and `count` seeded boxes, none within 1.2 m
// of the robot: clutter in which the goal is blocked and candidates are tried.
std::vector<Box> ClutterBetweenFloorAndCeiling(unsigned seed, int count) {
  std::vector<Box> boxes = {Box{{0, 0, -1.05}, {15, 15, 0.05}}, Box{{0, 0, 2.05}, {15, 15, 0.05}},
                            Box{{3.05, 0.5, 0.0}, {0.05, 1.5, 1.0}}};
  std::mt19937_64 rng(seed);
  while (static_cast<int>(boxes.size()) < count + 3) {
    const Eigen::Vector3d c = DrawLastFirst<3>(
        [&](int i) { return i == 2 ? Uniform(rng, -0.5, 0.5) : Uniform(rng, -8.0, 8.0); });
    const Eigen::Vector3d h = DrawLastFirst<3>(
        [&](int i) { return i == 2 ? Uniform(rng, 0.15, 1.2) : Uniform(rng, 0.1, 0.8); });
    if ((c.head<2>().cwiseAbs() - h.head<2>()).maxCoeff() < 1.2) continue;
    boxes.push_back(Box{c, h});
  }
  return boxes;
}

std::vector<TestScene> Scenes() {
  std::vector<TestScene> scenes;
  // Thesis fig. 3.4: a wall with a doorway too narrow and one wide enough, a wall behind.
  std::vector<Box> doorways =
      WallWithDoorways(2.0, 6.0, 3.0, {{0.775, 1.225, -1.0, 1.0}, {-1.5, -0.5, -1.0, 1.0}});
  doorways.push_back(WallX(3.5, -8.0, 8.0, -4.0, 4.0));
  scenes.push_back({"two doorways", doorways, {3.0, 1.0, 0.0}});
  // Thesis fig. 3.7: a U opening toward the robot, the goal behind its base.
  scenes.push_back({"U",
                    {Box{{3.05, 0.0, 0.0}, {0.05, 1.6, 3.0}}, Box{{2.25, 1.55, 0.0}, {0.75, 0.05, 3.0}},
                     Box{{2.25, -1.55, 0.0}, {0.75, 0.05, 3.0}}},
                    {6.0, -0.5, 0.0}});
  // A wall alone against free space: edge candidates all round it.
  scenes.push_back({"wall", {WallX(2.0, -1.0, 1.0, -1.0, 1.0)}, {6.0, 0.0, 0.0}});
  scenes.push_back({"clutter", ClutterBetweenFloorAndCeiling(2006, 40), {7.0, 1.0, 0.0}});
  return scenes;
}

// The candidates of step 1 in tried order, after merging (SubgoalSelector::GenerateCandidates).
struct Candidates {
  std::vector<Eigen::Vector3d> positions;
  std::vector<TargetKind> kinds;
  int raw = 0;  // before merging
};

Candidates Generate(const SectorMatrix& sectors, const Eigen::Vector3d& goal_R) {
  SubgoalSelector selector;
  selector.GenerateCandidates(sectors, goal_R, kR);
  return {{selector.candidates().begin(), selector.candidates().end()},
          {selector.candidate_kinds().begin(), selector.candidate_kinds().end()},
          selector.raw_candidate_count()};
}

// The former rule, written out plainly: neighbours are the sectors i +- 1 (the azimuth wraps),
// j +- 1 (existing columns), whatever the data; gap candidates from the forward neighbours, edge
// candidates toward every empty neighbour's centre; tried order by the float squared distance to
// the goal (ties in generation order); greedy merge within R. The same arithmetic as
// SubgoalSelector, so equal inputs give equal bits.
Candidates FormerRule(const SectorMatrix& m, const Eigen::Vector3d& goal_R) {
  struct Offset {
    int di, dj;
    bool forward;
  };
  constexpr Offset kOffsets[8] = {{-1, -1, false}, {-1, 0, false}, {-1, 1, false},
                                  {0, -1, false},  {0, 1, true},   {1, -1, true},
                                  {1, 0, true},    {1, 1, true}};
  const double diameter = 2.0 * kR;
  std::vector<Eigen::Vector3d> raw;
  std::vector<TargetKind> raw_kinds;
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.columns(); ++j) {
      if (!m.occupied(i, j)) continue;
      const Eigen::Vector3d& p = m.point(i, j);
      for (const Offset& o : kOffsets) {
        const int i2 = m.WrapRow(i + o.di);
        const int j2 = j + o.dj;
        if (j2 < 0 || j2 >= m.columns()) continue;
        if (m.occupied(i2, j2)) {
          const Eigen::Vector3d& q = m.point(i2, j2);
          if (o.forward && (p - q).squaredNorm() > diameter * diameter) {
            raw.push_back(0.5 * (p + q));
            raw_kinds.push_back(TargetKind::kGapCandidate);
          }
          continue;
        }
        const Eigen::Vector3d u_p = p.normalized();
        const Eigen::Vector3d u_n = m.CenterDirection(i2, j2);
        const Eigen::Vector3d t = u_n - u_n.dot(u_p) * u_p;
        const double t_norm = t.norm();
        if (t_norm < 1e-6) continue;
        raw.push_back(p + (diameter / t_norm) * t);
        raw_kinds.push_back(TargetKind::kEdgeCandidate);
      }
    }
  }
  std::vector<int> order(raw.size());
  for (size_t k = 0; k < raw.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return static_cast<float>((raw[a] - goal_R).squaredNorm()) <
           static_cast<float>((raw[b] - goal_R).squaredNorm());
  });
  Candidates out;
  out.raw = static_cast<int>(raw.size());
  for (const int k : order) {
    bool merged = false;
    for (const Eigen::Vector3d& kept : out.positions) {
      merged |= (kept - raw[k]).squaredNorm() < kR * kR;
    }
    if (merged) continue;
    out.positions.push_back(raw[k]);
    out.kinds.push_back(raw_kinds[k]);
  }
  return out;
}

// "" when a and b are the same bits in the same order, else where they first differ.
std::string FirstDifference(const Candidates& a, const Candidates& b) {
  std::ostringstream out;
  if (a.raw != b.raw) out << "raw " << a.raw << " vs " << b.raw << "; ";
  if (a.positions.size() != b.positions.size()) {
    out << "merged " << a.positions.size() << " vs " << b.positions.size() << "; ";
  }
  for (size_t k = 0; k < std::min(a.positions.size(), b.positions.size()); ++k) {
    if (a.positions[k] != b.positions[k] || a.kinds[k] != b.kinds[k]) {
      out << "candidate " << k << ": " << a.positions[k].transpose() << " ("
          << ToString(a.kinds[k]) << ") vs " << b.positions[k].transpose() << " ("
          << ToString(b.kinds[k]) << ")";
      break;
    }
  }
  return out.str();
}

int CountKind(const Candidates& c, TargetKind kind) {
  return static_cast<int>(std::count(c.kinds.begin(), c.kinds.end(), kind));
}

std::string SelectionDifference(const TargetSelection& a, const TargetSelection& b) {
  std::ostringstream out;
  if (a.target_R != b.target_R) out << "target " << a.target_R.transpose() << " vs "
                                    << b.target_R.transpose() << "; ";
  if (a.kind != b.kind) out << "kind " << ToString(a.kind) << " vs " << ToString(b.kind) << "; ";
  if (a.candidates != b.candidates) out << "candidates; ";
  if (a.tunnel_checks != b.tunnel_checks) out << "tunnel checks; ";
  if (a.unfit_candidates != b.unfit_candidates) out << "unfit candidates; ";
  if (a.candidate_rank != b.candidate_rank) out << "rank; ";
  return out.str();
}

TargetSelection SelectOn(const SectorMatrix& sectors, const Eigen::Vector3d& goal_R) {
  SubgoalSelector selector;
  TargetSelection selection;
  selector.Select(sectors, goal_R, kR, &selection);
  return selection;
}

// A sensor's step and the fine sectors its data goes into.
struct Grids {
  double sensor_deg;
  double fine_deg;
};

// One scan binned twice: into the fine sectors and into sectors of the sensor's own size.
struct FineAndMatched {
  explicit FineAndMatched(const Grids& grids)
      : fine(grids.fine_deg * kDeg), matched(grids.sensor_deg * kDeg) {}
  void Build(const std::vector<Eigen::Vector3d>& scan) {
    fine.Build(scan);
    matched.Build(scan);
  }
  SectorMatrix fine;
  SectorMatrix matched;
};

std::string Describe(const TestScene& scene, const Grids& grids) {
  std::ostringstream out;
  out << scene.name << ", " << grids.sensor_deg << " deg data on " << grids.fine_deg
      << " deg sectors";
  return out.str();
}

// The test: a scene scanned at 6 deg gives the same candidates (positions, kinds, order)
// on 3 deg sectors as on 6 deg sectors, and the same selection. Also 12 deg data on 3 and 6 deg
// sectors. Sector sizes a power of two apart keep every centre direction to the bit, so the
// candidates are equal bits. The former rule, on the same 3 deg sectors, sees no contiguous
// sectors at all: no gap candidate, and an edge beside every point.
TEST(SensorGridTest, ScanAtSixDegreesGivesTheSameCandidatesOnThreeAndSixDegreeSectors) {
  for (const Grids g : {Grids{6, 3}, Grids{12, 3}, Grids{12, 6}}) {
    FineAndMatched m(g);
    for (const TestScene& scene : Scenes()) {
      SCOPED_TRACE(Describe(scene, g));
      m.Build(ScanBoxes(scene.boxes, g.sensor_deg * kDeg));
      ASSERT_EQ(m.fine.data_step(), std::lround(g.sensor_deg / g.fine_deg));
      ASSERT_EQ(m.matched.data_step(), 1);
      const Candidates on_fine = Generate(m.fine, scene.goal_R);
      const Candidates on_matched = Generate(m.matched, scene.goal_R);
      ASSERT_GT(on_matched.positions.size(), 0u);
      EXPECT_EQ(FirstDifference(on_fine, on_matched), "");
      EXPECT_EQ(SelectionDifference(SelectOn(m.fine, scene.goal_R),
                                    SelectOn(m.matched, scene.goal_R)),
                "");

      if (g.sensor_deg == 6 && g.fine_deg == 3) {
        const Candidates former = FormerRule(m.fine, scene.goal_R);
        EXPECT_EQ(CountKind(former, TargetKind::kGapCandidate), 0);
        EXPECT_NE(FirstDifference(former, on_matched), "");
        if (scene.name != "wall") {  // the lone wall has no depth jump, so no gap candidate
          EXPECT_GT(CountKind(on_fine, TargetKind::kGapCandidate), 0);
        }
      }
    }
  }
}

// Sizes three apart (9 deg data on 3 deg sectors, 6 deg data on 2 deg ones): the centre
// directions of the fine grid may differ from the coarse ones in the last bits (3 i (2 pi / 180)
// need not be i (2 pi / 60): measured up to 6e-15 m for 6 on 2, none for 9 on 3), which moves
// edge candidates by as much; contiguity is the same, so the kinds, the count and the positions
// to 1e-12 m are.
TEST(SensorGridTest, SectorsAThirdOfTheSensorsStepGiveTheSameCandidatesToRounding) {
  for (const Grids g : {Grids{9, 3}, Grids{6, 2}}) {
    FineAndMatched m(g);
    for (const TestScene& scene : Scenes()) {
      SCOPED_TRACE(Describe(scene, g));
      m.Build(ScanBoxes(scene.boxes, g.sensor_deg * kDeg));
      ASSERT_EQ(m.fine.data_step(), 3);
      const Candidates on_fine = Generate(m.fine, scene.goal_R);
      const Candidates on_matched = Generate(m.matched, scene.goal_R);
      EXPECT_EQ(on_fine.raw, on_matched.raw);
      ASSERT_EQ(on_fine.positions.size(), on_matched.positions.size());
      double farthest_m = 0.0;
      int kinds_differ = 0;
      for (size_t k = 0; k < on_fine.positions.size(); ++k) {
        farthest_m = std::max(farthest_m, (on_fine.positions[k] - on_matched.positions[k]).norm());
        kinds_differ += on_fine.kinds[k] != on_matched.kinds[k];
      }
      EXPECT_LT(farthest_m, 1e-12);
      EXPECT_EQ(kinds_differ, 0);
    }
  }
}

// Matched grids are unchanged: data on the sectors' own grid gives exactly the candidates of the
// former rule, at 2, 3 and 5 deg, clean and with what a real scan adds (dropout leaves empty
// sectors inside surfaces, which stay edges as before), in the scenes above and in 30 seeded
// clutter scenes.
TEST(SensorGridTest, MatchedGridsGiveExactlyTheFormerCandidates) {
  std::vector<TestScene> scenes = Scenes();
  const size_t named = scenes.size();
  for (unsigned seed = 0; seed < 30; ++seed) {
    scenes.push_back({"clutter seed " + std::to_string(seed),
                      ClutterBetweenFloorAndCeiling(seed, 5 + seed), {7.0, 1.0, 0.0}});
  }
  for (const double size_deg : {3.0, 2.0, 5.0}) {
    SectorMatrix m(size_deg * kDeg);
    // The seeded scenes at 3 deg only, for this test's time.
    const size_t count = size_deg == 3.0 ? scenes.size() : named;
    for (size_t n = 0; n < count; ++n) {
      const TestScene& scene = scenes[n];
      const std::vector<Eigen::Vector3d> scan = ScanBoxes(scene.boxes, size_deg * kDeg);
      for (const double dropout : {0.0, 0.1}) {
        SCOPED_TRACE(scene.name + " at " + std::to_string(size_deg) + " deg, dropout " +
                     std::to_string(dropout));
        m.Build(Degrade(scan, dropout, dropout > 0 ? 0.03 : 0.0, 5));
        ASSERT_EQ(m.data_step(), 1);
        EXPECT_EQ(FirstDifference(Generate(m, scene.goal_R), FormerRule(m, scene.goal_R)), "");
      }
    }
  }
}

// Irregular coarse data: dropout (5 and 20 %), 3 cm of range noise and a partial field of view
// leave the data's grid as it is (a row holds data when any of its sectors does), so 6 deg data
// gives on 3 deg sectors exactly what it gives on 6 deg ones, dropped returns included: an empty
// sector of the data's grid is an edge on both, as it always was on matched sectors. Nor do the
// candidates jump with the dropout: each dropped return changes at most one candidate per
// neighbour (its edge toward it, a gap with it, or its own edge), 8 in all.
TEST(SensorGridTest, DropoutNoiseAndAPartialFieldKeepTheCoarseSensorsCandidates) {
  const Grids g{6, 3};
  FineAndMatched m(g);
  for (const TestScene& scene : Scenes()) {
    SCOPED_TRACE(Describe(scene, g));
    const std::vector<Eigen::Vector3d> clean = ScanBoxes(scene.boxes, g.sensor_deg * kDeg);
    m.Build(clean);
    const Candidates clean_candidates = Generate(m.fine, scene.goal_R);
    for (const double dropout : {0.05, 0.2}) {
      SCOPED_TRACE("dropout " + std::to_string(dropout));
      m.Build(Degrade(clean, dropout, 0.03, 17));
      ASSERT_EQ(m.fine.data_step(), 2);
      EXPECT_EQ(FirstDifference(Generate(m.fine, scene.goal_R), Generate(m.matched, scene.goal_R)),
                "");
      // The same returns dropped, without the noise (which moves gap tests anywhere).
      const std::vector<Eigen::Vector3d> dropped_only = Degrade(clean, dropout, 0.0, 17);
      const int dropped = static_cast<int>(clean.size() - dropped_only.size());
      m.Build(dropped_only);
      ASSERT_EQ(m.fine.data_step(), 2);
      EXPECT_LE(std::abs(Generate(m.fine, scene.goal_R).raw - clean_candidates.raw), 8 * dropped);
    }
    SCOPED_TRACE("180 x 90 deg field of view");
    m.Build(KeepFieldOfView(clean, 180, 90));
    ASSERT_EQ(m.fine.data_step(), 2);
    EXPECT_EQ(FirstDifference(Generate(m.fine, scene.goal_R), Generate(m.matched, scene.goal_R)),
              "");
  }
}

// A sensor step between whole sectors (4, 5 and 7 deg data on 3 deg sectors) lands its rays 1
// and 2 (2 and 3) sectors apart in turn: the step is the longer gap, and each ray's neighbours
// are the neighbouring rays, as on sectors of the sensor's size. The candidates are then not the
// same bits (the edge candidates point at other sector centres) but the same structure: as many
// raw candidates, merged counts of each kind within 20 % (measured: 13 % at most), and the
// selected target of the same kind within R of the matched one. The former rule saw an edge at
// every missing row and column: more than 3 times the edge candidates (measured 4.9 to 21).
TEST(SensorGridTest, StepsBetweenWholeSectorsGiveTheCandidatesOfMatchedSectorsClosely) {
  for (const Grids g : {Grids{4, 3}, Grids{5, 3}, Grids{7, 3}}) {
    FineAndMatched m(g);
    for (const TestScene& scene : Scenes()) {
      // A lone 2 m wall gives too few rays per axis (11 at 5 deg) to tell a step between whole
      // sectors from scattered points: step 1 there (sector_matrix.cc, kMinStepEvidence).
      if (scene.name == "wall") continue;
      SCOPED_TRACE(Describe(scene, g));
      m.Build(ScanBoxes(scene.boxes, g.sensor_deg * kDeg));
      ASSERT_EQ(m.fine.data_step(), std::ceil(g.sensor_deg / g.fine_deg));
      const Candidates on_fine = Generate(m.fine, scene.goal_R);
      const Candidates on_matched = Generate(m.matched, scene.goal_R);
      EXPECT_EQ(on_fine.raw, on_matched.raw);
      for (const TargetKind kind : {TargetKind::kGapCandidate, TargetKind::kEdgeCandidate}) {
        EXPECT_NEAR(CountKind(on_fine, kind), CountKind(on_matched, kind),
                    0.2 * CountKind(on_matched, kind))
            << ToString(kind);
      }
      EXPECT_GT(CountKind(FormerRule(m.fine, scene.goal_R), TargetKind::kEdgeCandidate),
                3 * CountKind(on_matched, TargetKind::kEdgeCandidate));
      const TargetSelection on_fine_selection = SelectOn(m.fine, scene.goal_R);
      const TargetSelection on_matched_selection = SelectOn(m.matched, scene.goal_R);
      EXPECT_EQ(on_fine_selection.kind, on_matched_selection.kind);
      EXPECT_LT((on_fine_selection.target_R - on_matched_selection.target_R).norm(), kR);
    }
  }
}

}  // namespace
}  // namespace oabench::orm
