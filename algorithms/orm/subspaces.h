#pragma once

#include <Eigen/Core>

namespace oabench::orm {

// The four portions of space of thesis 3.3.1 (spec section 3), in the order of the debug record.
enum Subspace { kTL = 0, kTR = 1, kDL = 2, kDR = 3 };
inline constexpr int kSubspaceCount = 4;

const char* ToString(Subspace subspace);
inline bool IsLeftSubspace(Subspace s) { return s == kTL || s == kDL; }
inline bool IsTopSubspace(Subspace s) { return s == kTL || s == kTR; }
// The diagonal partner (TL-DR, TR-DL) used by cases 4 and 5.
inline Subspace Opposite(Subspace s) { return static_cast<Subspace>(3 - s); }

// The planes of thesis eqs. 3.1-3.3: nA = e_y, nB = e_z x u_t, nC = u_t x e_y, kept unit length.
//
// Degenerate targets (spec section 3): u_t parallel to e_z makes e_z x u_t vanish, u_t parallel
// to e_y makes u_t x e_y vanish. Both happen (goal straight above, goal straight beside). The
// fallback is the limit of the regular formula as the target tilts from the degenerate direction
// toward the heading e_x: nB -> e_z x e_x = e_y and nC -> e_x x e_y = e_z (for u_t = +-e_z and
// +-e_y alike). So the subspaces are continuous along every path that reaches the degenerate
// target from the heading's side, and the robot's own left/right and up/down split takes over.
// "Vanishing" means a norm below kDegenerateNorm, far below any real sensor resolution.
struct SubspacePlanes {
  static constexpr double kDegenerateNorm = 1e-9;

  Eigen::Vector3d n_A = Eigen::Vector3d::UnitY();
  Eigen::Vector3d n_B = Eigen::Vector3d::UnitY();
  Eigen::Vector3d n_C = Eigen::Vector3d::UnitZ();
  bool b_degenerate = false;
  bool c_degenerate = false;

  // `u_t` must be unit.
  static SubspacePlanes FromTarget(const Eigen::Vector3d& u_t);
  // The same split without the robot's heading (docs/orm3d-method.md section 3, "Level
  // subspaces"): Left and Right of the target's vertical plane alone (nA = nB = up x u_t) and Top
  // and Down of the plane through u_t and that plane's normal (nC = u_t x nB). `up` is the world's
  // vertical in the robot frame (unit). The thesis' plane A is the robot's own x-z plane, so its
  // Left (A+ and B+) is a wedge that turns with the robot: a robot turning on the spot then sees
  // its subspaces, and so its answer, change under it. Where up and u_t are parallel (the target
  // straight above or below) this falls back to FromTarget(u_t).
  static SubspacePlanes FromTargetAndVertical(const Eigen::Vector3d& u_t,
                                              const Eigen::Vector3d& up);

  // Thesis eq. 3.4: Left when u.nA >= 0 and u.nB >= 0, else Right; Top when u.nC >= 0.
  bool IsLeft(const Eigen::Vector3d& u) const { return u.dot(n_A) >= 0.0 && u.dot(n_B) >= 0.0; }
  bool IsTop(const Eigen::Vector3d& u) const { return u.dot(n_C) >= 0.0; }
  Subspace Classify(const Eigen::Vector3d& u) const {
    const bool left = IsLeft(u);
    if (IsTop(u)) return left ? kTL : kTR;
    return left ? kDL : kDR;
  }
};

}  // namespace oabench::orm
