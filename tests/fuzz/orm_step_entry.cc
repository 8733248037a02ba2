// The ORM on arbitrary bytes. Encoding (every read past the end gives zeros):
//   byte 0, flags: bit 0 parameters as any doubles (else inside their declared ranges),
//     bit 1 robot limits as any doubles (else plausible positive values), bits 2-3 steps - 1,
//     bit 4 Reset() between steps, bit 5 a rotated robot (R_WR from three angles).
//   parameters: one value per row of OrmAvoider::Parameters::Describe(), in its order.
//   robot radius, max speed, max turn rate; goal_R (3 ByteReader::Coordinate values, so NaN and
//   Inf too); position_W; R_WR angles; speed.
//   per step: a count byte (255: every remaining byte), then that many points, each either a
//   copy of an earlier point (duplicates) or three coordinates.
#include <cmath>
#include <exception>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "algorithms/input_error.h"
#include "algorithms/orm/orm_avoider.h"
#include "tests/fuzz/byte_reader.h"
#include "tests/fuzz/fuzz_entries.h"

namespace oabench::fuzz {
namespace {

constexpr std::size_t kMaxPoints = 4096;

std::string Vector(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

// Decodes the parameters; returns "" when the avoider was built or rightly refused.
std::string BuildAvoider(ByteReader& reader, bool raw, std::optional<OrmAvoider>* avoider) {
  OrmAvoider::Parameters parameters;
  // The table points into `parameters`: decoding through it sets the fields.
  const ParameterTable table = parameters.Describe();
  for (const ParameterSpec& spec : table.specs()) {
    double value = raw ? reader.Coordinate() : reader.InRange(spec.min, spec.max);
    if (!raw && spec.integer) value = std::round(value);
    *spec.value = value;
  }
  // Whether every value is finite and inside its declared range: what Validate() must enforce.
  bool in_range = true;
  std::ostringstream values;
  values.precision(17);
  for (const ParameterSpec& spec : table.specs()) {
    const double v = *spec.value;
    values << " " << spec.name << "=" << v;
    if (!(std::isfinite(v) && v >= spec.min && v <= spec.max) ||
        (spec.integer && v != std::floor(v))) {
      in_range = false;
    }
  }
  try {
    avoider->emplace(parameters);
  } catch (const InputError& e) {
    if (in_range) return std::string("valid parameters refused:") + values.str() + ": " + e.what();
    if (std::string_view(e.what()).empty()) return "InputError with an empty message";
    return "";
  }
  if (!in_range) return "out-of-range parameters accepted:" + values.str();
  return "";
}

}  // namespace

std::string OrmStepEntry(Bytes bytes) {
  ByteReader reader(bytes);
  const std::uint8_t flags = reader.Byte();
  const bool raw_parameters = flags & 1;
  const bool raw_limits = flags & 2;
  const int steps = 1 + ((flags >> 2) & 3);
  const bool reset_between = flags & 16;
  const bool rotated = flags & 32;

  std::optional<OrmAvoider> avoider;
  try {
    if (std::string error = BuildAvoider(reader, raw_parameters, &avoider); !error.empty()) {
      return error;
    }
  } catch (const std::exception& e) {
    return std::string("construction threw something other than InputError: ") + e.what();
  }
  if (!avoider) return "";  // rightly refused

  AvoiderInput input;
  if (raw_limits) {
    input.robot.radius_m = reader.Coordinate();
    input.robot.max_speed_mps = reader.Coordinate();
    input.robot.max_turn_rate_radps = reader.Coordinate();
  } else {
    input.robot.radius_m = reader.InRange(0.05, 1.0);
    input.robot.max_speed_mps = reader.InRange(0.05, 2.0);
    input.robot.max_turn_rate_radps = reader.InRange(0.1, 3.0);
  }
  for (int i = 0; i < 3; ++i) input.goal_R[i] = reader.Coordinate();
  for (int i = 0; i < 3; ++i) input.position_W[i] = reader.InRange(-50.0, 50.0);
  if (rotated) {
    const double yaw = reader.InRange(-std::numbers::pi, std::numbers::pi);
    const double pitch = reader.InRange(-std::numbers::pi, std::numbers::pi);
    const double roll = reader.InRange(-std::numbers::pi, std::numbers::pi);
    input.R_WR = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  }
  const double speed_fraction = reader.InRange(0.0, 1.0);
  const RobotLimits& robot = input.robot;
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  // What Avoider::Step documents it rejects (std::invalid_argument) and nothing else.
  const bool valid_input = input.goal_R.allFinite() && positive(robot.radius_m) &&
                           positive(robot.max_speed_mps) && positive(robot.max_turn_rate_radps);
  if (positive(robot.max_speed_mps)) input.speed_mps = speed_fraction * robot.max_speed_mps;

  std::vector<Eigen::Vector3d> points_R;
  points_R.reserve(kMaxPoints);
  AvoiderOutput output;
  for (int step = 0; step < steps; ++step) {
    const std::uint8_t count = reader.Byte();
    points_R.clear();
    for (std::size_t n = 0; (count == 255 ? !reader.empty() : n < count) && n < kMaxPoints; ++n) {
      if (reader.Byte() < 24 && !points_R.empty()) {
        const Eigen::Vector3d copy = points_R[reader.U16() % points_R.size()];
        points_R.push_back(copy);
      } else {
        Eigen::Vector3d p;
        for (int i = 0; i < 3; ++i) p[i] = reader.Coordinate();
        points_R.push_back(p);
      }
    }
    input.points_R = points_R;
    input.time_s = 0.1 * step;
    if (reset_between && step > 0) avoider->Reset();
    try {
      avoider->Step(input, &output);
    } catch (const std::invalid_argument& e) {
      if (valid_input) return std::string("valid input rejected: ") + e.what();
      if (std::string_view(e.what()).empty()) return "invalid_argument with an empty message";
      return "";
    } catch (const std::logic_error& e) {
      return std::string("Step broke its output contract: ") + e.what();
    } catch (const std::exception& e) {
      return std::string("Step threw an undocumented exception: ") + e.what();
    }
    if (!valid_input) {
      return "invalid input accepted: goal " + Vector(input.goal_R) + ", radius " +
             std::to_string(robot.radius_m) + ", max speed " + std::to_string(robot.max_speed_mps) +
             ", max turn rate " + std::to_string(robot.max_turn_rate_radps);
    }
    // Step() checks these itself; checked again so that a weakened check cannot hide a bug.
    const Eigen::Vector3d& u = output.direction_R;
    if (!u.allFinite() || std::abs(u.norm() - 1.0) > 1e-6) {
      return "direction is not a finite unit vector: " + Vector(u);
    }
    if (output.speed_mps &&
        !(*output.speed_mps >= 0.0 && *output.speed_mps <= robot.max_speed_mps * (1.0 + 1e-9))) {
      return "speed outside [0, max_speed]: " + std::to_string(*output.speed_mps);
    }
    if (static_cast<int>(output.status) < 0 || output.status >= AvoiderStatus::kCount) {
      return "status out of range: " + std::to_string(static_cast<int>(output.status));
    }
  }
  return "";
}

}  // namespace oabench::fuzz
