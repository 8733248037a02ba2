#pragma once

#include <Eigen/Geometry>

namespace oabench {

// The rotation of least angle that turns the direction of `from` into that of `to` (neither need
// be unit length): Eigen's Quaternion::FromTwoVectors, behind a plain function so that it is
// compiled once. Its anti-parallel case instantiates a JacobiSVD, which cost each file that
// called it directly about 8 s of compile time in Release and 15 s in the sanitized build.
Eigen::Quaterniond RotationFromTo(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace oabench
