#pragma once

// What `oabench step --from` and `oabench replay` share: the avoider a replay runs, the
// comparison of a replayed answer with the recorded one, and the recorded scene.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/avoider.h"
#include "environments/scene.h"
#include "experiments/episode_recording.h"

namespace oabench {

struct ReplayAvoider {
  std::unique_ptr<Avoider> avoider;
  std::string name;
  ParameterValues parameters;  // the values it was built with
  // Same avoider and the same parameter values as the recording: the replay must reproduce the
  // recorded answers bit for bit.
  bool as_recorded = false;
};

// The recorded avoider with its recorded parameter values, then `overrides` (--set); or, when
// `name` names another avoider, that one with its defaults and `overrides`. Throws InputError
// for an unknown name or a bad override.
ReplayAvoider MakeReplayAvoider(const RecordingHeader& header,
                                const std::optional<std::string>& name,
                                const ParameterAssignments& overrides);

// How a replayed answer differs from the recorded one; empty when bit-identical (direction,
// speed request, status, debug names and values; or the same exception message).
// `output` is null when the replay threw `error`.
std::vector<std::string> CompareWithRecording(const RecordedStep& recorded,
                                              const AvoiderOutput* output, std::string_view error);

// Runs one recorded input through the avoider, as the episode did: true when it answered, false
// when it threw (then `error` holds the message).
bool StepOnRecordedInput(Avoider& avoider, const RecordedStep& step, AvoiderOutput* output,
                         std::string* error);

// The recorded scene, rebuilt from its source (the absolute file path first, then the source
// as given). Empty, with `warning` set, when it cannot be rebuilt (a moved file, say): the
// pictures then show no obstacles.
std::optional<Scene> RebuildRecordedScene(const RecordingHeader& header, std::string* warning);

}  // namespace oabench
