// The scene and suite parsers on arbitrary text. Their contract (scene_loader.h, suite.h): any
// text either parses or throws an InputError whose message starts "file:line:column: key: ".
#include <exception>
#include <string>
#include <string_view>

#include "algorithms/input_error.h"
#include "environments/scene_loader.h"
#include "experiments/suite.h"
#include "tests/fuzz/fuzz_entries.h"

namespace oabench::fuzz {
namespace {

// Named as the parsers' `file`: relative mesh paths resolve in tests/data (meshes/cube.obj...),
// relative scene paths of a suite against the repository root (scenes/examples/free.yaml...).
const std::string kSceneFile = OABENCH_SOURCE_DIR "/tests/data/fuzz_scene.yaml";
const std::string kSuiteFile = OABENCH_SOURCE_DIR "/fuzz_suite.yaml";

// Paths into the kernel's pseudo files could block or read forever; the parsers only stat
// ordinary paths, so such inputs are not worth running.
bool NamesSystemFiles(std::string_view text) {
  for (std::string_view root : {"/proc", "/sys", "/dev", "/run"}) {
    if (text.find(root) != std::string_view::npos) return true;
  }
  return false;
}

bool IsDigits(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

template <class Parse>
std::string RunParser(Bytes bytes, const std::string& file, Parse parse) {
  const std::string text(bytes.begin(), bytes.end());
  if (NamesSystemFiles(text)) return "";
  try {
    parse(text, file);
  } catch (const InputError& e) {
    // Messages quote the user's text as it is, so a NUL byte in it ends what() early: then only
    // the place is checked (the key may be cut off).
    if (text.find('\0') != std::string::npos) {
      const std::string_view message = e.what();
      if (message.substr(0, file.size() + 1) != file + ":") {
        return "InputError '" + std::string(message) + "' does not start with the file name";
      }
      return "";
    }
    return CheckInputErrorMessage(e.what(), file);
  } catch (const std::exception& e) {
    return std::string("an exception other than InputError escaped: ") + e.what();
  } catch (...) {
    return "a non-std exception escaped";
  }
  return "";
}

}  // namespace

std::string CheckInputErrorMessage(std::string_view message, std::string_view file) {
  const std::string shown = "InputError '" + std::string(message) + "'";
  if (message.empty()) return "InputError with an empty message";
  if (message.substr(0, file.size()) != file || message.substr(file.size(), 1) != ":") {
    return shown + " does not start with the file name";
  }
  // line:column: key: what
  std::string_view rest = message.substr(file.size() + 1);
  for (const char* part : {"line", "column"}) {
    const std::size_t colon = rest.find(':');
    if (colon == std::string_view::npos || !IsDigits(rest.substr(0, colon))) {
      return shown + " has no " + part + " number after the file name";
    }
    rest.remove_prefix(colon + 1);
  }
  const std::size_t colon = rest.find(": ");
  if (rest.substr(0, 1) != " " || colon == std::string_view::npos || colon < 2) {
    return shown + " names no key after file:line:column";
  }
  if (rest.size() <= colon + 2) return shown + " says nothing after the key";
  return "";
}

std::string SceneParserEntry(Bytes bytes) {
  return RunParser(bytes, kSceneFile, [](const std::string& text, const std::string& file) {
    ParseScene(text, file);
  });
}

std::string SuiteParserEntry(Bytes bytes) {
  return RunParser(bytes, kSuiteFile, [](const std::string& text, const std::string& file) {
    const Suite suite = ParseSuite(text, file);
    // Expanding a parsed suite must work too, when it is small enough to hold in memory.
    const std::size_t count = suite.scenes.size() * suite.variants.size() * suite.avoiders.size() *
                              static_cast<std::size_t>(suite.repetitions);
    if (count <= 10000) {
      const std::vector<SuiteEpisode> episodes = ExpandSuite(suite);
      if (episodes.size() != count) throw std::logic_error("ExpandSuite lost episodes");
    }
  });
}

}  // namespace oabench::fuzz
