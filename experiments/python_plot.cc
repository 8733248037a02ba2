#include "experiments/python_plot.h"

#include <cstdlib>
#include <stdexcept>

namespace oabench {

std::string PlotScriptsFolder() { return OABENCH_PLOTS_DIR; }

std::string FindAnalysisPython() {
  for (const char* candidate : {"/usr/bin/python3", "python3"}) {
    const std::string probe =
        std::string(candidate) + " -c 'import matplotlib, scipy' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return candidate;
  }
  return "";
}

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string PlotScriptCommand(const std::string& script,
                              const std::vector<std::string>& arguments) {
  static const std::string python = FindAnalysisPython();
  if (python.empty()) {
    std::string message = "no ";
    message += kAnalysisPythonNeeds;
    throw std::runtime_error(message);
  }
  std::string command = python + " " + ShellQuote(PlotScriptsFolder() + "/" + script);
  for (const std::string& argument : arguments) {
    command += ' ';
    command += ShellQuote(argument);
  }
  return command;
}

int RunPlotScript(const std::string& script, const std::vector<std::string>& arguments) {
  return std::system(PlotScriptCommand(script, arguments).c_str());
}

}  // namespace oabench
