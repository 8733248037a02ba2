#include "algorithms/orm/direction_combination.h"

#include <Eigen/Geometry>

#include "algorithms/orm/sphere_geometry.h"

namespace oabench::orm {

using sphere::kVanish;
using sphere::PerpendicularToward;
using sphere::ProjectOntoPlane;

Eigen::Vector3d TargetDirection(const Eigen::Vector3d& target_R) {
  // Scaled first so that a huge but finite target does not overflow the norm.
  const double scale = target_R.cwiseAbs().maxCoeff();
  if (!(scale > 1e-12) || !std::isfinite(scale)) return Eigen::Vector3d::UnitX();
  const Eigen::Vector3d v = target_R / scale;
  return v / v.norm();
}

Eigen::Vector3d MeanDirection(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& toward) {
  const Eigen::Vector3d s = a + b;
  const double n = s.norm();
  if (n > kVanish) return s / n;
  return PerpendicularToward(a, toward);
}

Eigen::Vector3d SubspaceDirectionSum(const std::array<bool, 4>& in_set,
                                     const std::array<Eigen::Vector3d, 4>& u_dom,
                                     const Eigen::Vector3d& u_t) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int g = 0; g < 4; ++g) {
    if (in_set[g]) sum += u_dom[g];
  }
  const double n = sum.norm();
  return n > kVanish ? Eigen::Vector3d(sum / n) : u_t;
}

Eigen::Vector3d CombineSubspaceDirections(const std::array<bool, 4>& in_set,
                                          const std::array<Eigen::Vector3d, 4>& u_dom,
                                          const Eigen::Vector3d& u_t, const Eigen::Vector3d& side,
                                          int* case_number) {
  const int count = in_set[0] + in_set[1] + in_set[2] + in_set[3];
  *case_number = count + 1;
  if (count <= 0) {
    *case_number = 1;
    return u_t;
  }
  if (count == 1) {
    for (int g = 0; g < 4; ++g) {
      if (in_set[g]) return u_dom[g];
    }
  }
  if (count == 2) {
    int first = -1;
    int second = -1;
    for (int g = 0; g < 4; ++g) {
      if (!in_set[g]) continue;
      (first < 0 ? first : second) = g;
    }
    return MeanDirection(u_dom[first], u_dom[second], u_t);
  }
  if (count == 3) {
    // The subspace whose diagonal partner is missing is the third; the other two are the
    // antisymmetric pair (TL-DR or TR-DL).
    int third = -1;
    for (int g = 0; g < 4; ++g) {
      if (in_set[g] && !in_set[Opposite(static_cast<Subspace>(g))]) third = g;
    }
    const int pair_a = third == kTL || third == kDR ? kTR : kTL;
    const int pair_b = Opposite(static_cast<Subspace>(pair_a));
    // A pair of opposite directions is resolved toward the third, the only other direction.
    const Eigen::Vector3d pair_mean = MeanDirection(u_dom[pair_a], u_dom[pair_b], u_dom[third]);
    return MeanDirection(pair_mean, u_dom[third], side);
  }
  // Case 5, eqs. 3.26-3.30.
  const Eigen::Vector3d& u_tl = u_dom[kTL];
  const Eigen::Vector3d& u_dr = u_dom[kDR];
  const Eigen::Vector3d& u_tr = u_dom[kTR];
  const Eigen::Vector3d& u_dl = u_dom[kDL];
  const Eigen::Vector3d m_e = MeanDirection(u_tl, u_dr, side);
  const Eigen::Vector3d m_f = MeanDirection(u_tr, u_dl, side);
  const Eigen::Vector3d c_e = u_tl.cross(u_dr);
  const Eigen::Vector3d c_f = u_tr.cross(u_dl);
  const bool e_defined = c_e.norm() > kVanish;
  const bool f_defined = c_f.norm() > kVanish;
  const Eigen::Vector3d m_ef = MeanDirection(m_e, m_f, side);
  Eigen::Vector3d n_e =
      e_defined ? Eigen::Vector3d(c_e.cross(m_e).normalized()) : Eigen::Vector3d::Zero();
  Eigen::Vector3d n_f =
      f_defined ? Eigen::Vector3d(c_f.cross(m_f).normalized()) : Eigen::Vector3d::Zero();
  Eigen::Vector3d result;
  if (e_defined && f_defined) {
    const Eigen::Vector3d line = n_e.cross(n_f);
    const double n = line.norm();
    if (n > kVanish) {
      result = line / n;
      double sign = result.dot(side);
      if (sign == 0.0) sign = result.dot(u_t);
      if (sign < 0.0) result = -result;
      return result;
    }
    // E and F coincide.
    if (ProjectOntoPlane(m_ef, n_e, &result)) return result;
    return m_ef;
  }
  if (e_defined && ProjectOntoPlane(m_f, n_e, &result)) return result;
  if (f_defined && ProjectOntoPlane(m_e, n_f, &result)) return result;
  return m_ef;
}

}  // namespace oabench::orm
