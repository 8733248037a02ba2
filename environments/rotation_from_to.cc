#include "environments/rotation_from_to.h"

#include <Eigen/SVD>

namespace oabench {

Eigen::Quaterniond RotationFromTo(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  return Eigen::Quaterniond::FromTwoVectors(from, to);
}

}  // namespace oabench
