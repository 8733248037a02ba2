#pragma once

#include <string>
#include <vector>

namespace oabench {

// The folder of the plot scripts (experiments/plots in the source tree).
std::string PlotScriptsFolder();

// A python3 that can import matplotlib: Debian's /usr/bin/python3 first (a python3 earlier on
// PATH, from pyenv or a virtualenv, often lacks it), then `python3`. Empty when neither can.
std::string FindPythonWithMatplotlib();

// `text` quoted for the shell.
std::string ShellQuote(const std::string& text);

// The shell command that runs experiments/plots/SCRIPT with the arguments (quoted). Throws
// std::runtime_error when there is no python3 with matplotlib.
std::string PlotScriptCommand(const std::string& script, const std::vector<std::string>& arguments);

// Runs experiments/plots/SCRIPT with the arguments; returns the exit status (0: done). Throws
// std::runtime_error when there is no python3 with matplotlib (Debian: python3-matplotlib), so
// the front end reports it as an internal error (exit 1), not as bad input.
int RunPlotScript(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace oabench
