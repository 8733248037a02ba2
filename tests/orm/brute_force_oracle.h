#pragma once

// The test oracle of the ORM direction stage: spec section 4 evaluated by brute force on a fine
// latitude-longitude grid of directions, every set tested point by point and direction by
// direction, straight from the formulas (eqs. 3.1-3.20). It shares no set code with
// DirectionSolver: it recomputes the planes, gamma, nD, S1 and S2 itself. It does share the
// final combination of cases 2-5 (CombineSubspaceDirections), whose rules are the same
// by definition and are tested on their own.
//
// Boundary on the grid: a direction of subspace G's cone union with a grid neighbour outside it,
// and in no S1 of G; the boundary direction reported is the midpoint of the two cell centres. No
// boundary: the direction outside G's S1 sets with the least |depth| (the rule DirectionSolver
// documents).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "algorithms/orm/direction_solver.h"

namespace oabench::orm::testing {

struct OracleResult {
  Eigen::Vector3d direction_R = Eigen::Vector3d::UnitX();
  int case_number = 1;
  bool free_directions_exist = true;
  std::array<Eigen::Vector3d, 4> u_dom;
  std::array<bool, 4> has_points = {false, false, false, false};
  std::array<bool, 4> target_in_subspace_set = {false, false, false, false};
  std::array<bool, 4> boundary_empty = {false, false, false, false};
  // Per subspace, every grid boundary direction (normal rule) or every S1-free direction
  // (no-boundary rule), with its objective: angle to the reference, or |depth|.
  std::array<std::vector<Eigen::Vector3d>, 4> boundary;
  std::array<std::vector<double>, 4> objective;
  std::array<double, 4> best_objective = {0, 0, 0, 0};

  // The largest angle between u_dom and a grid direction of G whose objective is within
  // `objective_tol` of the best: how well-conditioned the argmin is.
  double NearOptimalSpread(int g, const Eigen::Vector3d& u, double objective_tol) const {
    double spread = 0.0;
    for (size_t i = 0; i < boundary[g].size(); ++i) {
      if (objective[g][i] <= best_objective[g] + objective_tol) {
        spread = std::max(spread, std::acos(std::clamp(boundary[g][i].dot(u), -1.0, 1.0)));
      }
    }
    return spread;
  }

  // Whether v is within `angle_tol` of a grid direction of G whose objective is within
  // `objective_tol` of the best: the argmin up to the grid's tolerance.
  bool NearOptimal(int g, const Eigen::Vector3d& v, double objective_tol, double angle_tol) const {
    const double cos_tol = std::cos(angle_tol);
    for (size_t i = 0; i < boundary[g].size(); ++i) {
      if (objective[g][i] <= best_objective[g] + objective_tol &&
          boundary[g][i].dot(v) >= cos_tol) {
        return true;
      }
    }
    return false;
  }
};

class BruteForceOracle {
 public:
  explicit BruteForceOracle(double resolution_rad) {
    constexpr double kPi = std::numbers::pi;
    rows_ = static_cast<int>(std::lround(kPi / resolution_rad));
    cols_ = 2 * rows_;
    dirs_.resize(static_cast<size_t>(rows_) * cols_);
    for (int j = 0; j < rows_; ++j) {
      const double psi = kPi / 2 - (j + 0.5) * kPi / rows_;
      for (int k = 0; k < cols_; ++k) {
        const double theta = -kPi + (k + 0.5) * 2 * kPi / cols_;
        dirs_[j * cols_ + k] = Eigen::Vector3d(std::cos(psi) * std::cos(theta),
                                               std::cos(psi) * std::sin(theta), std::sin(psi));
      }
    }
  }

  double resolution_rad() const { return std::numbers::pi / rows_; }

  OracleResult Solve(std::span<const Eigen::Vector3d> points_R, const Eigen::Vector3d& target_R,
                     double R, double Ds) {
    constexpr double kPi = std::numbers::pi;
    OracleResult out;
    const double tn = target_R.norm();
    const Eigen::Vector3d u_t =
        tn > 1e-12 && std::isfinite(tn) ? Eigen::Vector3d(target_R / tn) : Eigen::Vector3d::UnitX();
    // Planes, eqs. 3.1-3.3, with the documented fallbacks for vanishing normals.
    const Eigen::Vector3d n_A = Eigen::Vector3d::UnitY();
    Eigen::Vector3d n_B = Eigen::Vector3d::UnitZ().cross(u_t);
    Eigen::Vector3d n_C = u_t.cross(Eigen::Vector3d::UnitY());
    n_B = n_B.norm() > 1e-9 ? Eigen::Vector3d(n_B.normalized()) : Eigen::Vector3d::UnitY();
    n_C = n_C.norm() > 1e-9 ? Eigen::Vector3d(n_C.normalized()) : Eigen::Vector3d::UnitZ();
    auto is_left = [&](const Eigen::Vector3d& v) { return v.dot(n_A) >= 0 && v.dot(n_B) >= 0; };
    auto subspace_of = [&](const Eigen::Vector3d& v) {
      const bool left = is_left(v);
      const bool top = v.dot(n_C) >= 0;
      return top ? (left ? 0 : 1) : (left ? 2 : 3);
    };
    points_.clear();
    for (const Eigen::Vector3d& p : points_R) {
      if (!p.allFinite()) continue;
      const double d = p.norm();
      if (!(d > 1e-9)) continue;
      const Eigen::Vector3d u = p / d;
      const double alpha = std::atan((R + Ds) / d);
      const double beta = d <= Ds + R ? (kPi - alpha) * (1 - (d - R) / Ds) : 0.0;
      const double gamma = std::clamp(alpha + beta, 1e-12, kPi - 1e-4);
      Eigen::Vector3d n_D = (u_t.cross(u)).cross(u);  // eq. 3.5, literally
      points_.push_back({u, gamma, n_D, subspace_of(u)});
    }
    const int cells = rows_ * cols_;
    for (int g = 0; g < 4; ++g) {
      in_u_[g].assign(cells, 0);
      in_s1_[g].assign(cells, 0);
    }
    for (const Stored& pt : points_) {
      out.has_points[pt.g] = true;
      if (std::acos(std::clamp(u_t.dot(pt.u), -1.0, 1.0)) <= pt.gamma) {
        out.target_in_subspace_set[pt.g] = true;
      }
      const bool left = pt.g == 0 || pt.g == 2;
      const double cg = std::cos(pt.gamma);
      for (int c = 0; c < cells; ++c) {
        const Eigen::Vector3d& v = dirs_[c];
        if (v.dot(pt.u) >= cg) in_u_[pt.g][c] = 1;
        // eq. 3.6-3.7 literally.
        const bool a_plus = left ? v.dot(n_A) >= 0 : v.dot(n_A) < 0;
        const bool b_plus = left ? v.dot(n_B) >= 0 : v.dot(n_B) < 0;
        const bool d_plus = v.dot(pt.n_D) > 0;
        const bool s1 = (left ? (a_plus && b_plus) : (a_plus || b_plus)) && d_plus;
        if (s1) in_s1_[pt.g][c] = 1;
      }
    }
    int in_count = 0;
    for (int g = 0; g < 4; ++g) in_count += out.target_in_subspace_set[g];
    out.free_directions_exist = false;
    for (int c = 0; c < cells && !out.free_directions_exist; ++c) {
      bool free = true;
      for (int g = 0; g < 4; ++g) free = free && !in_u_[g][c] && !in_s1_[g][c];
      out.free_directions_exist = free;
    }
    if (in_count == 0) out.free_directions_exist = true;
    const Eigen::Vector3d r =
        out.free_directions_exist ? u_t : Eigen::Vector3d(Eigen::Vector3d::UnitX());
    for (int g = 0; g < 4; ++g) {
      out.u_dom[g] = u_t;
      if (!out.has_points[g]) continue;
      double best = -3.0;
      int arg = -1;
      Eigen::Vector3d best_dir = u_t;
      for (int j = 0; j < rows_; ++j) {
        for (int k = 0; k < cols_; ++k) {
          const int c = j * cols_ + k;
          if (!in_u_[g][c] || in_s1_[g][c]) continue;
          const int half = cols_ / 2;
          const int nb[4] = {
              j * cols_ + (k + 1) % cols_, j * cols_ + (k + cols_ - 1) % cols_,
              j > 0 ? (j - 1) * cols_ + k : (k + half) % cols_,
              j < rows_ - 1 ? (j + 1) * cols_ + k : (rows_ - 1) * cols_ + (k + half) % cols_};
          // The boundary lies between a covered cell and an uncovered neighbour: the midpoint
          // of the two centres is within half a cell of it.
          for (int q : nb) {
            if (in_u_[g][q]) continue;
            const Eigen::Vector3d mid = (dirs_[c] + dirs_[q]).normalized();
            const double s = mid.dot(r);
            out.boundary[g].push_back(mid);
            if (s > best) {
              best = s;
              arg = c;
              best_dir = mid;
            }
          }
        }
      }
      if (arg >= 0) {
        out.u_dom[g] = best_dir;
        for (const Eigen::Vector3d& v : out.boundary[g]) {
          out.objective[g].push_back(std::acos(std::clamp(v.dot(r), -1.0, 1.0)));
        }
        out.best_objective[g] = std::acos(std::clamp(best, -1.0, 1.0));
        continue;
      }
      // No boundary: least |depth| outside G's S1 sets.
      out.boundary_empty[g] = true;
      double best_abs = 1e9;
      double best_score = -3.0;
      for (int c = 0; c < cells; ++c) {
        if (in_s1_[g][c]) continue;
        double depth = -kPi;
        for (const Stored& pt : points_) {
          if (pt.g != g) continue;
          depth = std::max(depth, pt.gamma - std::acos(std::clamp(dirs_[c].dot(pt.u), -1.0, 1.0)));
        }
        const double a = std::abs(depth);
        const double s = dirs_[c].dot(r);
        out.boundary[g].push_back(dirs_[c]);
        out.objective[g].push_back(a);
        if (a < best_abs - 1e-12 || (a <= best_abs + 1e-12 && s > best_score)) {
          best_abs = std::min(a, best_abs);
          best_score = s;
          arg = c;
        }
      }
      if (arg >= 0) out.u_dom[g] = dirs_[arg];
      out.best_objective[g] = best_abs;
    }
    // Case 5's sign as DirectionSolver's default (Case5Sign::kTarget).
    out.direction_R = CombineSubspaceDirections(out.target_in_subspace_set, out.u_dom, u_t, u_t,
                                                &out.case_number);
    return out;
  }

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<Eigen::Vector3d> dirs_;
  std::array<std::vector<char>, 4> in_u_;
  std::array<std::vector<char>, 4> in_s1_;
  struct Stored {
    Eigen::Vector3d u;
    double gamma;
    Eigen::Vector3d n_D;
    int g;
  };
  std::vector<Stored> points_;
};

}  // namespace oabench::orm::testing
