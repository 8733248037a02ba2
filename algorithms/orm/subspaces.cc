#include "algorithms/orm/subspaces.h"

#include <Eigen/Geometry>

namespace oabench::orm {

const char* ToString(Subspace subspace) {
  switch (subspace) {
    case kTL:
      return "TL";
    case kTR:
      return "TR";
    case kDL:
      return "DL";
    case kDR:
      return "DR";
  }
  return "?";
}

SubspacePlanes SubspacePlanes::FromTarget(const Eigen::Vector3d& u_t) {
  SubspacePlanes planes;
  planes.n_A = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d n_B = Eigen::Vector3d::UnitZ().cross(u_t);
  const Eigen::Vector3d n_C = u_t.cross(Eigen::Vector3d::UnitY());
  const double b_norm = n_B.norm();
  const double c_norm = n_C.norm();
  planes.b_degenerate = !(b_norm > kDegenerateNorm);
  planes.c_degenerate = !(c_norm > kDegenerateNorm);
  // Limits as the target tilts toward e_x (see the header).
  planes.n_B = planes.b_degenerate ? Eigen::Vector3d::UnitY() : Eigen::Vector3d(n_B / b_norm);
  planes.n_C = planes.c_degenerate ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(n_C / c_norm);
  return planes;
}

SubspacePlanes SubspacePlanes::FromTargetAndVertical(const Eigen::Vector3d& u_t,
                                                     const Eigen::Vector3d& up) {
  const Eigen::Vector3d n_B = up.cross(u_t);
  const double b_norm = n_B.norm();
  if (!(b_norm > kDegenerateNorm)) return FromTarget(u_t);
  SubspacePlanes planes;
  planes.n_B = n_B / b_norm;
  planes.n_A = planes.n_B;
  // u_t and n_B are perpendicular unit vectors: their cross product is unit.
  planes.n_C = u_t.cross(planes.n_B);
  return planes;
}

}  // namespace oabench::orm
