#pragma once

#include <string>
#include <vector>

namespace oabench {

// The folder of the Python scripts that plot and test result sets (experiments/plots in the
// source tree).
std::string PlotScriptsFolder();

// What those scripts need, for messages that say what is missing.
inline constexpr const char* kAnalysisPythonNeeds =
    "python3 with matplotlib and scipy (Debian: python3-matplotlib python3-scipy)";

// A python3 that can import matplotlib and scipy: Debian's /usr/bin/python3 first (a python3
// earlier on PATH, from pyenv or a virtualenv, often lacks them), then `python3`. Empty when
// neither can.
std::string FindAnalysisPython();

// `text` quoted for the shell.
std::string ShellQuote(const std::string& text);

// The shell command that runs experiments/plots/SCRIPT with the arguments (quoted). Throws
// std::runtime_error when there is no such python3 (FindAnalysisPython).
std::string PlotScriptCommand(const std::string& script, const std::vector<std::string>& arguments);

// Runs experiments/plots/SCRIPT with the arguments; returns the exit status (0: done). Throws
// std::runtime_error when there is no such python3 (FindAnalysisPython), so the front end
// reports it as an internal error (exit 1), not as bad input.
int RunPlotScript(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace oabench
