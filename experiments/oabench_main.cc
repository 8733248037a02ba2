// The `oabench` command: a front end that dispatches to the subcommands in commands.h and maps
// bad input to exit code 2.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "algorithms/input_error.h"
#include "experiments/commands.h"

namespace {

constexpr const char* kHelp = R"(usage: oabench COMMAND [ARGS...]

Compare reactive obstacle-avoidance methods in 3D workspaces.

commands:
  list       the registered avoiders and scene generators
  episode    run one closed-loop episode of an avoider in a scene
  plan       the OMPL reference path of a scene
  run        run an experiment suite (episodes.csv, summaries, plots)
  merge      merge the output folders of sharded runs
  step       one decision of an avoider on a recorded step or a point file (--plot draws it)
  replay     a recorded episode as a video or PNG frames: scene, trajectory, angular map

`oabench COMMAND --help` describes each command. Exit codes: 0 done, 2 bad input, 1 internal error.
)";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    std::cout << kHelp;
    return all.empty() ? 2 : 0;
  }
  const std::string command = all[0];
  std::vector<std::string> rest(all.begin() + 1, all.end());
  try {
    if (command == "list") return oabench::RunListCommand(std::move(rest));
    if (command == "episode") return oabench::RunEpisodeCommand(std::move(rest));
    if (command == "plan") return oabench::RunPlanCommand(std::move(rest));
    if (command == "run") return oabench::RunRunCommand(std::move(rest));
    if (command == "merge") return oabench::RunMergeCommand(std::move(rest));
    if (command == "step") return oabench::RunStepCommand(std::move(rest));
    if (command == "replay") return oabench::RunReplayCommand(std::move(rest));
    std::cerr
        << "oabench: expected a command (list, episode, plan, run, merge, step, replay), got '"
        << command << "' (see oabench --help)\n";
    return 2;
  } catch (const oabench::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
}
