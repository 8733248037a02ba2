#pragma once

#include "algorithms/avoider.h"
#include "algorithms/parameters.h"

namespace oabench {

// Heads straight for the goal and ignores every obstacle. It is the control of the framework:
// an episode with it in front of a wall must end in a collision, which proves collisions are
// caught. It is also the template of a new avoider (README.md, "Adding an avoider"): copy this
// folder, rename, and fill in the method.
class StraightAvoider final : public Avoider {
 public:
  // None. An avoider with parameters gives each its default here, its unit in the name
  // (`double trigger_distance_m = 1.0;`), and declares it in Describe()
  // (`table.Real("trigger_distance_m", &trigger_distance_m, 0.05, 10.0, "m: ...")`).
  struct Parameters {
    ParameterTable Describe() { return {}; }
    // Throws InputError naming the field, value and rule.
    void Validate() const { CheckParameterRanges(*this, "straight"); }
  };

  explicit StraightAvoider(const Parameters& parameters);
  std::string_view name() const override { return "straight"; }

 protected:
  void DoReset() override {}
  void DoStep(const AvoiderInput& input, AvoiderOutput* output) override;
};

}  // namespace oabench
