// The interface laws of algorithms/avoider.h, checked over every registered avoider: adding an
// avoider to the registry adds it here.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "algorithms/registry.h"
#include "environments/random_draws.h"
#include "tests/allocation_counter.h"

namespace oabench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A seeded random scene around the robot: a mix of far, near, inside-the-robot and non-finite
// points, and a goal anywhere (including straight above and at the robot).
struct RandomInput {
  std::vector<Eigen::Vector3d> points_R;
  AvoiderInput input;
};

RandomInput MakeRandomInput(std::mt19937_64& rng, int index) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> range_m(0.05, 8.0);
  std::uniform_int_distribution<int> count(0, 400);
  RandomInput r;
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d direction = DrawLastFirst<3>([&](int) { return unit(rng); });
    if (direction.norm() < 1e-3) direction = Eigen::Vector3d::UnitX();
    r.points_R.push_back(direction.normalized() * range_m(rng));
  }
  if (index % 7 == 1) r.points_R.push_back({kNaN, 0, 0});
  if (index % 7 == 2) r.points_R.push_back({kInf, -kInf, 1});
  if (index % 7 == 3) r.points_R.push_back(Eigen::Vector3d::Zero());
  switch (index % 5) {
    case 0:
      r.input.goal_R = {0, 0, 5};  // straight above
      break;
    case 1:
      r.input.goal_R = Eigen::Vector3d::Zero();  // at the goal
      break;
    case 2:
      r.input.goal_R = {0, -3, 0};  // straight to the right
      break;
    default:
      r.input.goal_R = {unit(rng) * 10, unit(rng) * 10, unit(rng) * 3};
  }
  r.input.time_s = 0.25 * index;
  return r;
}

class AvoiderConformance : public ::testing::TestWithParam<std::string_view> {};

TEST_P(AvoiderConformance, FiniteUnitDirectionAndSpeedWithinLimitsOnRandomInputs) {
  std::unique_ptr<Avoider> avoider = CreateAvoider(GetParam());
  std::mt19937_64 rng(20261214);
  AvoiderOutput output;
  for (int k = 0; k < 300; ++k) {
    RandomInput r = MakeRandomInput(rng, k);
    r.input.points_R = r.points_R;
    // Step() itself throws std::logic_error when the output breaks the contract.
    ASSERT_NO_THROW(avoider->Step(r.input, &output)) << "input " << k;
    EXPECT_TRUE(output.direction_R.allFinite());
    EXPECT_NEAR(output.direction_R.norm(), 1.0, 1e-6);
    if (output.speed_mps) {
      EXPECT_GE(*output.speed_mps, 0.0);
      EXPECT_LE(*output.speed_mps, r.input.robot.max_speed_mps);
    }
    for (const DebugField& field : output.debug) EXPECT_NE(field.name, nullptr);
  }
}

TEST_P(AvoiderConformance, NoPointsGivesAFiniteDirection) {
  std::unique_ptr<Avoider> avoider = CreateAvoider(GetParam());
  AvoiderInput input;
  input.goal_R = {4, 1, -1};
  AvoiderOutput output;
  ASSERT_NO_THROW(avoider->Step(input, &output));
  EXPECT_TRUE(output.direction_R.allFinite());
}

// A wall across the way to the goal (4 m ahead), `distance_m` ahead, with a second, nearer layer
// on one side (`lean` +1 left, -1 right): the kind of input that makes an avoider pick a side and
// remember it (a kept sub goal, a hysteresis, a chosen detour), which random points rarely do.
RandomInput MakeWallInput(double distance_m, double lean, int index) {
  RandomInput r;
  for (double y = -2.0; y <= 2.0; y += 0.1) {
    for (double z = -1.0; z <= 1.0; z += 0.1) r.points_R.push_back({distance_m, y, z});
  }
  for (double y = 0.3; y <= 1.5; y += 0.1) {
    for (double z = -0.5; z <= 0.5; z += 0.1) {
      r.points_R.push_back({distance_m - 0.3, lean * y, z});
    }
  }
  r.input.goal_R = {4.0, 0.0, 0.0};
  r.input.time_s = 0.25 * index;
  return r;
}

TEST_P(AvoiderConformance, ResetBehavesAsAFreshInstance) {
  std::unique_ptr<Avoider> used = CreateAvoider(GetParam());
  std::unique_ptr<Avoider> fresh = CreateAvoider(GetParam());
  std::mt19937_64 rng(7);
  // Used first on random inputs and on a wall leaning left; both are then compared on a wall
  // leaning right and random inputs: whatever `used` kept across Reset() shows in its answers.
  std::vector<RandomInput> before;
  for (int k = 0; k < 25; ++k) before.push_back(MakeRandomInput(rng, k));
  for (int k = 0; k < 10; ++k) before.push_back(MakeWallInput(1.5 - 0.1 * k, 1.0, k));
  std::vector<RandomInput> after;
  for (int k = 0; k < 10; ++k) after.push_back(MakeWallInput(1.5 - 0.1 * k, -1.0, k));
  for (int k = 0; k < 25; ++k) after.push_back(MakeRandomInput(rng, k));
  AvoiderOutput a;
  AvoiderOutput b;
  for (RandomInput& r : before) {
    r.input.points_R = r.points_R;
    used->Step(r.input, &a);
  }
  used->Reset();
  fresh->Reset();
  for (RandomInput& r : after) {
    r.input.points_R = r.points_R;
    used->Step(r.input, &a);
    fresh->Step(r.input, &b);
    EXPECT_EQ(a.direction_R, b.direction_R);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.speed_mps, b.speed_mps);
  }
}

// avoider.h's law: no heap allocation per step once the buffers have grown (an episode runs
// thousands of steps, a suite millions). The same inputs twice: the first pass grows every
// buffer to its largest, the second must not allocate.
TEST_P(AvoiderConformance, DoesNotAllocatePerStepInSteadyState) {
  if (GetParam().rfind("mrpt_", 0) == 0) {
    GTEST_SKIP() << "MRPT's own navigate() allocates (its log record and gap lists, "
                    "algorithms/mrpt/README.md): a peer's implementation, measured as it is";
  }
  std::unique_ptr<Avoider> avoider = CreateAvoider(GetParam());
  std::mt19937_64 rng(11);
  std::vector<RandomInput> inputs;
  for (int k = 0; k < 10; ++k)
    inputs.push_back(MakeWallInput(1.5 - 0.1 * k, k % 2 ? 1.0 : -1.0, k));
  for (int k = 0; k < 25; ++k) inputs.push_back(MakeRandomInput(rng, k));
  for (RandomInput& r : inputs) r.input.points_R = r.points_R;
  // The instrument works: a vector allocates while counting.
  std::vector<int> probe;
  EXPECT_GE(oabench::testing::AllocationsOf([&] { probe.resize(10); }), 1);
  AvoiderOutput output;
  for (const RandomInput& r : inputs) avoider->Step(r.input, &output);
  const long allocations = oabench::testing::AllocationsOf([&] {
    for (const RandomInput& r : inputs) avoider->Step(r.input, &output);
  });
  EXPECT_EQ(allocations, 0);
}

TEST_P(AvoiderConformance, RejectsBadInput) {
  std::unique_ptr<Avoider> avoider = CreateAvoider(GetParam());
  AvoiderOutput output;
  AvoiderInput input;
  input.goal_R = {kNaN, 0, 0};
  EXPECT_THROW(avoider->Step(input, &output), std::invalid_argument);
  input.goal_R = {1, 0, 0};
  input.robot.radius_m = 0.0;
  EXPECT_THROW(avoider->Step(input, &output), std::invalid_argument);
  input.robot.radius_m = 0.3;
  input.robot.max_speed_mps = -1.0;
  EXPECT_THROW(avoider->Step(input, &output), std::invalid_argument);
}

TEST_P(AvoiderConformance, DefaultParametersAreWithinTheirRanges) {
  for (const AvoiderEntry& entry : AvoiderRegistry()) {
    if (entry.name != GetParam()) continue;
    for (const ParameterSpec& spec : entry.defaults()) {
      EXPECT_GE(*spec.value, spec.min) << spec.name;
      EXPECT_LE(*spec.value, spec.max) << spec.name;
      EXPECT_FALSE(spec.help.empty()) << spec.name << " needs a one-line meaning";
    }
  }
}

std::vector<std::string_view> RegisteredNames() {
  std::vector<std::string_view> names;
  for (const AvoiderEntry& entry : AvoiderRegistry()) names.push_back(entry.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredAvoider, AvoiderConformance,
                         ::testing::ValuesIn(RegisteredNames()),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace oabench
