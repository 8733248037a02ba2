#include "experiments/recording_replay.h"

#include <cstring>
#include <exception>

#include "algorithms/registry.h"
#include "environments/scene_source.h"
#include "experiments/json_values.h"

namespace oabench {

namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return SameBits(a.x(), b.x()) && SameBits(a.y(), b.y()) && SameBits(a.z(), b.z());
}

std::string Text(const Eigen::Vector3d& v) {
  // Appended, not `"(" + ...`: g++ 12 warns falsely (-Wrestrict) on that chain here.
  std::string text = "(";
  text += JsonNumber(v.x()) + ", " + JsonNumber(v.y()) + ", " + JsonNumber(v.z()) + ")";
  return text;
}

}  // namespace

ReplayAvoider MakeReplayAvoider(const RecordingHeader& header,
                                const std::optional<std::string>& name,
                                const ParameterAssignments& overrides) {
  ReplayAvoider out;
  out.name = name.value_or(header.avoider);
  ParameterAssignments assignments;
  if (out.name == header.avoider) assignments = ToAssignments(header.parameters);
  assignments.insert(assignments.end(), overrides.begin(), overrides.end());
  out.avoider = CreateAvoider(out.name, assignments);
  out.parameters = ResolveParameters(out.name, assignments);
  out.as_recorded = out.name == header.avoider && out.parameters.size() == header.parameters.size();
  for (size_t k = 0; out.as_recorded && k < out.parameters.size(); ++k) {
    out.as_recorded = out.parameters[k].first == header.parameters[k].first &&
                      SameBits(out.parameters[k].second, header.parameters[k].second);
  }
  return out;
}

std::vector<std::string> CompareWithRecording(const RecordedStep& recorded,
                                              const AvoiderOutput* output, std::string_view error) {
  std::vector<std::string> differences;
  if (recorded.threw || !output) {
    if (recorded.threw && output) {
      differences.push_back("the recorded avoider threw ('" + recorded.error +
                            "'); it answered now");
    } else if (!recorded.threw) {
      differences.push_back("the avoider threw now ('" + std::string(error) +
                            "'); the recorded one answered");
    } else if (recorded.error != error) {
      differences.push_back("error '" + std::string(error) + "', recorded '" + recorded.error +
                            "'");
    }
    return differences;
  }
  if (!SameBits(output->direction_R, recorded.direction_R)) {
    differences.push_back("direction_R " + Text(output->direction_R) + ", recorded " +
                          Text(recorded.direction_R));
  }
  const bool same_speed =
      output->speed_mps.has_value() == recorded.output_speed_mps.has_value() &&
      (!output->speed_mps || SameBits(*output->speed_mps, *recorded.output_speed_mps));
  if (!same_speed) differences.push_back("speed_mps differs from the recorded request");
  if (output->status != recorded.status) {
    differences.push_back("status " + std::string(ToString(output->status)) + ", recorded " +
                          std::string(ToString(recorded.status)));
  }
  if (output->debug.size() != recorded.debug.size()) {
    differences.push_back("debug record of " + std::to_string(output->debug.size()) +
                          " fields, recorded " + std::to_string(recorded.debug.size()));
  } else {
    for (size_t k = 0; k < output->debug.size(); ++k) {
      const auto& [name, value] = recorded.debug[k];
      if (name != output->debug[k].name || !SameBits(value, output->debug[k].value)) {
        differences.push_back("debug " + std::string(output->debug[k].name) + " = " +
                              JsonNumber(output->debug[k].value) + ", recorded " + name + " = " +
                              JsonNumber(value));
      }
    }
  }
  return differences;
}

bool StepOnRecordedInput(Avoider& avoider, const RecordedStep& step, AvoiderOutput* output,
                         std::string* error) {
  try {
    avoider.Step(step.Input(), output);
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  error->clear();
  return true;
}

std::optional<Scene> RebuildRecordedScene(const RecordingHeader& header, std::string* warning) {
  std::string first_error;
  for (const std::string& source : {header.scene_source_absolute, header.scene_source}) {
    try {
      return BuildScene(ParseSceneSource(source));
    } catch (const std::exception& e) {
      if (first_error.empty()) first_error = e.what();
    }
  }
  *warning = "the recorded scene '" + header.scene_source + "' cannot be rebuilt (" + first_error +
             "); no obstacles are drawn";
  return std::nullopt;
}

}  // namespace oabench
