#pragma once

// Reading the examples out of the READMEs, so that tests can check the examples users copy.

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace oabench::testing {

// The text of the first ```yaml fenced block of a markdown file; throws std::runtime_error when
// the file cannot be read or holds no such block.
inline std::string FirstYamlBlock(const std::string& markdown_path) {
  std::ifstream in(markdown_path);
  if (!in) throw std::runtime_error("cannot read " + markdown_path);
  std::stringstream block;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (!inside && line == "```yaml") {
      inside = true;
    } else if (inside && line == "```") {
      return block.str();
    } else if (inside) {
      block << line << "\n";
    }
  }
  throw std::runtime_error("no closed ```yaml block in " + markdown_path);
}

}  // namespace oabench::testing
