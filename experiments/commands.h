#pragma once

#include <string>
#include <vector>

namespace oabench {

// The `oabench` subcommands. Each takes the arguments after its name and returns the exit code;
// bad input throws InputError, which the front end turns into exit code 2.
int RunListCommand(std::vector<std::string> arguments);
int RunEpisodeCommand(std::vector<std::string> arguments);
int RunPlanCommand(std::vector<std::string> arguments);
int RunRunCommand(std::vector<std::string> arguments);
int RunMergeCommand(std::vector<std::string> arguments);
int RunStepCommand(std::vector<std::string> arguments);
int RunReplayCommand(std::vector<std::string> arguments);

}  // namespace oabench
