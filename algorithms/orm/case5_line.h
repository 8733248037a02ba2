#pragma once

#include <Eigen/Core>
#include <array>
#include <span>

#include "algorithms/orm/motion_constraints.h"

namespace oabench::orm {

// Case 5 (eqs. 3.26-3.30) moves along the line where plane E, which bisects the angle of u_TL
// and u_DR, meets plane F, which bisects u_TR and u_DL. Eq. 3.30 leaves the line's sign open, and
// bisecting angles does not centre a robot whose diagonal u_dom are nearly opposite, as they are
// in a tube. These are this implementation's rules for both (docs/orm3d-method.md section 4,
// "Case 5's sign" and "Case 5's centring").

// Which way case 5's line points.
enum class Case5Sign {
  kTarget,       // into the target's hemisphere
  kSubspaceSum,  // toward the sum of the four u_dom (the 2D ORM's bisector), else the target
  // Toward the target unless the robot's sweep along that way for Ds touches a sensed point;
  // then toward the sum of the four u_dom.
  kTargetUnlessBlocked,
};

// Whether a robot of radius R that moves `length_m` from the centre along `direction` (unit)
// sweeps over a constraint's point: some point closer than R to the segment.
bool SweepTouchesAPoint(std::span<const MotionConstraint> constraints,
                        const Eigen::Vector3d& direction, double length_m, double radius_m);

// `line` (unit) turned toward the middle of the four subspaces' directions: line + weight * the
// part of (u_TL + u_TR + u_DL + u_DR) across the line, normalised. The u_dom point away from
// their subspaces' obstacles; off-centre, the nearer side's push the harder, and that part of
// their sum points back to the middle. With weight 0, the line itself.
Eigen::Vector3d CentredLine(const Eigen::Vector3d& line, const std::array<Eigen::Vector3d, 4>& u_dom,
                            double weight);

}  // namespace oabench::orm
