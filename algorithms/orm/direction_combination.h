#pragma once

#include <Eigen/Core>
#include <array>

#include "algorithms/orm/subspaces.h"

namespace oabench::orm {

// "Mean" of two unit vectors (Table 3.1): the normalised sum. Opposite vectors (|a + b| below
// 1e-9) have no mean; then the rule takes the midpoint of the half great circle from a to -a
// that passes closest to `toward` (the target direction): the unit vector perpendicular to a
// nearest to `toward`, falling back to e_x, then e_z, when `toward` is parallel to a.
Eigen::Vector3d MeanDirection(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& toward);

// The normalised sum of u_dom over the subspaces whose set holds u_t, or u_t when that sum
// vanishes: the direction the subspace directions agree on, the 3D form of the 2D ORM's bisector
// of its two boundaries.
Eigen::Vector3d SubspaceDirectionSum(const std::array<bool, 4>& target_in_set,
                                     const std::array<Eigen::Vector3d, 4>& u_dom,
                                     const Eigen::Vector3d& u_t);

// Cases 2-5 of thesis 3.3.3 (eqs. 3.22-3.30) from the per-subspace u_dom and the subspaces whose
// set holds u_t (at least one). Returns a unit vector and sets *case_number (2..5).
//
// Case 5: nE = (u_TL x u_DR) x u_TL-DR, nF = (u_TR x u_DL) x u_TR-DL, u_sol = nE x nF, with the
// sign eq. 3.30 leaves open taken toward `side` (u_sol . side >= 0; on a tie, toward u_t): the
// caller's rule (docs/orm3d-method.md section 4, "Case 5's sign"). The means of opposite vectors
// that cases 4 and 5 meet are resolved toward `side` too. Degenerate geometry, with |.| < 1e-9
// meaning "vanishes":
//  - u_TL parallel (or opposite) to u_DR leaves plane E undefined (only "contains u_TL-DR" is
//    known); then u_sol = the direction in plane F closest to u_TL-DR. Likewise for F.
//  - both undefined: u_sol = mean(u_TL-DR, u_TR-DL).
//  - E and F the same plane (nE x nF vanishes): u_sol = the direction in that plane closest
//    to mean(u_TL-DR, u_TR-DL).
// Every branch ends in a unit vector (last resort: u_t).
Eigen::Vector3d CombineSubspaceDirections(const std::array<bool, 4>& target_in_set,
                                          const std::array<Eigen::Vector3d, 4>& u_dom,
                                          const Eigen::Vector3d& u_t, const Eigen::Vector3d& side,
                                          int* case_number);

// The unit target direction: target / |target|, or e_x for a non-finite target or one within
// 1e-12 m of the centre.
Eigen::Vector3d TargetDirection(const Eigen::Vector3d& target_R);

}  // namespace oabench::orm
